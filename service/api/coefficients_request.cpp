#include "coefficients_request.h"

#include <cmath>

#include "indicial/frequency_grid.h"
#include "input_errors.h"

namespace indicial::service {

std::optional<int> read_solver_terms(const ObjectReader& request) {
  if (!request.has("options")) return std::nullopt;
  const ObjectReader options = request.object("options");
  if (!options.has("terms")) return std::nullopt;
  return options.integer("terms", 4, 128);
}

std::vector<double> read_reduced_frequencies(const ObjectReader& request, const Limits& limits) {
  constexpr const char* key = "reduced_frequencies";
  const std::string pointer = request.pointer_to(key);
  std::vector<double> frequencies;
  if (!request.has(key)) {
    frequencies = evenly_spaced(-10.0, 10.0, 101);
  } else if (request.at(key).is_array()) {
    frequencies = request.numbers(key);
    require(!frequencies.empty(), pointer, "must not be empty");
  } else {
    const ObjectReader range = request.object(key);
    const double low = range.number("min");
    const double high = range.number("max");
    const int count = range.integer("count", 1, limits.max_frequencies);
    require(high >= low, range.pointer_to("max"), "must be >= min");
    require(count == 1 || high > low, range.pointer_to("count"), "must be 1 when min == max");
    frequencies = evenly_spaced(low, high, count);
  }
  require(static_cast<int>(frequencies.size()) <= limits.max_frequencies, pointer,
          "must have at most " + std::to_string(limits.max_frequencies) + " frequencies");
  for (std::size_t i = 0; i < frequencies.size(); ++i) {
    require(std::abs(frequencies[i]) <= 100.0, pointer,
            "reduced frequencies must lie within [-100, 100]");
  }
  return frequencies;
}

CoefficientsRequest read_coefficients_request(const nlohmann::json& body, const Limits& limits) {
  const ObjectReader request(body, "");
  CoefficientsRequest parsed;
  parsed.cascade = read_cascade(request);
  parsed.rotor = read_rotor(request, limits, true);
  parsed.reduced_frequencies = read_reduced_frequencies(request, limits);
  parsed.terms = read_solver_terms(request);
  const auto rows =
      static_cast<std::int64_t>(parsed.rotor.ibpas.size() * parsed.reduced_frequencies.size());
  const bool compressible = parsed.cascade.geometry.mach > 0.0;
  const std::int64_t most_rows =
      compressible ? limits.max_compressible_coefficient_rows : limits.max_coefficient_rows;
  require(rows <= most_rows, "/reduced_frequencies",
          "phase angles x frequencies = " + std::to_string(rows) + " exceeds the limit of " +
              std::to_string(most_rows) + (compressible ? " at mach > 0" : ""));
  return parsed;
}

nlohmann::json coefficients_response(const CoefficientsRequest& request,
                                     const AbandonCheck& abandon) {
  const Cascade& cascade = request.cascade.geometry;
  const CoefficientTable computed =
      coefficient_table(cascade, request.rotor.ibpas, request.reduced_frequencies,
                        {.terms = request.terms, .abandon = abandon});
  const std::vector<CoefficientRow>& rows = computed.rows;
  nlohmann::json table = nlohmann::json::array();
  const std::size_t per_ibpa = request.reduced_frequencies.size();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const CoefficientRow& row = rows[i];
    table.push_back({{"ibpa_deg", request.rotor.ibpas_deg[i / per_ibpa]},
                     {"k", row.reduced_frequency},
                     {"C_Lh", complex_json(row.coefficients.lift_h)},
                     {"C_La", complex_json(row.coefficients.lift_alpha)},
                     {"C_Mh", complex_json(row.coefficients.moment_h)},
                     {"C_Ma", complex_json(row.coefficients.moment_alpha)}});
  }
  return {{"cascade", cascade_json(request.cascade)},
          {"conventions", conventions_json()},
          {"terms", computed.summary.terms},
          {"accuracy_estimate", computed.summary.accuracy_estimate},
          {"rows", std::move(table)}};
}

nlohmann::json coefficients_document(const nlohmann::json& body, const Limits& limits,
                                     const AbandonCheck& abandon) {
  return answering_input_errors(
      [&] { return coefficients_response(read_coefficients_request(body, limits), abandon); });
}

}  // namespace indicial::service
