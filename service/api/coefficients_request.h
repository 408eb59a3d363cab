// POST /v1/coefficients and `indicial coefficients`: request and response documents.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "cascade_request.h"
#include "indicial/coefficients.h"

namespace indicial::service {

struct CoefficientsRequest {
  CascadeInput cascade;
  RotorSelection rotor;
  std::vector<double> reduced_frequencies;
  std::optional<int> terms;  // Galerkin terms; absent: chosen by the solver's error estimate
  bool gust = false;         // also C_Lw, C_Mw and the acoustic modes of every row
};

// The Galerkin resolution of request["options"] ({"terms": 4..128}), absent when not given.
std::optional<int> read_solver_terms(const ObjectReader& request);

// request["reduced_frequencies"]: {"min", "max", "count"} or an array; default 101 on [-10, 10].
std::vector<double> read_reduced_frequencies(const ObjectReader& request, const Limits& limits);

CoefficientsRequest read_coefficients_request(const nlohmann::json& body, const Limits& limits);

// Computes and writes the response document; `abandon` may stop the computation.
nlohmann::json coefficients_response(const CoefficientsRequest& request,
                                     const AbandonCheck& abandon = {});

// POST /v1/coefficients and `indicial coefficients`: the response document of a request.
nlohmann::json coefficients_document(const nlohmann::json& body, const Limits& limits,
                                     const AbandonCheck& abandon = {});

}  // namespace indicial::service
