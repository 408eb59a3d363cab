#include "indicial/damping.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "aero_test_models.h"
#include "indicial/stability.h"

using namespace indicial;
using namespace indicial::test;

namespace {

struct Record {
  std::vector<double> t, x;
};

Record sampled(double end, int samples, const std::function<double(double)>& f) {
  Record record;
  for (int i = 0; i <= samples; ++i) {
    record.t.push_back(end * i / samples);
    record.x.push_back(f(record.t.back()));
  }
  return record;
}

}  // namespace

TEST_CASE("the peak decay time of a damped sinusoid is its time constant", "[damping]") {
  const double tau = 0.05, w = 2 * kPi * 100.0;
  // 60 samples per cycle: the parabolas put the peaks between the samples.
  const Record record =
      sampled(0.04, 240, [&](double t) { return std::exp(-t / tau) * std::cos(w * t + 0.3); });
  const auto estimate = decay_time_from_peaks(record.t, record.x);
  REQUIRE(estimate);
  CHECK(*estimate == Approx(tau).epsilon(1e-4));
}

TEST_CASE("a slowly decaying offset hardly moves the peak decay time", "[damping]") {
  // A non-oscillating lag response of 3% of the amplitude decaying in 15 ms.
  const double tau = 0.05, w = 2 * kPi * 100.0;
  const Record record = sampled(0.04, 2400, [&](double t) {
    return std::exp(-t / tau) * std::cos(w * t) - 0.03 * std::exp(-t / 0.015);
  });
  const auto estimate = decay_time_from_peaks(record.t, record.x);
  REQUIRE(estimate);
  CHECK(*estimate == Approx(tau).epsilon(3e-3));
}

TEST_CASE("a record without two decaying peaks has no decay time", "[damping]") {
  const double w = 2 * kPi * 100.0;
  const Record short_record = sampled(0.012, 100, [&](double t) { return std::cos(w * t); });
  CHECK(!decay_time_from_peaks(short_record.t, short_record.x));
  const Record growing =
      sampled(0.05, 500, [&](double t) { return std::exp(t / 0.05) * std::cos(w * t); });
  CHECK(!decay_time_from_peaks(growing.t, growing.x));
  CHECK_THROWS_WITH(decay_time_from_peaks({0.0, 1.0}, {1.0}), "t and x must have the same length");
}

TEST_CASE("frequency-domain decay times are exact for frequency-independent damping", "[damping]") {
  // C_Lh = a0 is a dashpot -rho U c a0 on h, C_Ma = g jk one of -rho U c^3 g on alpha: the
  // single-DOF decay time 2 m / c_d equals the eigenvalue's at any frequency.
  const double a0 = -2.5, g = -0.4;
  auto dashpots = [&](double beta) {
    IbpaModel model = still_air_model(beta);
    model.lift_h = make_fit(CoefficientForm::bending, {}, {a0, 0.0});
    model.moment_alpha = make_fit(CoefficientForm::pitching, {}, {0.0, g, 0.0});
    return model;
  };
  const BladeProperties blade = reference_blade();
  const FlowConditions flow = reference_flow();
  const auto times =
      eigen_decay_times({blade}, flow, rotor_model(1, dashpots), {{0.001}, {0.01}, {}, {}}, false);
  const double omega = 2 * kPi * in_vacuum_frequencies(blade).first_hz;
  const double k = omega * flow.chord / flow.velocity;
  REQUIRE(times[0].bending);
  REQUIRE(times[0].torsion);
  CHECK(*bending_decay_time(a0, blade.mass, flow) == Approx(*times[0].bending).epsilon(1e-9));
  CHECK(*torsion_decay_time(Complex(0.0, g * k), inertia_about_elastic_axis(blade), omega, flow) ==
        Approx(*times[0].torsion).epsilon(1e-9));
  CHECK(!bending_decay_time(-a0, blade.mass, flow));
}

TEST_CASE("the frequency-domain bending decay time is a first-order estimate of the exact one",
          "[damping]") {
  // theory.md (9.2): read at the in-air frequency, within a few percent of the eigenvalue.
  const BladeProperties blade = reference_blade();
  const FlowConditions flow = reference_flow();
  const auto times =
      eigen_decay_times({blade}, flow, rotor_model(1, jones_model), {{0.002}, {}, {}, {}}, false);
  const double omega = 2 * kPi * in_vacuum_frequencies(blade).first_hz;
  const double k = omega * flow.chord / flow.velocity;
  const auto estimate = bending_decay_time(jones_lift_h(k), blade.mass, flow);
  REQUIRE(estimate);
  CHECK(*estimate == Approx(*times[0].bending).epsilon(0.02));
  CHECK(*estimate != Approx(*times[0].bending).epsilon(1e-4));
}

TEST_CASE("the flutter equation at complex frequency agrees with the eigenvalues", "[damping]") {
  // theory.md (9.3): the coefficient continued off the real axis by its Taylor series. The
  // Jones-Theodorsen model is a rational function, so its eigenvalues are the exact roots of the
  // same flutter equation; a light blade (a quarter of the reference inertia) decays strongly.
  BladeProperties blade = reference_blade();
  blade.mass /= 4.0;
  blade.inertia /= 4.0;
  const FlowConditions flow = reference_flow();
  const auto exact = eigen_decay_times({blade}, flow, rotor_model(1, jones_model),
                                       {{0.002}, {0.03}, {}, {}}, false)[0];
  REQUIRE(exact.bending);
  REQUIRE(exact.torsion);
  const InAirDecay bending =
      complex_frequency_decay_time(SingleDof::bending, jones_lift_h, blade, flow);
  const InAirDecay torsion =
      complex_frequency_decay_time(SingleDof::torsion, jones_moment_alpha, blade, flow);
  REQUIRE(bending.decay_time);
  REQUIRE(torsion.decay_time);
  CHECK(*bending.decay_time == Approx(*exact.bending).epsilon(1e-4));
  CHECK(*torsion.decay_time == Approx(*exact.torsion).epsilon(1e-4));
  // The first-order estimate, read at the real in-air frequency, is off by more.
  const InAirDecay first_order =
      in_air_decay_time(SingleDof::torsion, jones_moment_alpha, blade, flow);
  REQUIRE(first_order.decay_time);
  CHECK(std::abs(*first_order.decay_time / *exact.torsion - 1.0) >
        10.0 * std::abs(*torsion.decay_time / *exact.torsion - 1.0));
  CHECK_THROWS_AS(
      complex_frequency_decay_time(SingleDof::torsion, jones_moment_alpha, blade, flow, 0.0),
      std::invalid_argument);
}
