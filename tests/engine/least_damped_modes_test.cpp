// The few-eigenvalue search of a mistuned rotor against the dense eigen-solve of the same model,
// and the p-k in-air decay time against the eigenvalue decay time.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "aero_test_models.h"
#include "indicial/cascade_fit.h"
#include "indicial/damping.h"
#include "indicial/march.h"
#include "indicial/stability.h"

using namespace indicial;
using namespace indicial::test;

namespace {

// Blade n's stiffnesses (and masses when `mass`) scattered by up to +/-5% in a fixed
// pseudo-random pattern (a linear congruential sequence, no library state).
std::vector<BladeProperties> scattered_rotor(int blades, bool mass) {
  std::vector<BladeProperties> rotor(blades, reference_blade());
  unsigned state = 12345u;
  auto next = [&] {
    state = state * 1103515245u + 12345u;
    return ((state >> 8) % 10001u) / 10000.0 * 2.0 - 1.0;
  };
  for (BladeProperties& blade : rotor) {
    blade.bending_stiffness *= 1.0 + 0.05 * next();
    blade.torsion_stiffness *= 1.0 + 0.05 * next();
    if (mass) blade.mass *= 1.0 + 0.03 * next();
  }
  return rotor;
}

const AeroelasticMode& least_damped_of(const std::vector<AeroelasticMode>& modes) {
  return *std::min_element(modes.begin(), modes.end(), [](const auto& a, const auto& b) {
    return a.damping_ratio < b.damping_ratio;
  });
}

}  // namespace

TEST_CASE("the few-eigenvalue search finds the dense solve's least-damped mode of a mistuned rotor",
          "[stability][least_damped]") {
  const int blades = GENERATE(5, 8, 16);
  const bool mass = GENERATE(false, true);
  const bool coupling = GENERATE(true, false);
  INFO("B = " << blades << (mass ? ", mass and stiffness" : ", stiffness") << " mistuned");
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  const auto rotor = scattered_rotor(blades, mass);
  const auto dense = rotor_modes(rotor, reference_flow(), model, coupling);
  REQUIRE(dense.size() == static_cast<std::size_t>(2 * blades));
  const AeroelasticMode& reference = least_damped_of(dense);
  const LeastDampedModes search =
      least_damped_modes(rotor, reference_flow(), model, coupling, 8, 0);
  REQUIRE(!search.modes.empty());
  const RotorMode& found = search.modes.front();
  CHECK(std::abs(found.mode.eigenvalue - reference.eigenvalue) <
        1e-9 * std::abs(reference.eigenvalue));
  // Every mode it reports is one of the dense solve's, least damped first.
  for (std::size_t i = 0; i < search.modes.size(); ++i) {
    const Complex lambda = search.modes[i].mode.eigenvalue;
    const auto nearest = std::min_element(dense.begin(), dense.end(), [&](auto& a, auto& b) {
      return std::abs(a.eigenvalue - lambda) < std::abs(b.eigenvalue - lambda);
    });
    CHECK(std::abs(nearest->eigenvalue - lambda) < 1e-9 * std::abs(lambda));
    if (i > 0) CHECK(search.modes[i].mode.damping_ratio >= search.modes[i - 1].mode.damping_ratio);
  }
  const double participation =
      std::accumulate(found.blade_participation.begin(), found.blade_participation.end(), 0.0);
  const double content = std::accumulate(found.ibpa_content.begin(), found.ibpa_content.end(), 0.0);
  CHECK(participation == Approx(1.0).epsilon(1e-12));
  CHECK(content == Approx(1.0).epsilon(1e-12));
  CHECK(found.blade_participation[found.dominant_blade] ==
        *std::max_element(found.blade_participation.begin(), found.blade_participation.end()));
  const RotorStability verdict = rotor_stability(rotor, reference_flow(), model, coupling);
  CHECK(verdict.mistuned);
  // The verdict solves these small systems densely: the same mode.
  CHECK(std::abs(verdict.least_damped.mode.eigenvalue - reference.eigenvalue) <
        1e-9 * std::abs(reference.eigenvalue));
  CHECK(verdict.stable == (reference.damping_ratio > 0.0));
}

TEST_CASE("the stability verdict of a tuned rotor is its least-damped IBPA", "[stability]") {
  const int blades = 6;
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  const auto rotor = std::vector<BladeProperties>(blades, reference_blade());
  const RotorStability verdict = rotor_stability(rotor, reference_flow(), model);
  CHECK(!verdict.mistuned);
  double least = 1.0;
  int least_ibpa = -1;
  const auto waves = tuned_rotor_modes(reference_blade(), reference_flow(), model);
  for (int l = 0; l < blades; ++l) {
    for (const AeroelasticMode& mode : waves[l].modes) {
      if (mode.damping_ratio < least) {
        least = mode.damping_ratio;
        least_ibpa = l;
      }
    }
  }
  CHECK(verdict.least_damped.mode.damping_ratio == least);
  CHECK(verdict.least_damped.ibpa_content[least_ibpa] == 1.0);
  CHECK(verdict.modes_examined == 2 * blades);
}

TEST_CASE("the in-air decay time is closer to the eigenvalue's than the in-vacuum estimate",
          "[damping][pk]") {
  // Coupling off, in phase (IBPA 0, one blade) or antiphase (IBPA 180, two blades): a single-DOF
  // oscillator per blade. The coefficients are the model's own rational functions, so the
  // eigenvalue is the exact reference for both estimates.
  const FlowConditions flow = reference_flow();
  BladeProperties blade = reference_blade();
  blade.torsion_stiffness *= GENERATE(1.0, 4.0);
  const int blades = GENERATE(1, 2);
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  const IbpaModel& wave = model.ibpas[blades - 1];  // IBPA 0 or 180
  for (SingleDof dof : {SingleDof::bending, SingleDof::torsion}) {
    const bool bending = dof == SingleDof::bending;
    InitialConditions initial;
    for (int n = 0; n < blades; ++n) {
      (bending ? initial.h : initial.alpha).push_back((n % 2 == 0 ? 1.0 : -1.0) * 0.002);
    }
    const auto exact = eigen_decay_times(std::vector<BladeProperties>(blades, blade), flow, model,
                                         initial, false)[0];
    const double tau_eigen = *(bending ? exact.bending : exact.torsion);
    const RationalFit& fit = bending ? wave.lift_h : wave.moment_alpha;
    const InAirDecay in_air = in_air_decay_time(
        dof, [&](double k) { return evaluate(fit, k); }, blade, flow);
    REQUIRE(in_air.converged);
    CHECK(in_air.iterations < 20);
    const double inertia = bending ? blade.mass : inertia_about_elastic_axis(blade);
    const double omega =
        std::sqrt((bending ? blade.bending_stiffness : blade.torsion_stiffness) / inertia);
    const Complex at_vacuum = evaluate(fit, omega * flow.chord / flow.velocity);
    const double tau_vacuum = *(bending ? bending_decay_time(at_vacuum, blade.mass, flow)
                                        : torsion_decay_time(at_vacuum, inertia, omega, flow));
    const double error_in_air = std::abs(*in_air.decay_time / tau_eigen - 1.0);
    const double error_vacuum = std::abs(tau_vacuum / tau_eigen - 1.0);
    INFO((bending ? "bending" : "torsion")
         << " B " << blades << " K_a x" << blade.torsion_stiffness / 211.0 << ": in-air error "
         << error_in_air << ", in-vacuum error " << error_vacuum);
    // Where the aerodynamic stiffness moves the torsion frequency (K_a x1: 6-14% error in vacuum)
    // the in-air frequency removes most of the error; what is left is the first-order formula's
    // own (it reads C at a real frequency while the mode decays), a fraction of a percent
    // elsewhere, where the two frequencies are close and either estimate may be the closer.
    if (!bending && blade.torsion_stiffness < 300.0) CHECK(error_in_air < 0.25 * error_vacuum);
    CHECK(error_in_air < error_vacuum + 1e-3);
    CHECK(error_in_air < 0.035);
  }
}

namespace {

// Each blade's natural frequencies scaled by 1 + d_n (both stiffnesses by (1 + d_n)^2), d_n
// uniform on [-spread, spread] from a linear congruential sequence started at `seed`.
std::vector<BladeProperties> frequency_scattered_rotor(int blades, double spread, unsigned seed) {
  std::vector<BladeProperties> rotor(blades, reference_blade());
  for (BladeProperties& blade : rotor) {
    seed = seed * 1103515245u + 12345u;
    const double d = spread * (((seed >> 8) % 10001u) / 10000.0 * 2.0 - 1.0);
    blade.bending_stiffness *= (1.0 + d) * (1.0 + d);
    blade.torsion_stiffness *= (1.0 + d) * (1.0 + d);
  }
  return rotor;
}

}  // namespace

TEST_CASE(
    "the stability verdict of a 24-blade rotor with scattered frequencies is the dense solve's",
    "[stability][least_damped]") {
  // Fitted cascade aerodynamics (s/c 1, stagger 30 deg, pivot at mid-chord): its blade modes
  // hold less than half of their eigenvectors in the blade states, and its least-damped mistuned
  // mode is several hertz from the shift at the least-damped tuned one.
  static const RotorAeroModel model = [] {
    CascadeFitOptions options;
    options.rational.poles = 2;
    return fit_rotor(Cascade{30.0 * kPi / 180.0, 1.0, 0.5, 0.0}, 24, options);
  }();
  const unsigned seed = GENERATE(1u, 5u, 6u);
  INFO("seed " << seed);
  const auto rotor = frequency_scattered_rotor(24, 0.035, seed);
  const auto dense = rotor_modes(rotor, reference_flow(), model);
  const AeroelasticMode& reference = least_damped_of(dense);
  const RotorStability verdict = rotor_stability(rotor, reference_flow(), model);
  CHECK(verdict.modes_examined == 48);
  CHECK(std::abs(verdict.least_damped.mode.eigenvalue - reference.eigenvalue) <
        1e-9 * std::abs(reference.eigenvalue));
}
