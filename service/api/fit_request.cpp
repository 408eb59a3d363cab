#include "fit_request.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <optional>
#include <sstream>

#include "coefficients_request.h"
#include "indicial/coefficients.h"
#include "utc_time.h"
#include "violations.h"

namespace indicial::service {
namespace {

const char* form_name(CoefficientForm form) {
  return form == CoefficientForm::bending ? "bending" : "pitching";
}

nlohmann::json fit_result_json(const RationalFit& fit) {
  nlohmann::json a = nlohmann::json::array();
  for (const Complex& value : fit.a) a.push_back(complex_json(value));
  nlohmann::json result = {{"form", form_name(fit.form)},
                           {"poles", fit.poles()},
                           {"mu", fit.mu},
                           {"a", std::move(a)},
                           {"rms_error", fit.rms_error},
                           {"max_error", fit.max_error},
                           {"condition_number", fit.condition_number},
                           {"meets_tolerance", fit.meets_tolerance}};
  if (fit.damped_terms() > 0) {
    nlohmann::json nu = nlohmann::json::array();
    for (const Complex& rate : fit.nu) nu.push_back(complex_json(rate));
    result["damped_terms"] = fit.damped_terms();
    result["nu"] = std::move(nu);
  }
  return result;
}

// The requested Galerkin terms, or "auto" when the solver chooses them.
nlohmann::json requested_terms_json(const FitRequest& request) {
  const std::optional<int>& terms = request.settings.coefficients.terms;
  return terms ? nlohmann::json(*terms) : nlohmann::json("auto");
}

}  // namespace

RationalFit fit_from_json(const nlohmann::json& value, CoefficientForm form,
                          const std::string& pointer) {
  RationalFit fit;
  fit.form = form;
  try {
    fit.mu = value.at("mu").get<std::vector<double>>();
    if (value.contains("nu")) {
      for (const auto& nu : value.at("nu"))
        fit.nu.emplace_back(nu.at("re").get<double>(), nu.at("im").get<double>());
    }
    for (const auto& a : value.at("a"))
      fit.a.emplace_back(a.at("re").get<double>(), a.at("im").get<double>());
    fit.rms_error = value.at("rms_error").get<double>();
    fit.max_error = value.at("max_error").get<double>();
    fit.condition_number = value.at("condition_number").get<double>();
    fit.meets_tolerance = value.at("meets_tolerance").get<bool>();
  } catch (const nlohmann::json::exception&) {
    throw RequestError(pointer, "names a stored fit that cannot be read");
  }
  const std::size_t expected =
      fit.mu.size() + (form == CoefficientForm::bending ? 2 : 3) + fit.nu.size();
  require(fit.a.size() == expected, pointer, "names a stored fit that cannot be read");
  return fit;
}

nlohmann::json fit_warnings(const nlohmann::json& document) {
  nlohmann::json warnings = nlohmann::json::array();
  const nlohmann::json& settings = document.at("fit");
  const double tolerance = settings.contains("damped_tolerance")
                               ? settings.at("damped_tolerance").get<double>()
                               : settings.at("tolerance").get<double>();
  for (const nlohmann::json& entry : document.at("ibpas")) {
    for (const char* name : {"C_Lh", "C_La", "C_Mh", "C_Ma"}) {
      const nlohmann::json& fit = entry.at(name);
      if (fit.at("meets_tolerance").get<bool>()) continue;
      const double error = fit.at("max_error").get<double>();
      const double ibpa_deg = entry.at("ibpa_deg").get<double>();
      std::ostringstream message;
      message << "the fit of " << name << " at IBPA " << ibpa_deg << " deg misses its tolerance: "
              << "max error " << error << " > " << tolerance;
      warnings.push_back({{"coefficient", name},
                          {"ibpa_deg", ibpa_deg},
                          {"max_error", error},
                          {"tolerance", tolerance},
                          {"message", message.str()}});
    }
  }
  return warnings;
}

void check_compressible_fit_rows(const FitRequest& request, const Limits& limits) {
  if (request.cascade.geometry.mach == 0.0) return;
  // The coefficient rows a compressible fit computes: one per folded phase angle and sample.
  std::vector<double> folded;
  for (double ibpa : request.rotor.ibpas) {
    const double angle = std::min(ibpa, 2.0 * kPi - ibpa);
    if (std::none_of(folded.begin(), folded.end(),
                     [&](double f) { return std::abs(f - angle) < 1e-12; })) {
      folded.push_back(angle);
    }
  }
  const std::int64_t rows = static_cast<std::int64_t>(folded.size()) * request.settings.samples;
  require(rows <= limits.max_compressible_coefficient_rows, "/fit/samples",
          "a fit at mach > 0 computes phase angles x samples = " + std::to_string(rows) +
              " coefficient rows, over the limit of " +
              std::to_string(limits.max_compressible_coefficient_rows) +
              ": lower fit.samples or the blade count");
}

void require_fits_meet_tolerance(const nlohmann::json& document, const std::string& pointer) {
  const nlohmann::json warnings = fit_warnings(document);
  if (warnings.empty()) return;
  throw RequestError(pointer, warnings.front().at("message").get<std::string>() +
                                  ": raise fit/max_damped_poles or fit/damped_tolerance, or "
                                  "lower fit/k_max");
}

CascadeFitOptions read_fit_settings(const ObjectReader& request, bool& auto_poles,
                                    bool compressible) {
  CascadeFitOptions settings;
  settings.coefficients.terms = read_solver_terms(request);
  auto_poles = false;
  settings.rational.poles = 2;
  settings.rational.damped_harmonic = compressible;
  if (request.has("fit")) {
    const ObjectReader fit = request.object("fit");
    require_all(
        {[&] {
           if (fit.has("poles") && fit.at("poles").is_string()) {
             require(fit.string("poles") == "auto", fit.pointer_to("poles"),
                     "must be an integer from 1 to 4 or \"auto\"");
             auto_poles = true;
             settings.rational.poles = 0;
           } else {
             settings.rational.poles = fit.integer_or("poles", 2, 1, 4);
           }
         },
         [&] {
           settings.rational.tolerance = fit.number_or("tolerance", 1e-3);
           require(settings.rational.tolerance > 0.0, fit.pointer_to("tolerance"), "must be > 0");
         },
         [&] {
           settings.k_max = fit.number_or("k_max", 10.0);
           require(settings.k_max > 0.0 && settings.k_max <= 50.0, fit.pointer_to("k_max"),
                   "must be > 0 and <= 50");
         },
         [&] { settings.samples = fit.integer_or("samples", 101, 5, 2001); },
         [&] {
           settings.rational.damped_harmonic = fit.boolean_or("damped_harmonic", compressible);
         },
         [&] {
           settings.rational.damped_tolerance = fit.number_or("damped_tolerance", 0.02);
           require(settings.rational.damped_tolerance > 0.0 &&
                       settings.rational.damped_tolerance <= 1.0,
                   fit.pointer_to("damped_tolerance"), "must be > 0 and <= 1");
         },
         [&] {
           settings.rational.max_damped_poles = fit.integer_or("max_damped_poles", 48, 2, 60);
         },
         [&] {
           settings.rational.min_damping_ratio = fit.number_or("min_damping_ratio", 0.05);
           require(settings.rational.min_damping_ratio >= 0.01 &&
                       settings.rational.min_damping_ratio <= 0.9,
                   fit.pointer_to("min_damping_ratio"), "must lie in [0.01, 0.9]");
         }});
  }
  return settings;
}

FitRequest read_fit_request(const nlohmann::json& body, const Limits& limits) {
  const ObjectReader request(body, "");
  FitRequest parsed;
  parsed.cascade = read_cascade(request);
  parsed.rotor = read_rotor(request, limits, true);
  parsed.settings =
      read_fit_settings(request, parsed.auto_poles, parsed.cascade.geometry.mach > 0.0);
  check_compressible_fit_rows(parsed, limits);
  return parsed;
}

FitRequest fit_request_for_rotor(const ObjectReader& request, const CascadeInput& cascade,
                                 int blades) {
  FitRequest parsed;
  parsed.cascade = cascade;
  parsed.rotor.blades = blades;
  for (int l = 0; l < blades; ++l) parsed.rotor.ibpas_deg.push_back(360.0 * l / blades);
  parsed.rotor.ibpas = rotor_ibpas(blades);
  parsed.settings = read_fit_settings(request, parsed.auto_poles, cascade.geometry.mach > 0.0);
  return parsed;
}

nlohmann::json fit_settings_json(const FitRequest& request) {
  const CascadeFitOptions& settings = request.settings;
  nlohmann::json json = {{"poles", request.auto_poles ? nlohmann::json("auto")
                                                      : nlohmann::json(settings.rational.poles)},
                         {"tolerance", settings.rational.tolerance},
                         {"k_max", settings.k_max},
                         {"samples", settings.samples}};
  // Only damped-harmonic fits name their settings: real-lag identities stay as they were.
  if (settings.rational.damped_harmonic) {
    json["damped_harmonic"] = true;
    json["damped_tolerance"] = settings.rational.damped_tolerance;
    json["max_damped_poles"] = settings.rational.max_damped_poles;
    json["min_damping_ratio"] = settings.rational.min_damping_ratio;
  }
  return json;
}

nlohmann::json fit_identity(const FitRequest& request) {
  nlohmann::json cascade = cascade_json(request.cascade);
  // Mach is part of the geometry; at its default the identity stays that of earlier versions.
  if (request.cascade.geometry.mach == 0.0) cascade.erase("mach");
  nlohmann::json identity = {{"cascade", cascade},
                             {"ibpa_deg", request.rotor.ibpas_deg},
                             {"fit", fit_settings_json(request)},
                             {"terms", requested_terms_json(request)},
                             {"engine_version", INDICIAL_VERSION}};
  if (request.rotor.blades) identity["blades"] = *request.rotor.blades;
  return identity;
}

nlohmann::json compute_fit_document(const FitRequest& request, const std::string& id) {
  const CascadeFit fitted =
      fit_cascade(request.cascade.geometry, request.rotor.ibpas, request.settings);
  const std::vector<IbpaModel>& models = fitted.models;
  nlohmann::json ibpas = nlohmann::json::array();
  for (std::size_t l = 0; l < models.size(); ++l) {
    ibpas.push_back({{"ibpa_deg", request.rotor.ibpas_deg[l]},
                     {"C_Lh", fit_result_json(models[l].lift_h)},
                     {"C_La", fit_result_json(models[l].lift_alpha)},
                     {"C_Mh", fit_result_json(models[l].moment_h)},
                     {"C_Ma", fit_result_json(models[l].moment_alpha)}});
  }
  nlohmann::json document = {{"id", id},
                             {"engine_version", INDICIAL_VERSION},
                             {"created", utc_now()},
                             {"cascade", cascade_json(request.cascade)},
                             {"ibpa_deg", request.rotor.ibpas_deg},
                             {"fit", fit_settings_json(request)},
                             {"terms", fitted.samples.terms},
                             {"accuracy_estimate", fitted.samples.accuracy_estimate},
                             {"ibpas", std::move(ibpas)}};
  if (request.rotor.blades) document["blades"] = *request.rotor.blades;
  document["warnings"] = fit_warnings(document);
  return document;
}

RotorAeroModel rotor_model_from_fit_document(const nlohmann::json& document, int blades,
                                             const std::string& pointer) {
  require(document.contains("blades") && document["blades"] == blades, pointer,
          "names a fit that is not of a " + std::to_string(blades) + "-bladed rotor");
  RotorAeroModel model;
  const std::vector<double> ibpas = rotor_ibpas(blades);
  for (int l = 0; l < blades; ++l) {
    const nlohmann::json& entry = document.at("ibpas").at(l);
    model.ibpas.push_back({ibpas[l],
                           fit_from_json(entry.at("C_Lh"), CoefficientForm::bending, pointer),
                           fit_from_json(entry.at("C_La"), CoefficientForm::pitching, pointer),
                           fit_from_json(entry.at("C_Mh"), CoefficientForm::bending, pointer),
                           fit_from_json(entry.at("C_Ma"), CoefficientForm::pitching, pointer)});
  }
  return model;
}

}  // namespace indicial::service
