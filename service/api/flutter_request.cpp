#include "flutter_request.h"

#include <string>

#include "indicial/flutter.h"
#include "indicial/input_error.h"
#include "indicial/nondimensional_range.h"
#include "input_errors.h"
#include "mode_label.h"
#include "sweep_request.h"
#include "violations.h"

namespace indicial::service {
namespace {

double positive_number(const ObjectReader& object, const char* key) {
  const double value = object.number(key);
  require(value > 0.0, object.pointer_to(key), "must be > 0");
  return value;
}

// The structure against the flow at the sweep's ends: the nondimensional quantities are
// monotonic in U, so the whole sweep is inside the envelope when both ends are.
void check_sweep_envelope(const FlutterRequest& request) {
  for (double velocity : {request.velocities.front(), request.velocities.back()}) {
    try {
      for (const BladeProperties& blade : request.blades) {
        validate_nondimensional(blade, {request.density, velocity, request.chord});
      }
    } catch (const InputError& error) {
      const bool velocity_to_blame =
          error.field() == "flow/velocity" || error.field().rfind("structure/", 0) == 0;
      throw RequestError(velocity_to_blame ? "/velocity" : "/" + error.field(),
                         "at U = " + std::to_string(velocity) + " m/s: " + error.what());
    }
  }
}

nlohmann::json optional_numbers(const std::vector<std::optional<double>>& values) {
  nlohmann::json list = nlohmann::json::array();
  for (const std::optional<double>& value : values) {
    list.push_back(value ? nlohmann::json(*value) : nlohmann::json());
  }
  return list;
}

nlohmann::json curve_json(const FlutterCurve& curve) {
  return {{"ibpa_deg", degrees(curve.ibpa)},
          {"mode", curve.mode},
          {"label", mode_label(curve.bending_share)},
          {"bending_share", curve.bending_share},
          {"frequency_hz", optional_numbers(curve.frequency_hz)},
          {"damping_ratio", optional_numbers(curve.damping_ratio)},
          {"reduced_frequency", optional_numbers(curve.reduced_frequency)}};
}

nlohmann::json determinant_check_json(const std::optional<FlutterDeterminantCheck>& check) {
  if (!check) return nullptr;
  return {{"relative_singular_value", check->relative_singular_value},
          {"fit_error_bound", check->fit_error_bound},
          {"damping_ratio", check->damping_ratio},
          {"frequency_hz", check->frequency_hz},
          {"eigenvalue", complex_json(check->eigenvalue)},
          {"iterations", check->iterations}};
}

nlohmann::json flutter_json(const FlutterAnalysis& analysis) {
  if (!analysis.flutter) return nullptr;
  const FlutterPoint& point = *analysis.flutter;
  return {{"velocity", point.velocity},
          {"frequency_hz", point.frequency_hz},
          {"ibpa_deg", degrees(point.ibpa)},
          {"mode", analysis.curves[point.curve].mode},
          {"label", mode_label(point.bending_share)},
          {"bending_share", point.bending_share},
          {"reduced_frequency", point.reduced_frequency},
          {"damping_ratio", point.damping_ratio},
          {"eigenvalue", complex_json(point.eigenvalue)},
          {"within_fit_range", point.within_fit_range},
          {"bracket", {point.bracket_low, point.bracket_high}},
          {"iterations", point.iterations},
          {"determinant_check", determinant_check_json(point.determinant_check)}};
}

nlohmann::json divergence_json(const FlutterAnalysis& analysis) {
  const std::optional<DivergencePoint>& point = analysis.divergence;
  if (!point) return nullptr;
  return {{"velocity", point->velocity},
          {"ibpa_deg", analysis.mistuned ? nlohmann::json() : nlohmann::json(degrees(point->ibpa))},
          {"bracket", {point->bracket_low, point->bracket_high}},
          {"iterations", point->iterations}};
}

}  // namespace

FlutterRequest read_flutter_request(const nlohmann::json& body, const Limits& limits) {
  const ObjectReader request(body, "");
  const int blades = request.integer("blades", 1, limits.max_blades);
  FlutterRequest parsed;
  require_all({[&] {
                 const ObjectReader flow = request.object("flow");
                 parsed.density = positive_number(flow, "density");
                 parsed.chord = positive_number(flow, "chord");
               },
               [&] {
                 parsed.structure = read_structure(request);
                 parsed.blades = read_blade_properties(request, blades);
                 require(!is_mistuned(parsed.blades) || blades <= kMaxMistunedFlutterBlades,
                         "/blades",
                         "the mistuned rotor's flutter sweep is limited to " +
                             std::to_string(kMaxMistunedFlutterBlades) + " blades");
               },
               [&] { parsed.coupling = read_aero_coupling(request); },
               [&] {
                 parsed.velocities =
                     read_sweep(request, "velocity", "velocities", "m/s", kMaxFlutterVelocities);
               },
               [&] { parsed.rotor = read_rotor_source(request, limits); }});
  check_sweep_envelope(parsed);
  return parsed;
}

nlohmann::json flutter_response(const FlutterRequest& request, const RotorRequest& rotor) {
  FlutterOptions options;
  options.velocities = request.velocities;
  options.density = request.density;
  options.chord = request.chord;
  options.coupling = request.coupling;
  options.fit_k_max = rotor.fit_k_max;
  FlutterCheckInput check{rotor.cascade.geometry, {}};
  if (request.rotor.fit) check.options = request.rotor.fit->settings.coefficients;
  const FlutterAnalysis analysis =
      is_mistuned(request.blades)
          ? mistuned_flutter_analysis(request.blades, rotor.aerodynamics, options)
          : flutter_analysis(request.structure, rotor.aerodynamics, options, check);
  nlohmann::json curves = nlohmann::json::array();
  for (const FlutterCurve& curve : analysis.curves) curves.push_back(curve_json(curve));
  return {{"velocity", analysis.velocities},     {"curves", std::move(curves)},
          {"flutter", flutter_json(analysis)},   {"divergence", divergence_json(analysis)},
          {"fit_k_max", rotor.fit_k_max},        {"eigen_solves", analysis.eigen_solves},
          {"sweep_warnings", analysis.warnings}, {"warnings", rotor.warnings},
          {"mistuned", analysis.mistuned}};
}

nlohmann::json flutter_document(const nlohmann::json& body, const Limits& limits, Store* store) {
  return answering_input_errors([&] {
    const FlutterRequest request = read_flutter_request(body, limits);
    return flutter_response(request, resolve_rotor(request.rotor, store));
  });
}

}  // namespace indicial::service
