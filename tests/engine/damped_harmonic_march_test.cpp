// Time-domain use of damped-harmonic aerodynamic terms (complex decay rates): the march against
// the eigenvalues of the state matrix, the frequency-domain response against the fit, and the
// indicial functions against their closed form.
#include <catch2/catch.hpp>
#include <cmath>

#include "aero_test_models.h"
#include "indicial/damping.h"
#include "indicial/forced_response.h"
#include "indicial/indicial.h"
#include "indicial/march.h"
#include "indicial/stability.h"

using namespace indicial;
using namespace indicial::test;

TEST_CASE("with damped-harmonic terms the marched decay time equals the eigenvalue decay time",
          "[damped_fit][stability][damping]") {
  // As for real lags (theory.md section 9): coupling off, blades in phase or in antiphase, late
  // in a 0.1 s record. The complex lag states are integrated exactly by the exponential RK4.
  const int blades = 4;
  const RotorAeroModel model = rotor_model(blades, resonant_model);
  const auto properties = std::vector<BladeProperties>(blades, reference_blade());
  MarchOptions settings;
  settings.steps = 1700;
  settings.end_time = 0.1;
  settings.coupling = false;
  for (bool antiphase : {false, true}) {
    for (bool bending : {true, false}) {
      InitialConditions initial;
      for (int n = 0; n < blades; ++n) {
        const double sign = antiphase && n % 2 == 1 ? -1.0 : 1.0;
        initial.h.push_back(sign * (bending ? 0.002 : 0.0));
        initial.alpha.push_back(sign * (bending ? 0.0 : 2.0 * kPi / 180.0));
      }
      const MarchHistories result =
          march(properties, reference_flow(), model, initial, settings).histories;
      const auto eigen =
          eigen_decay_times(properties, reference_flow(), model, initial, /*coupling=*/false);
      const auto record = MarchHistories::of_blade(bending ? result.h : result.alpha, 0);
      const auto marched = decay_time_from_peaks(result.t, record);
      const auto exact = bending ? eigen[0].bending : eigen[0].torsion;
      REQUIRE(marched);
      REQUIRE(exact);
      INFO((antiphase ? "antiphase " : "in phase ") << (bending ? "bending" : "torsion"));
      CHECK(*marched == Approx(*exact).epsilon(1e-3));
    }
  }
  // The damped-harmonic terms change the damping: the model without them differs.
  const InitialConditions bending_start{
      std::vector<double>(blades, 0.002), std::vector<double>(blades, 0.0), {}, {}};
  const auto with_terms =
      eigen_decay_times(properties, reference_flow(), model, bending_start, false)[0];
  const auto without_terms = eigen_decay_times(
      properties, reference_flow(), rotor_model(blades, synthetic_model), bending_start, false)[0];
  CHECK(std::abs(*with_terms.bending / *without_terms.bending - 1.0) > 1e-3);
}

TEST_CASE("the state matrix of damped-harmonic terms reproduces the fitted coefficients",
          "[damped_fit][stability]") {
  // The transfer function of the realisation at s = jk equals the rational function written out
  // independently (aero_test_models.h): the frequency-domain solve uses the new terms.
  const RotorAeroModel model = rotor_model(4, resonant_model);
  const AeroStateSpace space = realise(model, true, 3);
  for (int l = 0; l < 3; ++l) {
    for (double k : {0.3, 1.7, 4.0}) {
      const Complex p(0.0, k);
      Eigen::Matrix2cd transfer =
          space.position_gain[l] + p * space.velocity_gain[l] + p * p * space.added_mass[l];
      for (int i = space.first_channel[l]; i < space.first_channel[l + 1]; ++i) {
        const LagChannel& channel = space.channels[i];
        const Complex input = channel.dof == 0 ? p : Complex(1.0);
        transfer(channel.force, channel.dof) += channel.gain * input / (p + channel.decay_rate);
      }
      const IbpaModel& wave = model.ibpas[l];
      // Lift and moment per h' (bending) and per alpha (pitching).
      CHECK(std::abs(transfer(0, 0) / p - evaluate(wave.lift_h, k)) < 1e-12);
      CHECK(std::abs(transfer(1, 0) / p - evaluate(wave.moment_h, k)) < 1e-12);
      CHECK(std::abs(transfer(0, 1) - evaluate(wave.lift_alpha, k)) < 1e-12);
      CHECK(std::abs(transfer(1, 1) - evaluate(wave.moment_alpha, k)) < 1e-12);
    }
  }
}

TEST_CASE("the indicial function of a conjugate pair is a real damped oscillation",
          "[damped_fit][indicial]") {
  const IbpaModel wave = resonant_model(0.0);  // real phase: a conjugate pair per fit
  const RationalFit& fit = wave.lift_h;
  const IndicialFunction function = indicial_function(fit);
  const Complex nu = fit.nu[0], b = fit.a[fit.poles() + 2];
  for (double s : {0.0, 0.7, 3.1, 12.0}) {
    double lags = 0.0;
    for (int i = 0; i < fit.poles(); ++i) lags += fit.a[1 + i].real() * std::exp(-fit.mu[i] * s);
    // 2 Re(b exp(-nu s)) = 2 |b| exp(-Re nu s) cos(Im nu s - arg b).
    const double oscillation =
        2.0 * std::abs(b) * std::exp(-nu.real() * s) * std::cos(nu.imag() * s - std::arg(b));
    const Complex value = function.smooth(s);
    CHECK(std::abs(value.imag()) < 1e-14);
    CHECK(value.real() == Approx(fit.a[0].real() + lags + oscillation).epsilon(1e-13));
  }
}
