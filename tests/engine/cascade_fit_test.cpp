#include "indicial/cascade_fit.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "indicial/coefficients.h"

using indicial::Cascade;
using indicial::CascadeFitOptions;
using indicial::Complex;
using indicial::IbpaModel;
using indicial::kPi;

namespace {

const Cascade kReference{30.0 * kPi / 180.0, 1.0, 0.5};

CascadeFitOptions settings_with_poles(int poles) {
  CascadeFitOptions settings;
  settings.rational.poles = poles;
  return settings;
}

std::vector<const indicial::RationalFit*> fits_of(const IbpaModel& model) {
  return {&model.lift_h, &model.lift_alpha, &model.moment_h, &model.moment_alpha};
}

Complex coefficient(const indicial::UnsteadyCoefficients& c, int which) {
  return which == 0   ? c.lift_h
         : which == 1 ? c.lift_alpha
         : which == 2 ? c.moment_h
                      : c.moment_alpha;
}

}  // namespace

TEST_CASE("two poles fit every coefficient of the reference cascade within 1%", "[cascade_fit]") {
  const auto rotor = indicial::fit_rotor(kReference, 4, settings_with_poles(2));
  REQUIRE(rotor.ibpas.size() == 4);
  for (const IbpaModel& model : rotor.ibpas) {
    for (const auto* fit : fits_of(model)) {
      INFO("ibpa " << model.ibpa);
      CHECK(fit->poles() == 2);
      CHECK(fit->max_error < 0.01);
    }
  }
}

TEST_CASE("three poles fit every coefficient at s/c = 2 within 1%", "[cascade_fit]") {
  const Cascade wide{30.0 * kPi / 180.0, 2.0, 0.5};
  for (const IbpaModel& model : indicial::fit_rotor(wide, 4, settings_with_poles(3)).ibpas) {
    for (const auto* fit : fits_of(model)) {
      INFO("ibpa " << model.ibpa);
      CHECK(fit->max_error < 0.01);
    }
  }
}

TEST_CASE("fitted functions match fresh coefficients between the samples", "[cascade_fit]") {
  const auto rotor = indicial::fit_rotor(kReference, 4, settings_with_poles(2));
  for (const IbpaModel& model : rotor.ibpas) {
    std::vector<double> between;  // midpoints of the 101 samples on [-10, 10]
    for (int i = 0; i < 100; ++i) between.push_back(-10.0 + 0.2 * i + 0.1);
    const auto rows = indicial::coefficient_table(kReference, {model.ibpa}, between).rows;
    for (int which = 0; which < 4; ++which) {
      double scale = 0.0;
      double error = 0.0;
      for (const auto& row : rows) {
        const Complex exact = coefficient(row.coefficients, which);
        scale = std::max(scale, std::abs(exact));
        error = std::max(error, std::abs((*fits_of(model)[which])(row.reduced_frequency) - exact));
      }
      INFO("ibpa " << model.ibpa << " coefficient " << which);
      CHECK(error / scale < 0.015);
    }
  }
}

TEST_CASE("fits at beta and 2 pi - beta are conjugates, at 0 and pi their a's are real",
          "[cascade_fit]") {
  const auto rotor = indicial::fit_rotor(kReference, 6, settings_with_poles(2));
  for (int l = 0; l < 6; ++l) {
    const IbpaModel& model = rotor.ibpas[l];
    const IbpaModel& mirror = rotor.ibpas[(6 - l) % 6];
    for (int which = 0; which < 4; ++which) {
      const auto& fit = *fits_of(model)[which];
      const auto& other = *fits_of(mirror)[which];
      REQUIRE(fit.mu == other.mu);
      for (std::size_t i = 0; i < fit.a.size(); ++i) {
        CHECK(fit.a[i] == std::conj(other.a[i]));
        if (l == 0 || l == 3) CHECK(fit.a[i].imag() == 0.0);
      }
    }
  }
}
