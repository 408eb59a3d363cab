#include "stability_request.h"

#include "indicial/stability.h"
#include "input_errors.h"
#include "mode_label.h"
#include "violations.h"

namespace indicial::service {
namespace {

nlohmann::json mode_json(const AeroelasticMode& mode) {
  return {{"frequency_hz", mode.frequency_hz},
          {"damping_ratio", mode.damping_ratio},
          {"decay_time", mode.decay_time ? nlohmann::json(*mode.decay_time) : nlohmann::json()},
          {"eigenvalue", complex_json(mode.eigenvalue)},
          {"label", mode_label(mode.bending_share)},
          {"bending_share", mode.bending_share}};
}

nlohmann::json modes_json(const std::vector<AeroelasticMode>& modes, bool& stable) {
  nlohmann::json list = nlohmann::json::array();
  for (const AeroelasticMode& mode : modes) {
    stable = stable && mode.eigenvalue.real() < 0.0;
    list.push_back(mode_json(mode));
  }
  return list;
}

// The modes of the whole rotor, each with where it lives.
nlohmann::json rotor_modes_json(const std::vector<RotorMode>& modes, bool& stable) {
  nlohmann::json list = nlohmann::json::array();
  for (const RotorMode& shape : modes) {
    stable = stable && shape.mode.eigenvalue.real() < 0.0;
    nlohmann::json mode = mode_json(shape.mode);
    mode["dominant_blade"] = shape.dominant_blade;
    mode["dominant_ibpa_deg"] = degrees(shape.dominant_ibpa);
    mode["participation"] = shape.blade_participation;
    list.push_back(std::move(mode));
  }
  return list;
}

}  // namespace

StabilityRequest read_stability_request(const nlohmann::json& body, const Limits& limits) {
  const ObjectReader request(body, "");
  const int blades = request.integer("blades", 1, limits.max_blades);
  StabilityRequest parsed;
  require_all({[&] { parsed.flow = read_flow(request); },
               [&] {
                 parsed.nominal = read_structure(request);
                 parsed.structure = read_blade_properties(request, blades);
                 parsed.interblade = read_interblade_coupling(request, blades);
                 require(
                     !(is_mistuned(parsed.structure) || couples_waves(parsed.interblade, blades)) ||
                         blades <= 128,
                     "/blades", "the mistuned rotor's eigen-analysis is limited to 128 blades");
               },
               [&] { parsed.coupling = read_aero_coupling(request); },
               [&] { parsed.rotor = read_rotor_source(request, limits); }});
  check_nondimensional(parsed.structure, parsed.flow);
  return parsed;
}

nlohmann::json stability_response(const StabilityRequest& request, const RotorRequest& rotor) {
  bool stable = true;
  nlohmann::json tuned = nlohmann::json::array();
  for (const IbpaModes& wave : tuned_rotor_modes(request.nominal, request.flow, rotor.aerodynamics,
                                                 request.coupling, request.interblade)) {
    tuned.push_back({{"ibpa_deg", degrees(wave.ibpa)}, {"modes", modes_json(wave.modes, stable)}});
  }
  nlohmann::json full = nullptr;
  const int blades = static_cast<int>(request.structure.size());
  if (is_mistuned(request.structure) || couples_waves(request.interblade, blades)) {
    bool full_stable = true;
    full = {{"modes",
             rotor_modes_json(rotor_mode_shapes(request.structure, request.flow, rotor.aerodynamics,
                                                request.coupling, request.interblade),
                              full_stable)}};
    stable = full_stable;
  }
  return {{"tuned", std::move(tuned)},
          {"mistuned", std::move(full)},
          {"stable", stable},
          {"warnings", rotor.warnings}};
}

nlohmann::json stability_document(const nlohmann::json& body, const Limits& limits, Store* store) {
  return answering_input_errors([&] {
    const StabilityRequest request = read_stability_request(body, limits);
    return stability_response(request, resolve_rotor(request.rotor, store));
  });
}

}  // namespace indicial::service
