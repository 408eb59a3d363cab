// The coefficient table of a compressible cascade: one solver per phase angle, N terms, and the
// accuracy estimate from the change N -> 1.5 N at the largest |k| of every phase angle.
#include <algorithm>
#include <cmath>
#include <map>

#include "coefficient_rows.h"
#include "compressible_solver.h"
#include "indicial/coefficient_envelope.h"
#include "indicial/input_error.h"

namespace indicial {
namespace {

double relative_change(const UnsteadyCoefficients& coarse, const UnsteadyCoefficients& fine) {
  const double change = std::max({std::abs(coarse.lift_h - fine.lift_h),
                                  std::abs(coarse.lift_alpha - fine.lift_alpha),
                                  std::abs(coarse.moment_h - fine.moment_h),
                                  std::abs(coarse.moment_alpha - fine.moment_alpha)});
  const double scale = std::max({std::abs(fine.lift_h), std::abs(fine.lift_alpha),
                                 std::abs(fine.moment_h), std::abs(fine.moment_alpha)});
  return scale > 0.0 ? change / scale : change;
}

}  // namespace

CoefficientTable compressible_coefficient_table(const Cascade& cascade,
                                                const std::vector<double>& ibpas,
                                                const std::vector<double>& reduced_frequencies,
                                                const CoefficientOptions& options) {
  double k_max = 0.0;
  for (double k : reduced_frequencies) k_max = std::max(k_max, std::abs(k));
  const int terms = options.terms.value_or(initial_galerkin_terms(cascade));
  const int check_terms = (3 * terms + 1) / 2;

  CoefficientTable table;
  CoefficientSummary& summary = table.summary;
  std::map<double, CompressibleSolver> solvers;  // by wrapped phase angle
  auto solver_for = [&](double ibpa) -> const CompressibleSolver& {
    const double key = wrap_ibpa(ibpa);
    auto found = solvers.find(key);
    if (found == solvers.end()) {
      poll_abandon(options.abandon);
      found = solvers.emplace(key, CompressibleSolver(cascade, key, terms)).first;
    }
    return found->second;
  };
  for (double ibpa : ibpas) {
    for (double k : reduced_frequencies) {
      poll_abandon(options.abandon);
      const double solved_ibpa = k >= 0.0 ? ibpa : -ibpa;
      const CompressibleSolver& solver = solver_for(solved_ibpa);
      CoefficientRow row{ibpa, k, {}, std::nullopt, {}};
      if (options.gust) {
        CompressibleSolver::Response response = solver.response(std::abs(k));
        row.coefficients = response.coefficients;
        row.gust = response.gust;
        row.acoustic_modes = std::move(response.modes);
      } else {
        row.coefficients = solver.at(std::abs(k));
      }
      if (!finite(row)) {
        throw InputError("cascade", "the coefficients at this geometry and k = " +
                                        std::to_string(k) + " are not finite");
      }
      table.rows.push_back(k >= 0.0 ? row : mirrored(cascade, row));
    }
  }
  for (const auto& [ibpa, solver] : solvers) {
    poll_abandon(options.abandon);
    const CompressibleSolver finer(cascade, ibpa, check_terms);
    summary.accuracy_estimate =
        std::max(summary.accuracy_estimate, relative_change(solver.at(k_max), finer.at(k_max)));
    summary.kernel_evaluations += solver.kernel_evaluations() + finer.kernel_evaluations();
  }
  summary.terms = terms;
  summary.solvers = 2 * static_cast<int>(solvers.size());
  summary.meets_tolerance = summary.accuracy_estimate <= options.tolerance;
  return table;
}

}  // namespace indicial
