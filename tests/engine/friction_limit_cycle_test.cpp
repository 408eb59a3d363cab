// A fluttering rotor held in a limit cycle by shroud friction: the marched amplitude against the
// describing-function (first-harmonic balance) estimate, found here with the stability analysis
// of the equivalent linear rotor, whose shroud carries the Jenkins element's equivalent spring
// and damper at the limit-cycle amplitude (friction_describing_function.h).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "aero_test_models.h"
#include "friction_describing_function.h"
#include "indicial/friction_damper.h"
#include "indicial/march.h"
#include "indicial/stability.h"

using namespace indicial;
using namespace indicial::test;

namespace {

// Two blades (waves beta = 0 and pi) with the Jones aerodynamics, the centre of gravity 5% of the
// chord behind the elastic axis, at 125 m/s: past the flutter speed, with a bending-dominated
// flutter mode near 103 Hz.
constexpr int kBlades = 2;
const FlowConditions kFlow{1.225, 125.0, 0.10};

BladeProperties fluttering_blade() {
  BladeProperties blade = reference_blade();
  blade.cg_offset = 0.005;
  return blade;
}

const RotorAeroModel& jones_rotor() {
  static const RotorAeroModel model = rotor_model(kBlades, jones_model);
  return model;
}

// The least-damped mode of the antiphase wave (beta = pi) of the rotor with shroud springs and
// dampers in bending.
AeroelasticMode antiphase_mode(double stiffness, double damping) {
  InterbladeCoupling shroud;
  shroud.bending_stiffness = {stiffness};
  shroud.bending_damping = {damping};
  const auto waves = tuned_rotor_modes(fluttering_blade(), kFlow, jones_rotor(), true, shroud);
  const auto& modes = waves[1].modes;
  return *std::min_element(modes.begin(), modes.end(), [](const auto& a, const auto& b) {
    return a.damping_ratio < b.damping_ratio;
  });
}

// The equivalent rotor at interface amplitude X: K_eq(X) and C_eq(X) = (C_eq omega)(X) / omega
// with omega the frequency of its own least-damped mode (a fixed point, reached in a few passes).
AeroelasticMode equivalent_mode(double slip, double stiffness, double amplitude) {
  const JenkinsDescribingFunction e = describing_function(slip, stiffness, amplitude);
  AeroelasticMode mode = antiphase_mode(e.stiffness, 0.0);
  for (int pass = 0; pass < 50; ++pass) {
    const double omega = 2.0 * kPi * mode.frequency_hz;
    const AeroelasticMode next = antiphase_mode(e.stiffness, e.damping_times_frequency / omega);
    const bool settled = std::abs(next.frequency_hz - mode.frequency_hz) < 1e-12 * omega;
    mode = next;
    if (settled) break;
  }
  return mode;
}

}  // namespace

TEST_CASE(
    "a fluttering rotor with shroud friction reaches the limit cycle the describing function "
    "predicts",
    "[friction][march]") {
  const double k_t = 0.015 * fluttering_blade().bending_stiffness;  // [N/m^2]
  const double stick_limit = 1e-3;                                  // f_s / k_t [m]
  const double f_s = k_t * stick_limit;                             // [N/m]
  // Linear flutter of the antiphase wave both with the contacts stuck and with them free.
  REQUIRE(antiphase_mode(k_t, 0.0).damping_ratio < -1e-3);
  REQUIRE(antiphase_mode(0.0, 0.0).damping_ratio < -1e-3);

  // The describing-function amplitude: the stable root (damping rising through zero) of the
  // equivalent rotor's least damping, by bisection between the stick limit and the amplitude of
  // the most friction damping.
  double low = stick_limit * (1.0 + 1e-6), high = 1.75 * stick_limit;
  REQUIRE(equivalent_mode(f_s, k_t, low).damping_ratio < 0.0);
  REQUIRE(equivalent_mode(f_s, k_t, high).damping_ratio > 0.0);
  for (int i = 0; i < 40; ++i) {
    const double middle = 0.5 * (low + high);
    (equivalent_mode(f_s, k_t, middle).damping_ratio < 0.0 ? low : high) = middle;
  }
  const double interface_amplitude = 0.5 * (low + high);
  // In the antiphase wave the interface opens by h_0 - h_1 = 2 h_0.
  const double estimate = 0.5 * interface_amplitude;

  // March from the antiphase start, just stuck, into the limit cycle.
  FrictionDampers friction;
  friction.contacts = {
      {FrictionContacts::Place::shroud, FrictionContacts::Dof::bending, {f_s}, {k_t}}};
  friction.amplitude_window = 0.25;
  InitialConditions start;
  start.h = {0.45 * stick_limit, -0.45 * stick_limit};
  MarchOptions options;
  options.end_time = 0.8;  // about 85 periods
  options.steps = 4000;
  const MarchResult result = march(std::vector<BladeProperties>(kBlades, fluttering_blade()), kFlow,
                                   jones_rotor(), start, options, {}, nullptr, {}, friction);
  REQUIRE(result.friction);
  const FrictionSummary& summary = *result.friction;
  // Bounded and settled: the last window's peak is that of the window before it.
  const BladeSeries& h = result.histories.h;
  const Eigen::Index rows = h.rows();
  const double previous = h.middleRows(rows / 2, rows / 4).cwiseAbs().maxCoeff();
  CHECK(summary.peak_h[0] == Approx(previous).epsilon(0.01));
  // The describing function to 1% (measured: 0.06%), clearly away from the stick limit.
  INFO("describing function " << estimate << " m, marched " << summary.peak_h[0] << " m");
  CHECK(summary.peak_h[0] == Approx(estimate).epsilon(0.01));
  CHECK(summary.peak_h[1] == Approx(summary.peak_h[0]).epsilon(1e-9));
  CHECK(estimate > 1.1 * 0.5 * stick_limit);
  // The contacts slip and dissipate; the in-phase wave, untouched by the shroud, stays unexcited.
  CHECK(summary.dissipated_energy[0] > 0.0);
  CHECK((h.col(0) + h.col(1)).cwiseAbs().maxCoeff() < 1e-9 * stick_limit);
}
