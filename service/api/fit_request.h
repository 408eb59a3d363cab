// POST /v1/fits and `indicial fit`: the fit request, its cache identity and its documents.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cascade_request.h"
#include "indicial/cascade_fit.h"

namespace indicial::service {

struct FitRequest {
  CascadeInput cascade;
  RotorSelection rotor;
  CascadeFitOptions settings;  // coefficients.terms absent: chosen by the solver
  bool auto_poles = false;     // "poles": "auto"
};

// request["fit"]: {"poles": 1..4 | "auto", "tolerance", "k_max", "samples"} with defaults
// 2, 1e-3, 10, 101; and request["options"]["terms"].
// compressible (mach > 0) turns the damped-harmonic terms on unless fit/damped_harmonic says no.
CascadeFitOptions read_fit_settings(const ObjectReader& request, bool& auto_poles,
                                    bool compressible);

// 422 at /fit/samples when a fit at mach > 0 would compute more coefficient rows (folded phase
// angles x samples) than limits.max_compressible_coefficient_rows.
void check_compressible_fit_rows(const FitRequest& request, const Limits& limits);

// 422 at `pointer` naming the first fit of the document that misses its tolerance.
void require_fits_meet_tolerance(const nlohmann::json& document, const std::string& pointer);

FitRequest read_fit_request(const nlohmann::json& body, const Limits& limits);

// The fit a job, stability or forces request asks for with its "fit" field: the rotor of
// request["blades"].
FitRequest fit_request_for_rotor(const ObjectReader& request, const CascadeInput& cascade,
                                 int blades);

// The canonical identity of a fit: typed geometry and settings and the engine's version.
nlohmann::json fit_identity(const FitRequest& request);

// The settings as the response states them.
nlohmann::json fit_settings_json(const FitRequest& request);

// The fits of a fit document that miss its tolerance (max error > fit.tolerance): a list of
// {coefficient, ibpa_deg, max_error, tolerance, message}, empty when every fit meets it.
nlohmann::json fit_warnings(const nlohmann::json& document);

// Fits the cascade and writes the response document (without its "cache" field).
nlohmann::json compute_fit_document(const FitRequest& request, const std::string& id);

// One coefficient's fit of a stored fit document ({mu, nu, a, errors}); throws RequestError
// (pointer `pointer`) when it cannot be read.
RationalFit fit_from_json(const nlohmann::json& value, CoefficientForm form,
                          const std::string& pointer);

// The rotor model of a stored fit document, for a rotor of `blades` blades; throws
// RequestError (pointer `pointer`) when the document does not describe such a rotor.
RotorAeroModel rotor_model_from_fit_document(const nlohmann::json& document, int blades,
                                             const std::string& pointer);

}  // namespace indicial::service
