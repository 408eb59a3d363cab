// The coefficient table: solvers per phase angle sharing one own wake, the automatic choice of
// the Galerkin terms from the change N -> 1.5 N at the hardest phase angle, and the rows.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "coefficient_rows.h"
#include "compressible_solver.h"
#include "indicial/coefficient_envelope.h"
#include "indicial/coefficients.h"
#include "indicial/input_error.h"
#include "own_wake.h"

namespace indicial {

// The solvers of one cascade and resolution, one per phase angle, created on first use; the
// own wake and its projections (k only) are shared by all of them.
class SharedWakeSolvers {
 public:
  SharedWakeSolvers(const Cascade& cascade, int terms, double max_reduced_frequency,
                    const AbandonCheck& abandon)
      : cascade_(cascade),
        terms_(terms),
        max_reduced_frequency_(max_reduced_frequency),
        abandon_(abandon),
        own_wake_(std::make_shared<const OwnWake>(CoefficientSolver::field_points(terms), terms,
                                                  CoefficientSolver::kNearWakeLength,
                                                  max_reduced_frequency)) {}

  // The coefficients at phase angle `ibpa` and k >= 0.
  UnsteadyCoefficients at(double ibpa, double k) {
    const CoefficientSolver& solver = solver_for(ibpa);
    return solver.loads(k, solver.glauert_coefficients(k, own_projection(solver, k)));
  }

  // The gust coefficients at phase angle `ibpa` and k >= 0.
  GustCoefficients gust(double ibpa, double k) {
    const CoefficientSolver& solver = solver_for(ibpa);
    const Eigen::VectorXcd a = solver.gust_glauert_coefficients(k, own_projection(solver, k));
    return {solver.lift(k, a), solver.moment(k, a)};
  }

  // The relative size of the Glauert series' tail at `ibpa` and k >= 0: max |a_n| over the last
  // four terms over max |a_n|, of the bending and pitching solutions. The truncation error
  // falls with it, so it ranks the phase angles by how hard they are to resolve.
  double tail(double ibpa, double k) {
    const CoefficientSolver& solver = solver_for(ibpa);
    const auto a = solver.glauert_coefficients(k, own_projection(solver, k));
    double relative = 0.0;
    for (const Eigen::VectorXcd& series : {a.bending, a.pitching}) {
      const double scale = series.cwiseAbs().maxCoeff();
      const double last = series.tail(4).cwiseAbs().maxCoeff();
      relative = std::max(relative, scale > 0.0 ? last / scale : 0.0);
    }
    return relative;
  }

  int terms() const { return terms_; }
  int solvers() const { return static_cast<int>(solvers_.size()); }
  std::int64_t kernel_evaluations() const {
    std::int64_t total = 0;
    for (const auto& [ibpa, solver] : solvers_) total += solver.work().kernel_evaluations;
    return total;
  }

 private:
  const Eigen::VectorXcd& own_projection(const CoefficientSolver& solver, double k) {
    auto found = own_projections_.find(k);
    if (found == own_projections_.end()) {
      found = own_projections_.emplace(k, solver.own_wake_projection(k)).first;
    }
    return found->second;
  }

  const CoefficientSolver& solver_for(double ibpa) {
    const double key = wrap_ibpa(ibpa);
    auto found = solvers_.find(key);
    if (found == solvers_.end()) {
      poll_abandon(abandon_);
      found = solvers_
                  .emplace(key, CoefficientSolver(cascade_, key, terms_, max_reduced_frequency_,
                                                  own_wake_))
                  .first;
    }
    return found->second;
  }

  Cascade cascade_;
  int terms_;
  double max_reduced_frequency_;
  const AbandonCheck& abandon_;
  std::shared_ptr<const OwnWake> own_wake_;
  std::map<double, CoefficientSolver> solvers_;         // by wrapped IBPA
  std::map<double, Eigen::VectorXcd> own_projections_;  // by k
};

namespace {

double largest(const UnsteadyCoefficients& c) {
  return std::max(
      {std::abs(c.lift_h), std::abs(c.lift_alpha), std::abs(c.moment_h), std::abs(c.moment_alpha)});
}

// max |C_coarse - C_fine| / max |C_fine| over the four coefficients.
double relative_change(const UnsteadyCoefficients& coarse, const UnsteadyCoefficients& fine) {
  const double change = std::max({std::abs(coarse.lift_h - fine.lift_h),
                                  std::abs(coarse.lift_alpha - fine.lift_alpha),
                                  std::abs(coarse.moment_h - fine.moment_h),
                                  std::abs(coarse.moment_alpha - fine.moment_alpha)});
  const double scale = largest(fine);
  return scale > 0.0 ? change / scale : change;
}

constexpr double kProbeFractions[] = {0.0, 0.5, 1.0};  // of max|k|

// The accuracy estimate of `coarse`: its largest relative change against `fine` at the probe
// frequencies |k| = 0, max|k|/2, max|k| of the hardest phase angle, the one whose Glauert
// series has the largest relative tail there (so `fine` sets up one phase angle only).
double accuracy_estimate(SharedWakeSolvers& coarse, SharedWakeSolvers& fine,
                         const std::set<double>& ibpas, double max_reduced_frequency) {
  double hardest = *ibpas.begin();
  double largest_tail = -1.0;
  for (double ibpa : ibpas) {
    for (double fraction : kProbeFractions) {
      const double tail = coarse.tail(ibpa, fraction * max_reduced_frequency);
      if (tail > largest_tail) {
        largest_tail = tail;
        hardest = ibpa;
      }
    }
  }
  double estimate = 0.0;
  for (double fraction : kProbeFractions) {
    const double k = fraction * max_reduced_frequency;
    estimate = std::max(estimate, relative_change(coarse.at(hardest, k), fine.at(hardest, k)));
  }
  return estimate;
}

int finer(int terms) { return (3 * terms + 1) / 2; }

void check_inputs(const std::vector<double>& ibpas, const std::vector<double>& frequencies,
                  const CoefficientOptions& options) {
  for (double ibpa : ibpas) {
    if (!std::isfinite(ibpa)) throw InputError("ibpa_deg", "every phase angle must be finite");
  }
  for (double k : frequencies) {
    if (!std::isfinite(k)) {
      throw InputError("reduced_frequencies", "every reduced frequency must be finite");
    }
  }
  const int most = kCoefficientEnvelope.max_terms;
  if (options.terms && (*options.terms < 4 || finer(*options.terms) > most)) {
    throw InputError("options/terms", "terms must lie in [4, " + std::to_string(2 * most / 3) +
                                          "] (its accuracy check uses 1.5 times as many)");
  }
  if (!(options.tolerance > 0.0 && options.tolerance < 1.0)) {
    throw InputError("options/tolerance", "the solver's tolerance must lie in (0, 1)");
  }
}

}  // namespace

CoefficientTable coefficient_table(const Cascade& cascade, const std::vector<double>& ibpas,
                                   const std::vector<double>& reduced_frequencies,
                                   const CoefficientOptions& options) {
  check_inputs(ibpas, reduced_frequencies, options);
  double k_max = 0.0;
  for (double k : reduced_frequencies) k_max = std::max(k_max, std::abs(k));
  check_coefficient_envelope(cascade, k_max);
  if (cascade.mach > 0.0) {
    return compressible_coefficient_table(cascade, ibpas, reduced_frequencies, options);
  }

  std::set<double> solved_ibpas;  // negative k are solved at the mirrored phase angle
  for (double ibpa : ibpas) {
    for (double k : reduced_frequencies) solved_ibpas.insert(wrap_ibpa(k >= 0.0 ? ibpa : -ibpa));
  }

  CoefficientTable table;
  CoefficientSummary& summary = table.summary;
  auto solvers = std::make_unique<SharedWakeSolvers>(
      cascade, options.terms.value_or(initial_galerkin_terms(cascade)), k_max, options.abandon);
  auto count = [&summary](const SharedWakeSolvers& set) {
    summary.solvers += set.solvers();
    summary.kernel_evaluations += set.kernel_evaluations();
  };
  while (true) {
    auto check = std::make_unique<SharedWakeSolvers>(cascade, finer(solvers->terms()), k_max,
                                                     options.abandon);
    summary.accuracy_estimate = accuracy_estimate(*solvers, *check, solved_ibpas, k_max);
    count(*solvers);  // the probes have set up every phase angle the rows need
    const bool refine = !options.terms && summary.accuracy_estimate > options.tolerance &&
                        finer(check->terms()) <= kCoefficientEnvelope.max_terms;
    if (!refine) {
      count(*check);
      break;
    }
    solvers = std::move(check);
  }

  table.rows.reserve(ibpas.size() * reduced_frequencies.size());
  for (double ibpa : ibpas) {
    for (double k : reduced_frequencies) {
      poll_abandon(options.abandon);
      const double solved_ibpa = k >= 0.0 ? ibpa : -ibpa;
      CoefficientRow row{ibpa, k, solvers->at(solved_ibpa, std::abs(k)), std::nullopt, {}};
      if (options.gust) row.gust = solvers->gust(solved_ibpa, std::abs(k));
      if (!finite(row)) {
        throw InputError("cascade", "the coefficients at this geometry and k = " +
                                        std::to_string(k) + " are not finite");
      }
      table.rows.push_back(k >= 0.0 ? row : mirrored(cascade, row));
    }
  }
  summary.terms = solvers->terms();
  summary.meets_tolerance = summary.accuracy_estimate <= options.tolerance;
  return table;
}

UnsteadyCoefficients cascade_coefficients(const Cascade& cascade, double ibpa,
                                          double reduced_frequency,
                                          const CoefficientOptions& options) {
  return coefficient_table(cascade, {ibpa}, {reduced_frequency}, options).rows.front().coefficients;
}

}  // namespace indicial
