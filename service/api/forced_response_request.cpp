#include "forced_response_request.h"

#include <cmath>
#include <optional>
#include <string>

#include "indicial/cascade.h"
#include "indicial/forced_response.h"
#include "indicial/stability.h"
#include "input_errors.h"
#include "job_request.h"
#include "sweep_request.h"
#include "violations.h"

namespace indicial::service {
namespace {

std::string blade_list(const std::vector<int>& blades) {
  std::string list;
  for (int n : blades) list += (list.empty() ? "" : ", ") + std::to_string(n);
  return list;
}

nlohmann::json peak_json(const AmplitudePeak& peak, double scale) {
  return {{"amplitude", peak.amplitude * scale},
          {"frequency_hz", peak.frequency_hz},
          {"at_sweep_end", peak.at_sweep_end}};
}

nlohmann::json peaks_json(const BladePeaks& peaks) {
  return {{"h", peak_json(peaks.h, 1.0)}, {"alpha_deg", peak_json(peaks.alpha, degrees(1.0))}};
}

// One blade's curves over the sweep: x(t) = amplitude cos(2 pi f t + phase).
nlohmann::json blade_json(const ForcedResponse& response, int blade) {
  nlohmann::json h_amplitude = nlohmann::json::array(), h_phase = nlohmann::json::array();
  nlohmann::json alpha_amplitude = nlohmann::json::array(), alpha_phase = nlohmann::json::array();
  for (const std::vector<BladeHarmonic>& at_frequency : response.harmonics) {
    const BladeHarmonic& x = at_frequency[blade];
    h_amplitude.push_back(std::abs(x.h));
    h_phase.push_back(degrees(std::arg(x.h)));
    alpha_amplitude.push_back(degrees(std::abs(x.alpha)));
    alpha_phase.push_back(degrees(std::arg(x.alpha)));
  }
  return {{"blade", blade},
          {"h", {{"amplitude", std::move(h_amplitude)}, {"phase_deg", std::move(h_phase)}}},
          {"alpha_deg",
           {{"amplitude", std::move(alpha_amplitude)}, {"phase_deg", std::move(alpha_phase)}}},
          {"peak", peaks_json(response.peaks[blade])}};
}

// Warnings: frequencies beyond the fit's k range, peaks at the sweep's ends, an unstable rotor.
nlohmann::json sweep_warnings(const ForcedResponseRequest& request, const RotorRequest& rotor,
                              const ForcedResponse& response, const RotorStability& stability) {
  nlohmann::json warnings = nlohmann::json::array();
  const double to_k = 2.0 * kPi * request.flow.chord / request.flow.velocity;
  int beyond = 0;
  for (double f : request.frequencies_hz)
    beyond += rotor.fit_k_max > 0.0 && f * to_k > rotor.fit_k_max;
  if (beyond > 0) {
    warnings.push_back(
        std::to_string(beyond) + " of the " + std::to_string(request.frequencies_hz.size()) +
        " frequencies lie above " + std::to_string(rotor.fit_k_max / to_k) +
        " Hz, beyond the fit's reduced-frequency range k <= " + std::to_string(rotor.fit_k_max) +
        ": their aerodynamics are extrapolated; refit with a larger k_max");
  }
  for (const char* dof : {"h", "alpha"}) {
    std::vector<int> at_end;
    for (std::size_t n = 0; n < response.peaks.size(); ++n) {
      const BladePeaks& peaks = response.peaks[n];
      if ((dof[0] == 'h' ? peaks.h : peaks.alpha).at_sweep_end)
        at_end.push_back(static_cast<int>(n));
    }
    if (!at_end.empty()) {
      warnings.push_back(std::string("the largest |") + dof + "| of blade(s) " +
                         blade_list(at_end) +
                         " lies at an end of the sweep, not at a resonance: widen the sweep");
    }
  }
  if (!stability.stable) {
    warnings.push_back("the rotor is unstable (mode at " +
                       std::to_string(stability.least_damped.mode.frequency_hz) +
                       " Hz, damping ratio " +
                       std::to_string(stability.least_damped.mode.damping_ratio) +
                       "): its motion grows instead of settling to this steady response");
  }
  return warnings;
}

}  // namespace

ForcedResponseRequest read_forced_response_request(const nlohmann::json& body,
                                                   const Limits& limits) {
  const ObjectReader request(body, "");
  const int blades = request.integer("blades", 1, limits.max_blades);
  ForcedResponseRequest parsed;
  require_all(
      {[&] { parsed.flow = read_flow(request); },
       [&] {
         parsed.nominal = read_structure(request);
         parsed.structure = read_blade_properties(request, blades);
         parsed.interblade = read_interblade_coupling(request, blades);
         const bool whole_rotor =
             is_mistuned(parsed.structure) || couples_waves(parsed.interblade, blades);
         require(!whole_rotor || blades <= kMaxMistunedForcedBlades, "/blades",
                 "the mistuned rotor's forced response is limited to " +
                     std::to_string(kMaxMistunedForcedBlades) + " blades");
       },
       [&] { parsed.coupling = read_aero_coupling(request); },
       [&] {
         parsed.forcing = read_engine_order_forcing(request, false);
         require(parsed.forcing.lift_amplitude != 0.0 || parsed.forcing.moment_amplitude != 0.0,
                 "/forcing", "needs a lift_amplitude or a moment_amplitude other than 0");
       },
       [&] {
         parsed.frequencies_hz =
             read_sweep(request, "frequency", "frequencies", "Hz", kMaxForcedResponseFrequencies);
       },
       [&] { parsed.rotor = read_rotor_source(request, limits); }});
  check_nondimensional(parsed.structure, parsed.flow);
  check_nondimensional({parsed.nominal}, parsed.flow);
  return parsed;
}

nlohmann::json forced_response_response(const ForcedResponseRequest& request,
                                        const RotorRequest& rotor) {
  ForcedResponseOptions options;
  options.frequencies_hz = request.frequencies_hz;
  options.coupling = request.coupling;
  const RotorAeroModel& model = rotor.aerodynamics;
  const ForcedResponse response = forced_response(request.structure, request.flow, model,
                                                  request.forcing, options, request.interblade);
  const bool mistuned = is_mistuned(request.structure);
  const std::vector<BladeProperties> tuned_blades(request.structure.size(), request.nominal);
  std::optional<ForcedResponse> nominal_rotor;  // the tuned rotor when it is not the one solved
  if (tuned_blades != request.structure) {
    nominal_rotor = forced_response(tuned_blades, request.flow, model, request.forcing, options,
                                    request.interblade);
  }
  const ForcedResponse& tuned = nominal_rotor ? *nominal_rotor : response;
  nlohmann::json magnification = nullptr;
  if (mistuned) {
    const AmplitudeMagnification m = amplitude_magnification(response, tuned);
    magnification = {
        {"h", m.h}, {"alpha", m.alpha}, {"h_blade", m.h_blade}, {"alpha_blade", m.alpha_blade}};
  }
  const RotorStability stability =
      rotor_stability(request.structure, request.flow, model, request.coupling, request.interblade);
  nlohmann::json blades = nlohmann::json::array();
  for (int n = 0; n < static_cast<int>(request.structure.size()); ++n) {
    blades.push_back(blade_json(response, n));
  }
  const int b = static_cast<int>(request.structure.size());
  return {{"frequency_hz", response.frequencies_hz},
          {"engine_order", request.forcing.engine_order},
          {"forced_ibpa_deg", 360.0 * response.forced_wave / b},
          {"mistuned", mistuned},
          {"blades", std::move(blades)},
          {"tuned_peak", peaks_json(tuned.peaks.front())},
          {"magnification", std::move(magnification)},
          {"stable", stability.stable},
          {"fit_k_max", rotor.fit_k_max},
          {"solves", response.solves + (nominal_rotor ? nominal_rotor->solves : 0)},
          {"sweep_warnings", sweep_warnings(request, rotor, response, stability)},
          {"warnings", rotor.warnings}};
}

nlohmann::json forced_response_document(const nlohmann::json& body, const Limits& limits,
                                        Store* store) {
  return answering_input_errors([&] {
    const ForcedResponseRequest request = read_forced_response_request(body, limits);
    return forced_response_response(request, resolve_rotor(request.rotor, store));
  });
}

}  // namespace indicial::service
