#include "mistuning_sweep_request.h"

#include <string>

#include "forced_response_request.h"
#include "input_errors.h"
#include "job_request.h"
#include "schema_validator.h"
#include "sweep_request.h"
#include "violations.h"

namespace indicial::service {
namespace {

constexpr const char* kProperties[] = {"frequency", "bending_stiffness", "torsion_stiffness",
                                       "mass"};

// The pattern's deviation lists in the order of kProperties.
std::vector<std::vector<double>*> lists_of(MistuningPattern& pattern) {
  return {&pattern.frequency, &pattern.bending_stiffness, &pattern.torsion_stiffness,
          &pattern.mass};
}

MistuningPattern read_pattern(const nlohmann::json& value, const std::string& pointer) {
  const ObjectReader entry(value, pointer);
  MistuningPattern pattern;
  const std::vector<std::vector<double>*> lists = lists_of(pattern);
  for (int p = 0; p < 4; ++p) {
    if (entry.has(kProperties[p])) *lists[p] = entry.numbers(kProperties[p]);
  }
  return pattern;
}

// request["distribution"]: {"seed", "samples", "standard_deviation": {...}} or {"patterns"}.
void read_distribution(const ObjectReader& request, MistuningSweep& sweep) {
  const ObjectReader distribution = request.object("distribution");
  if (distribution.has("patterns")) {
    const nlohmann::json& list = distribution.at("patterns");
    require(list.is_array() && !list.empty() && list.size() <= kMaxSweepSamples,
            distribution.pointer_to("patterns"),
            "must be a list of 1.." + std::to_string(kMaxSweepSamples) + " patterns");
    for (std::size_t i = 0; i < list.size(); ++i) {
      sweep.patterns.push_back(
          read_pattern(list[i], distribution.pointer_to("patterns") + "/" + std::to_string(i)));
    }
    return;
  }
  MistuningDistribution& d = sweep.distribution;
  d.seed = static_cast<std::uint64_t>(distribution.integer("seed", 0, 2147483647));
  d.samples = distribution.integer("samples", 1, kMaxSweepSamples);
  const ObjectReader deviation = distribution.object("standard_deviation");
  d.frequency_deviation = deviation.number_or("frequency", 0.0);
  d.bending_stiffness_deviation = deviation.number_or("bending_stiffness", 0.0);
  d.torsion_stiffness_deviation = deviation.number_or("torsion_stiffness", 0.0);
  d.mass_deviation = deviation.number_or("mass", 0.0);
}

nlohmann::json distribution_json(const SampleDistribution& d) {
  nlohmann::json quantiles = nlohmann::json::object();
  for (std::size_t q = 0; q < d.quantiles.size(); ++q) {
    const int percent = static_cast<int>(kSweepQuantiles[q] * 100.0 + 0.5);
    quantiles[(percent < 10 ? "q0" : "q") + std::to_string(percent)] = d.quantiles[q];
  }
  return {{"mean", d.mean},
          {"standard_deviation", d.standard_deviation},
          {"min", d.min},
          {"max", d.max},
          {"min_sample", d.min_index},
          {"max_sample", d.max_index},
          {"quantiles", quantiles}};
}

nlohmann::json pattern_json(const MistuningPattern& pattern) {
  nlohmann::json object = nlohmann::json::object();
  MistuningPattern copy = pattern;
  const std::vector<std::vector<double>*> lists = lists_of(copy);
  for (int p = 0; p < 4; ++p) {
    if (!lists[p]->empty()) object[kProperties[p]] = *lists[p];
  }
  return object;
}

// The blades of a pattern as a stability request's "mistuning" list.
nlohmann::json mistuning_json(const MistuningSweep& sweep, const MistuningPattern& pattern) {
  nlohmann::json list = nlohmann::json::array();
  const std::vector<BladeProperties> blades = mistuned_blades(sweep.nominal, sweep.blades, pattern);
  for (int n = 0; n < sweep.blades; ++n) {
    list.push_back({{"blade", n},
                    {"mass", blades[n].mass},
                    {"inertia", blades[n].inertia},
                    {"bending_stiffness", blades[n].bending_stiffness},
                    {"torsion_stiffness", blades[n].torsion_stiffness}});
  }
  return list;
}

}  // namespace

MistuningSweepRequest read_mistuning_sweep_request(const nlohmann::json& body,
                                                   const Limits& limits) {
  // The shape rules are the published schema's, as for every request of the service.
  SchemaValidator::published().require_valid("MistuningSweepRequest", body);
  const ObjectReader request(body, "");
  const int blades = request.integer("blades", 1, limits.max_blades);
  MistuningSweepRequest parsed;
  MistuningSweep& sweep = parsed.sweep;
  sweep.blades = blades;
  require_all(
      {[&] { sweep.flow = read_flow(request); },
       [&] {
         sweep.nominal = read_structure(request);
         sweep.interblade = read_interblade_coupling(request, blades);
       },
       [&] { sweep.coupling = read_aero_coupling(request); },
       [&] {
         read_distribution(request, sweep);
         answering_input_errors([&] { validate(sweep); });
       },
       [&] {
         require(request.has("forcing") == request.has("frequency"),
                 request.has("forcing") ? "/frequency" : "/forcing",
                 "a forced response needs both forcing and frequency");
         if (!request.has("forcing")) return;
         SweepForcing forced;
         forced.forcing = read_engine_order_forcing(request, false);
         require(forced.forcing.lift_amplitude != 0.0 || forced.forcing.moment_amplitude != 0.0,
                 "/forcing", "needs a lift_amplitude or a moment_amplitude other than 0");
         forced.options.frequencies_hz =
             read_sweep(request, "frequency", "frequencies", "Hz", kMaxForcedResponseFrequencies);
         sweep.forced = forced;
       },
       [&] {
         require(blades <= kMaxSweepBlades, "/blades",
                 "a sweep's mistuned rotors are limited to " + std::to_string(kMaxSweepBlades) +
                     " blades (every sample is a dense eigen-solve of the whole rotor)");
       },
       [&] { parsed.rotor = read_rotor_source(request, limits); }});
  check_nondimensional({sweep.nominal}, sweep.flow);
  return parsed;
}

nlohmann::json sample_json(const SweepSample& sample) {
  nlohmann::json magnification = nullptr;
  if (sample.magnification) {
    const AmplitudeMagnification& m = *sample.magnification;
    magnification = {
        {"h", m.h}, {"alpha", m.alpha}, {"h_blade", m.h_blade}, {"alpha_blade", m.alpha_blade}};
  }
  return {{"index", sample.index},
          {"seed", sample.seed},
          {"least_damping_ratio", sample.least_damping_ratio},
          {"least_damped_frequency_hz", sample.least_damped_frequency_hz},
          {"flutter", sample.flutter},
          {"magnification", std::move(magnification)}};
}

SweepSample sample_from_json(const nlohmann::json& record) {
  SweepSample sample;
  sample.index = record.at("index").get<int>();
  sample.seed = record.at("seed").get<std::uint64_t>();
  sample.least_damping_ratio = record.at("least_damping_ratio").get<double>();
  sample.least_damped_frequency_hz = record.at("least_damped_frequency_hz").get<double>();
  sample.flutter = record.at("flutter").get<bool>();
  const nlohmann::json& m = record.at("magnification");
  if (!m.is_null()) {
    sample.magnification =
        AmplitudeMagnification{m.at("h").get<double>(), m.at("alpha").get<double>(),
                               m.at("h_blade").get<int>(), m.at("alpha_blade").get<int>()};
  }
  return sample;
}

nlohmann::json tuned_json(const TunedReference& tuned) {
  const AeroelasticMode& mode = tuned.stability.least_damped.mode;
  return {{"least_damping_ratio", mode.damping_ratio},
          {"least_damped_frequency_hz", mode.frequency_hz},
          {"flutter", !tuned.stability.stable}};
}

nlohmann::json sweep_statistics_json(const MistuningSweep& sweep, const nlohmann::json& tuned,
                                     const SweepStatistics& statistics,
                                     const nlohmann::json& warnings) {
  nlohmann::json magnification = nullptr;
  if (statistics.magnification_h) {
    magnification = {{"h", distribution_json(*statistics.magnification_h)},
                     {"alpha", distribution_json(*statistics.magnification_alpha)},
                     {"whitehead_bound", statistics.whitehead_bound},
                     {"within_whitehead_bound",
                      statistics.magnification_h->max <= statistics.whitehead_bound &&
                          statistics.magnification_alpha->max <= statistics.whitehead_bound}};
  }
  const int worst = statistics.worst_index;
  const MistuningPattern pattern = sweep.pattern(worst);
  return {{"samples", statistics.samples},
          {"blades", sweep.blades},
          {"tuned", tuned},
          {"least_damping_ratio", distribution_json(statistics.least_damping_ratio)},
          {"flutter",
           {{"count", statistics.flutter.count},
            {"probability", statistics.flutter.estimate},
            {"confidence_95", {statistics.flutter.lower, statistics.flutter.upper}}}},
          {"magnification", std::move(magnification)},
          {"worst",
           {{"sample", worst},
            {"seed", sweep.patterns.empty() ? sample_seed(sweep.distribution.seed, worst) : 0},
            {"least_damping_ratio", statistics.least_damping_ratio.min},
            {"pattern", pattern_json(pattern)},
            {"mistuning", mistuning_json(sweep, pattern)}}},
          {"warnings", warnings}};
}

nlohmann::json mistuning_sweep_document(const nlohmann::json& body, const Limits& limits,
                                        Store* store) {
  return answering_input_errors([&] {
    const MistuningSweepRequest request = read_mistuning_sweep_request(body, limits);
    const RotorRequest rotor = resolve_rotor(request.rotor, store);
    const SweepOutcome outcome = run_sweep(request.sweep, rotor.aerodynamics);
    return sweep_statistics_json(request.sweep, tuned_json(outcome.tuned), outcome.statistics,
                                 rotor.warnings);
  });
}

}  // namespace indicial::service
