#include "job_request.h"

#include <cmath>

#include "damping_summary.h"
#include "friction_request.h"
#include "input_errors.h"
#include "store.h"
#include "violations.h"

namespace indicial::service {
namespace {

// initial[key]: exactly B numbers, scaled (degrees to radians); missing means zeros.
std::vector<double> read_initial(const ObjectReader& initial, const char* key, int blades,
                                 double scale) {
  if (!initial.has(key)) return {};
  std::vector<double> values = initial.numbers(key);
  require(static_cast<int>(values.size()) == blades, initial.pointer_to(key),
          "must have exactly " + std::to_string(blades) + " entries, one per blade");
  for (double& value : values) value *= scale;
  return values;
}

struct MarchShape {
  int blades;
  MarchOptions settings;
  bool friction = false;  // two more histories per blade
};

MarchShape read_march_shape(const ObjectReader& request, const Limits& limits) {
  MarchShape shape{request.integer("blades", 1, limits.max_blades), {}, request.has("friction")};
  const ObjectReader time = request.object("time");
  shape.settings.end_time = time.number("end");
  require(shape.settings.end_time > 0.0, time.pointer_to("end"), "must be > 0");
  shape.settings.steps = time.integer("steps", 1, limits.max_steps);
  shape.settings.max_internal_steps = limits.max_steps;
  if (request.has("aero")) {
    const ObjectReader aero = request.object("aero");
    shape.settings.coupling = aero.boolean_or("coupling", true);
    if (aero.has("convolution")) {
      const std::string convolution = aero.string("convolution");
      require(convolution == "recursive" || convolution == "direct", aero.pointer_to("convolution"),
              "must be \"recursive\" or \"direct\"");
      shape.settings.convolution = convolution == "direct" ? MarchOptions::Convolution::direct
                                                           : MarchOptions::Convolution::recursive;
    }
    if (aero.has("history_steps") && !aero.at("history_steps").is_null()) {
      shape.settings.history_steps = aero.integer("history_steps", 1, limits.max_steps);
    }
  }
  if (request.has("output")) {
    shape.settings.output_every =
        request.object("output").integer_or("every", 1, 1, limits.max_steps);
  }
  return shape;
}

std::int64_t output_values(const MarchShape& shape) {
  const std::int64_t samples = shape.settings.steps / shape.settings.output_every + 2;
  return samples * (1 + (shape.friction ? 6 : 4) * static_cast<std::int64_t>(shape.blades));
}

// request["initial"]: per-blade displacements and velocities (SI, radians); zeros when absent.
InitialConditions read_initial_conditions(const ObjectReader& request, int blades) {
  InitialConditions conditions;
  if (!request.has("initial")) return conditions;
  const ObjectReader initial = request.object("initial");
  const double per_degree = kPi / 180.0;
  require_all(
      {[&] { conditions.h = read_initial(initial, "h", blades, 1.0); },
       [&] { conditions.alpha = read_initial(initial, "alpha_deg", blades, per_degree); },
       [&] { conditions.h_dot = read_initial(initial, "h_dot", blades, 1.0); },
       [&] { conditions.alpha_dot = read_initial(initial, "alpha_dot_deg", blades, per_degree); }});
  return conditions;
}

// request["forcing"]: the engine-order excitation, if any.
std::optional<EngineOrderForcing> read_forcing(const ObjectReader& request) {
  if (!request.has("forcing")) return std::nullopt;
  return read_engine_order_forcing(request, true);
}

// The cost of the march within the limits: output volume, direct convolution work.
void check_march_cost(const MarchShape& shape, const Limits& limits) {
  const std::int64_t values = output_values(shape);
  require(values <= limits.max_output_values, "/output/every",
          "the result would hold " + std::to_string(values) + " numbers, over max_output_values " +
              std::to_string(limits.max_output_values) +
              ": raise output.every or lower time.steps");
  if (shape.settings.convolution == MarchOptions::Convolution::direct) {
    const std::int64_t history = shape.settings.history_steps.value_or(shape.settings.steps);
    const std::int64_t work = history * shape.settings.steps * shape.blades;
    require(work <= 4'000'000'000LL, "/aero/history_steps",
            "direct convolution over " + std::to_string(history) + " steps of history for " +
                std::to_string(shape.settings.steps) + " steps would take too long: bound it");
  }
}

// The rotor within the nondimensional envelope and its march within the internal-step budget,
// as far as it is known before the fit: exactly for a stored fit, else from the forcing alone.
void check_march_budget(const MarchShape& shape, const std::vector<BladeProperties>& blades,
                        const InterbladeCoupling& interblade, const FrictionDampers& friction,
                        const FlowConditions& flow,
                        const std::optional<EngineOrderForcing>& forcing,
                        const std::optional<RotorAeroModel>& model) {
  check_nondimensional(blades, flow);
  answering_input_errors([&] {
    march_internal_steps(blades, flow, model ? &*model : nullptr, shape.settings, forcing,
                         interblade, friction);
  });
}

}  // namespace

EngineOrderForcing read_engine_order_forcing(const ObjectReader& request, bool with_frequency) {
  const ObjectReader forcing = request.object("forcing");
  EngineOrderForcing excitation;
  excitation.engine_order = forcing.integer("engine_order", -100000, 100000);
  if (with_frequency) {
    excitation.frequency_hz = forcing.number("frequency_hz");
    require(excitation.frequency_hz >= 0.0, forcing.pointer_to("frequency_hz"), "must be >= 0");
  }
  excitation.lift_amplitude = forcing.number_or("lift_amplitude", 0.0);
  excitation.moment_amplitude = forcing.number_or("moment_amplitude", 0.0);
  return excitation;
}

void check_job_limits(const nlohmann::json& body, const Limits& limits) {
  check_march_cost(read_march_shape(ObjectReader(body, ""), limits), limits);
}

JobRequest read_job_request(const nlohmann::json& body, const Limits& limits, Store* store) {
  const ObjectReader request(body, "");
  const MarchShape shape = read_march_shape(request, limits);
  check_march_cost(shape, limits);
  JobRequest job;
  job.settings = shape.settings;
  job.flow = read_flow(request);
  job.structure = read_blade_properties(request, shape.blades);
  job.interblade = read_interblade_coupling(request, shape.blades);
  job.friction = read_friction(request, shape.blades);
  job.initial = read_initial_conditions(request, shape.blades);
  job.forcing = read_forcing(request);
  job.rotor = read_rotor_request(request, limits, store);
  check_march_budget(shape, job.structure, job.interblade, job.friction, job.flow, job.forcing,
                     job.rotor.aerodynamics);
  return job;
}

std::optional<nlohmann::json> march_document(const JobRequest& job, const JobProgress& progress) {
  ProgressCallback marching;
  if (progress) marching = [&progress](double done) { return progress(JobPhase::kMarching, done); };
  const MarchResult result =
      march(job.structure, job.flow, job.rotor.aerodynamics, job.initial, job.settings, job.forcing,
            marching, job.interblade, job.friction);
  if (result.summary.cancelled) return std::nullopt;
  if (progress && !progress(JobPhase::kChecking, 1.0)) return std::nullopt;
  const MarchHistories& histories = result.histories;
  nlohmann::json blades = nlohmann::json::array();
  for (int n = 0; n < static_cast<int>(histories.h.cols()); ++n) {
    std::vector<double> alpha_deg = MarchHistories::of_blade(histories.alpha, n);
    for (double& value : alpha_deg) value *= 180.0 / kPi;
    blades.push_back({{"blade", n},
                      {"h", MarchHistories::of_blade(histories.h, n)},
                      {"alpha_deg", std::move(alpha_deg)},
                      {"lift", MarchHistories::of_blade(histories.lift, n)},
                      {"moment", MarchHistories::of_blade(histories.moment, n)}});
    if (result.friction) {
      blades.back()["friction_lift"] = MarchHistories::of_blade(histories.friction_lift, n);
      blades.back()["friction_moment"] = MarchHistories::of_blade(histories.friction_moment, n);
    }
  }
  const MarchSummary& summary = result.summary;
  DampingReport report = damping_report(job, histories);
  nlohmann::json document{{"t", histories.t},
                          {"blades", std::move(blades)},
                          {"summary", std::move(report.summary)},
                          {"warnings", job.rotor.warnings},
                          {"timing",
                           {{"march_seconds", summary.march_seconds},
                            {"steps", summary.steps},
                            {"internal_steps", summary.internal_steps}}}};
  if (!report.stability.is_null()) document["stability"] = std::move(report.stability);
  if (result.friction) {
    document["friction"] = friction_document(*result.friction, job.friction.amplitude_window);
  }
  return document;
}

void check_job_request(const nlohmann::json& body, const Limits& limits, const Store* store) {
  const ObjectReader request(body, "");
  const int blades = request.integer("blades", 1, limits.max_blades);
  std::optional<MarchShape> shape;
  std::optional<FlowConditions> flow;
  std::vector<BladeProperties> structure;
  InterbladeCoupling interblade;
  FrictionDampers friction;
  std::optional<EngineOrderForcing> forcing;
  std::optional<RotorAeroModel> model;
  require_all({[&] {
                 shape = read_march_shape(request, limits);
                 check_march_cost(*shape, limits);
               },
               [&] { flow = read_flow(request); },
               [&] {
                 structure = read_blade_properties(request, blades);
                 interblade = read_interblade_coupling(request, blades);
                 friction = read_friction(request, blades);
               },
               [&] { read_initial_conditions(request, blades); },
               [&] { forcing = read_forcing(request); },
               [&] { model = check_rotor_source(read_rotor_source(request, limits), store); }});
  check_march_budget(*shape, structure, interblade, friction, *flow, forcing, model);
}

std::optional<nlohmann::json> job_result_document(const nlohmann::json& body, const Limits& limits,
                                                  Store* store, const JobProgress& progress) {
  if (progress && !progress(JobPhase::kFitting, 0.0)) return std::nullopt;
  return answering_input_errors(
      [&] { return march_document(read_job_request(body, limits, store), progress); });
}

}  // namespace indicial::service
