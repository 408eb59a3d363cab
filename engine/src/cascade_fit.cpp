#include "indicial/cascade_fit.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "indicial/coefficients.h"
#include "indicial/frequency_grid.h"
#include "indicial/input_error.h"

namespace indicial {
namespace {

constexpr double kAngleTolerance = 1e-12;

// The most coefficients a fit of these options has: a pitching fit with the most poles.
int most_coefficients(const RationalFitOptions& options) {
  return 3 + (options.poles == 0 ? kMaxRationalPoles : options.poles);
}

std::vector<double> sample_frequencies(const CascadeFitOptions& options) {
  if (!(options.k_max >= kMinFitKMax && options.k_max <= kMaxFitKMax)) {
    throw InputError("fit/k_max", "k_max must lie in [" + std::to_string(kMinFitKMax) + ", " +
                                      std::to_string(kMaxFitKMax) + "]");
  }
  const int needed = most_coefficients(options.rational);
  if (options.samples < needed) {
    throw InputError("fit/samples", std::to_string(options.samples) + " samples are too few for " +
                                        std::to_string(needed) +
                                        " coefficients: give at least that many");
  }
  return evenly_spaced(-options.k_max, options.k_max, options.samples);
}

// The representative in [0, pi] of beta and -beta.
double folded(double ibpa) {
  const double wrapped = wrap_ibpa(ibpa);
  return wrapped > kPi + kAngleTolerance ? 2.0 * kPi - wrapped : std::min(wrapped, kPi);
}

bool is_real_phase(double folded_ibpa) {
  return folded_ibpa < kAngleTolerance || std::abs(folded_ibpa - kPi) < kAngleTolerance;
}

bool finite(const RationalFit& fit) {
  auto is_finite = [](const Complex& value) {
    return std::isfinite(value.real()) && std::isfinite(value.imag());
  };
  return std::all_of(fit.mu.begin(), fit.mu.end(), [](double mu) { return std::isfinite(mu); }) &&
         std::all_of(fit.a.begin(), fit.a.end(), is_finite) &&
         std::all_of(fit.nu.begin(), fit.nu.end(), is_finite) && std::isfinite(fit.rms_error) &&
         std::isfinite(fit.max_error);
}

// The fit of one coefficient; never non-finite.
RationalFit fit_coefficient(CoefficientForm form, const std::vector<double>& k,
                            const std::vector<Complex>& values, const RationalFitOptions& options,
                            const char* name, double ibpa) {
  RationalFit fit = fit_rational(form, k, values, options);
  if (!finite(fit)) {
    throw InputError("fit", std::string("the fit of ") + name + " at IBPA " +
                                std::to_string(ibpa * 180.0 / kPi) +
                                " deg is not finite: change fit/k_max or fit/poles");
  }
  return fit;
}

IbpaModel fit_at(const Cascade& cascade, double ibpa, const std::vector<double>& k,
                 const CascadeFitOptions& options, CoefficientSummary& samples) {
  const CoefficientTable table = coefficient_table(cascade, {ibpa}, k, options.coefficients);
  const CoefficientSummary& summary = table.summary;
  samples.terms = std::max(samples.terms, summary.terms);
  samples.accuracy_estimate = std::max(samples.accuracy_estimate, summary.accuracy_estimate);
  samples.meets_tolerance = samples.meets_tolerance && summary.meets_tolerance;
  samples.solvers += summary.solvers;
  samples.kernel_evaluations += summary.kernel_evaluations;
  std::vector<Complex> lift_h, lift_alpha, moment_h, moment_alpha;
  for (const CoefficientRow& row : table.rows) {
    lift_h.push_back(row.coefficients.lift_h);
    lift_alpha.push_back(row.coefficients.lift_alpha);
    moment_h.push_back(row.coefficients.moment_h);
    moment_alpha.push_back(row.coefficients.moment_alpha);
  }
  RationalFitOptions rational = options.rational;
  rational.real_coefficients = is_real_phase(ibpa);
  const CoefficientForm bending = CoefficientForm::bending;
  const CoefficientForm pitching = CoefficientForm::pitching;
  IbpaModel model;
  model.ibpa = ibpa;
  model.lift_h = fit_coefficient(bending, k, lift_h, rational, "C_Lh", ibpa);
  model.lift_alpha = fit_coefficient(pitching, k, lift_alpha, rational, "C_La", ibpa);
  model.moment_h = fit_coefficient(bending, k, moment_h, rational, "C_Mh", ibpa);
  model.moment_alpha = fit_coefficient(pitching, k, moment_alpha, rational, "C_Ma", ibpa);
  return model;
}

IbpaModel conjugated(const IbpaModel& model, double ibpa) {
  return {ibpa, conjugate(model.lift_h), conjugate(model.lift_alpha), conjugate(model.moment_h),
          conjugate(model.moment_alpha)};
}

}  // namespace

CascadeFit fit_cascade(const Cascade& cascade, const std::vector<double>& ibpas,
                       const CascadeFitOptions& options) {
  const std::vector<double> k = sample_frequencies(options);
  std::vector<std::pair<double, IbpaModel>> fitted;  // by folded phase angle
  CascadeFit result;
  result.models.reserve(ibpas.size());
  for (double ibpa : ibpas) {
    const double representative = folded(ibpa);
    const IbpaModel* model = nullptr;
    for (const auto& [angle, existing] : fitted) {
      if (std::abs(angle - representative) < kAngleTolerance) model = &existing;
    }
    if (model == nullptr) {
      fitted.emplace_back(representative,
                          fit_at(cascade, representative, k, options, result.samples));
      model = &fitted.back().second;
    }
    const bool mirrored = wrap_ibpa(ibpa) > kPi + kAngleTolerance;
    result.models.push_back(mirrored ? conjugated(*model, ibpa)
                                     : IbpaModel{ibpa, model->lift_h, model->lift_alpha,
                                                 model->moment_h, model->moment_alpha});
  }
  return result;
}

RotorAeroModel fit_rotor(const Cascade& cascade, int blades, const CascadeFitOptions& options) {
  return RotorAeroModel{fit_cascade(cascade, rotor_ibpas(blades), options).models};
}

}  // namespace indicial
