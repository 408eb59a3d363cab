#include "indicial/aero_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "indicial/cascade.h"

namespace indicial {
namespace {

constexpr Coefficient kCoefficients[] = {Coefficient::lift_h, Coefficient::lift_alpha,
                                         Coefficient::moment_h, Coefficient::moment_alpha};

const char* name_of(Coefficient coefficient) {
  switch (coefficient) {
    case Coefficient::lift_h:
      return "C_Lh";
    case Coefficient::lift_alpha:
      return "C_La";
    case Coefficient::moment_h:
      return "C_Mh";
    case Coefficient::moment_alpha:
      return "C_Ma";
  }
  return "";
}

CoefficientForm form_of(Coefficient coefficient) {
  return coefficient == Coefficient::lift_h || coefficient == Coefficient::moment_h
             ? CoefficientForm::bending
             : CoefficientForm::pitching;
}

int force_of(Coefficient coefficient) {
  return coefficient == Coefficient::lift_h || coefficient == Coefficient::lift_alpha ? 0 : 1;
}

bool is_coupling(Coefficient coefficient) {
  return coefficient == Coefficient::lift_alpha || coefficient == Coefficient::moment_h;
}

void validate_fit(const RationalFit& fit, Coefficient coefficient, int l) {
  const std::string where =
      std::string(name_of(coefficient)) + " at IBPA index " + std::to_string(l);
  const int extra = fit.form == CoefficientForm::bending ? 2 : 3;
  if (fit.form != form_of(coefficient)) {
    throw std::invalid_argument(where + " has the wrong form (bending/pitching)");
  }
  const int needed = fit.poles() + extra + fit.damped_terms();
  if (static_cast<int>(fit.a.size()) != needed) {
    throw std::invalid_argument(where + " needs " + std::to_string(needed) +
                                " coefficients a for " + std::to_string(fit.poles()) +
                                " poles and " + std::to_string(fit.damped_terms()) +
                                " damped-harmonic terms, has " + std::to_string(fit.a.size()));
  }
  for (double mu : fit.mu) {
    if (!(mu > 0.0) || !std::isfinite(mu)) {
      throw std::invalid_argument(where + " has a decay rate mu that is not positive");
    }
  }
  for (const Complex& nu : fit.nu) {
    if (!(nu.real() > 0.0) || !std::isfinite(nu.real()) || !std::isfinite(nu.imag())) {
      throw std::invalid_argument(where + " has a complex decay rate nu with Re nu not positive");
    }
  }
}

void validate_conjugate_pair(const RationalFit& fit, const RationalFit& mirror,
                             Coefficient coefficient, int l) {
  const std::string where = std::string(name_of(coefficient)) + " at IBPA indices " +
                            std::to_string(l) + " and B - " + std::to_string(l);
  bool conjugate = fit.mu.size() == mirror.mu.size() && fit.a.size() == mirror.a.size() &&
                   fit.nu.size() == mirror.nu.size();
  double scale = 0.0;
  for (const Complex& a : fit.a) scale = std::max(scale, std::abs(a));
  constexpr double kTolerance = 1e-10;
  for (std::size_t i = 0; conjugate && i < fit.mu.size(); ++i) {
    conjugate = std::abs(fit.mu[i] - mirror.mu[i]) <= kTolerance * fit.mu[i];
  }
  // The damped-harmonic terms in any order (at a real phase the fit is its own mirror, its
  // conjugate pairs swapped): each term of the fit has the conjugate term in the mirror.
  const std::size_t fixed = fit.a.size() - fit.nu.size();
  for (std::size_t i = 0; conjugate && i < fit.nu.size(); ++i) {
    conjugate = false;
    for (std::size_t j = 0; !conjugate && j < mirror.nu.size(); ++j) {
      conjugate =
          std::abs(fit.nu[i] - std::conj(mirror.nu[j])) <= kTolerance * std::abs(fit.nu[i]) &&
          std::abs(fit.a[fixed + i] - std::conj(mirror.a[fixed + j])) <= kTolerance * scale;
    }
  }
  for (std::size_t i = 0; conjugate && i < fixed; ++i) {
    conjugate = std::abs(fit.a[i] - std::conj(mirror.a[i])) <= kTolerance * scale;
  }
  if (!conjugate) {
    throw std::invalid_argument(where +
                                " are not complex conjugates (same mu, conjugate a and nu)");
  }
}

}  // namespace

const RationalFit& fit_of(const IbpaModel& model, Coefficient coefficient) {
  switch (coefficient) {
    case Coefficient::lift_h:
      return model.lift_h;
    case Coefficient::lift_alpha:
      return model.lift_alpha;
    case Coefficient::moment_h:
      return model.moment_h;
    case Coefficient::moment_alpha:
      return model.moment_alpha;
  }
  return model.lift_h;
}

void validate(const RotorAeroModel& model) {
  const int blades = model.blades();
  if (blades < 1) throw std::invalid_argument("the aerodynamic model has no phase angles");
  for (int l = 0; l < blades; ++l) {
    const IbpaModel& ibpa = model.ibpas[l];
    if (std::abs(ibpa.ibpa - 2.0 * kPi * l / blades) > 1e-9) {
      throw std::invalid_argument("phase angle " + std::to_string(l) + " must be 2 pi " +
                                  std::to_string(l) + " / " + std::to_string(blades));
    }
    for (Coefficient coefficient : kCoefficients) {
      validate_fit(fit_of(ibpa, coefficient), coefficient, l);
      validate_conjugate_pair(fit_of(ibpa, coefficient),
                              fit_of(model.ibpas[(blades - l) % blades], coefficient), coefficient,
                              l);
    }
  }
}

AeroStateSpace realise(const RotorAeroModel& model, bool coupling, int ibpa_count) {
  validate(model);
  AeroStateSpace space;
  space.blades = model.blades();
  space.ibpa_count = ibpa_count;
  space.position_gain.assign(ibpa_count, Eigen::Matrix2cd::Zero());
  space.velocity_gain.assign(ibpa_count, Eigen::Matrix2cd::Zero());
  space.added_mass.assign(ibpa_count, Eigen::Matrix2cd::Zero());
  for (int l = 0; l < ibpa_count; ++l) {
    space.first_channel.push_back(static_cast<int>(space.channels.size()));
    for (Coefficient coefficient : kCoefficients) {
      if (!coupling && is_coupling(coefficient)) continue;
      const RationalFit& fit = fit_of(model.ibpas[l], coefficient);
      const int force = force_of(coefficient);
      const int poles = fit.poles();
      Complex lag_sum = 0.0, lag_rate_sum = 0.0;
      // One lag term a p/(p + rate) or a p^2/(p + rate), rate real (mu) or complex (nu).
      auto add_lag = [&](const Complex& a, const auto& rate) {
        lag_sum += a;
        lag_rate_sum += a * rate;
        if (fit.form == CoefficientForm::bending) {
          space.channels.push_back({l, force, 0, rate, -a * rate});
        } else {
          space.channels.push_back({l, force, 1, rate, a * rate * rate});
        }
      };
      for (int i = 0; i < poles; ++i) add_lag(fit.a[i + 1], fit.mu[i]);
      const int first_damped = poles + (fit.form == CoefficientForm::bending ? 2 : 3);
      for (int j = 0; j < fit.damped_terms(); ++j) add_lag(fit.a[first_damped + j], fit.nu[j]);
      if (fit.form == CoefficientForm::bending) {
        space.velocity_gain[l](force, 0) = fit.a[0] + lag_sum;
        space.added_mass[l](force, 0) = fit.a[poles + 1];
      } else {
        space.position_gain[l](force, 1) = fit.a[0] - lag_rate_sum;
        space.velocity_gain[l](force, 1) = lag_sum + fit.a[poles + 1];
        space.added_mass[l](force, 1) = fit.a[poles + 2];
      }
    }
  }
  space.first_channel.push_back(static_cast<int>(space.channels.size()));
  return space;
}

}  // namespace indicial
