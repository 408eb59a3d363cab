#include "indicial/cascade_fit.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "indicial/coefficients.h"

namespace indicial {
namespace {

constexpr double kAngleTolerance = 1e-12;

std::vector<double> sample_frequencies(const CascadeFitSettings& settings) {
  if (settings.samples < 2 || !(settings.k_max > 0.0)) {
    throw std::invalid_argument("a fit needs at least 2 samples on a positive k_max");
  }
  std::vector<double> k(settings.samples);
  for (int i = 0; i < settings.samples; ++i) {
    k[i] = -settings.k_max + 2.0 * settings.k_max * i / (settings.samples - 1);
  }
  return k;
}

// The representative in [0, pi] of beta and -beta.
double folded(double ibpa) {
  const double wrapped = wrap_ibpa(ibpa);
  return wrapped > kPi + kAngleTolerance ? 2.0 * kPi - wrapped : std::min(wrapped, kPi);
}

bool is_real_phase(double folded_ibpa) {
  return folded_ibpa < kAngleTolerance || std::abs(folded_ibpa - kPi) < kAngleTolerance;
}

IbpaModel fit_at(const Cascade& cascade, double ibpa, const std::vector<double>& k,
                 const CascadeFitSettings& settings) {
  const std::vector<CoefficientRow> rows = coefficient_table(cascade, {ibpa}, k, settings.terms);
  std::vector<Complex> lift_h, lift_alpha, moment_h, moment_alpha;
  for (const CoefficientRow& row : rows) {
    lift_h.push_back(row.coefficients.lift_h);
    lift_alpha.push_back(row.coefficients.lift_alpha);
    moment_h.push_back(row.coefficients.moment_h);
    moment_alpha.push_back(row.coefficients.moment_alpha);
  }
  RationalFitOptions options = settings.options;
  options.real_coefficients = is_real_phase(ibpa);
  IbpaModel model;
  model.ibpa = ibpa;
  model.lift_h = fit_rational(CoefficientForm::bending, k, lift_h, options);
  model.lift_alpha = fit_rational(CoefficientForm::pitching, k, lift_alpha, options);
  model.moment_h = fit_rational(CoefficientForm::bending, k, moment_h, options);
  model.moment_alpha = fit_rational(CoefficientForm::pitching, k, moment_alpha, options);
  return model;
}

IbpaModel conjugated(const IbpaModel& model, double ibpa) {
  return {ibpa, conjugate(model.lift_h), conjugate(model.lift_alpha), conjugate(model.moment_h),
          conjugate(model.moment_alpha)};
}

}  // namespace

std::vector<IbpaModel> fit_cascade(const Cascade& cascade, const std::vector<double>& ibpas,
                                   const CascadeFitSettings& settings) {
  const std::vector<double> k = sample_frequencies(settings);
  std::vector<std::pair<double, IbpaModel>> fitted;  // by folded phase angle
  std::vector<IbpaModel> models;
  models.reserve(ibpas.size());
  for (double ibpa : ibpas) {
    const double representative = folded(ibpa);
    const IbpaModel* model = nullptr;
    for (const auto& [angle, existing] : fitted) {
      if (std::abs(angle - representative) < kAngleTolerance) model = &existing;
    }
    if (model == nullptr) {
      fitted.emplace_back(representative, fit_at(cascade, representative, k, settings));
      model = &fitted.back().second;
    }
    const bool mirrored = wrap_ibpa(ibpa) > kPi + kAngleTolerance;
    models.push_back(mirrored ? conjugated(*model, ibpa)
                              : IbpaModel{ibpa, model->lift_h, model->lift_alpha, model->moment_h,
                                          model->moment_alpha});
  }
  return models;
}

RotorAeroModel fit_rotor(const Cascade& cascade, int blades, const CascadeFitSettings& settings) {
  return RotorAeroModel{fit_cascade(cascade, rotor_ibpas(blades), settings)};
}

}  // namespace indicial
