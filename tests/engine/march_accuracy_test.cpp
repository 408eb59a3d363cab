// Accuracy of the march and of prescribed-motion forces at every step the user can ask for: a
// coarse step against a 10x finer one, mass mistuning against an exact propagation of the same
// linear model (matrix exponential of the state-space system of linear_rotor.h), independence of
// the output decimation, and bounded, finite results.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "aero_test_models.h"
#include "indicial/input_error.h"
#include "indicial/march.h"
#include "indicial/prescribed_motion.h"
#include "linear_rotor.h"

using namespace indicial;
using namespace indicial::test;

namespace {

// The synthetic fits with a third, fast lag pole (mu = 16 at beta = 0, as fitted cascades give):
// explicit RK4 on this lag would need a step below 2.8 / 16 chord transits.
IbpaModel fast_pole_model(double beta) {
  IbpaModel model = jones_model(beta);
  for (RationalFit* fit :
       {&model.lift_h, &model.lift_alpha, &model.moment_h, &model.moment_alpha}) {
    const int poles = fit->poles();
    fit->a.insert(fit->a.begin() + 1 + poles, 0.05 * fit->a[1]);
    fit->mu.push_back(16.0 / 1.2);
    for (double& mu : fit->mu) mu *= 1.0 + 0.2 * std::cos(beta);
    for (Complex& a : fit->a) {
      a = a * (1.0 + 0.3 * std::cos(beta)) + 0.2 * kJ * std::sin(beta) * std::abs(a);
    }
  }
  return model;
}

std::vector<BladeProperties> mistuned_rotor(int blades, double mass_spread) {
  std::vector<BladeProperties> rotor(blades, reference_blade());
  for (int n = 0; n < blades; ++n) {
    const double x = blades > 1 ? 2.0 * n / (blades - 1) - 1.0 : 0.0;  // -1 .. 1
    rotor[n].bending_stiffness *= 1.0 + 0.05 * x;
    rotor[n].torsion_stiffness *= 1.0 - 0.04 * x;
    rotor[n].mass *= 1.0 + mass_spread * x;
    rotor[n].inertia *= 1.0 - mass_spread * x;
    rotor[n].cg_offset = 0.002 * mass_spread / 0.2 * x;
  }
  return rotor;
}

InitialConditions start(int blades) {
  InitialConditions initial;
  for (int n = 0; n < blades; ++n) {
    initial.h.push_back(n == 0 ? 0.002 : 0.0);
    initial.alpha.push_back(0.01 * std::cos(n));
    initial.h_dot.push_back(0.0);
    initial.alpha_dot.push_back(n == 1 ? 3.0 : 0.0);
  }
  return initial;
}

// max over samples and blades of |a - b| / max |b|, per DOF, the larger of h and alpha.
double relative_gap(const MarchHistories& a, const MarchHistories& b) {
  REQUIRE(a.t.size() == b.t.size());
  const double h = (a.h - b.h).cwiseAbs().maxCoeff() / b.h.cwiseAbs().maxCoeff();
  const double alpha = (a.alpha - b.alpha).cwiseAbs().maxCoeff() / b.alpha.cwiseAbs().maxCoeff();
  return std::max(h, alpha);
}

// The histories of the exact propagation s(t) = exp(J t) s(0) at the march's output times.
MarchHistories exact_histories(const LinearRotor& system, const MarchHistories& marched) {
  const double c = reference_flow().chord, to_engine = reference_flow().velocity / c;
  MarchHistories exact = marched;
  for (std::size_t i = 0; i < marched.t.size(); ++i) {
    const Eigen::MatrixXcd propagator = (system.jacobian * (marched.t[i] * to_engine)).exp();
    const Eigen::VectorXcd s = propagator * system.initial;
    for (Eigen::Index n = 0; n < marched.h.cols(); ++n) {
      CHECK(std::abs(s(2 * n).imag()) < 1e-9);  // real motion
      exact.h(i, n) = s(2 * n).real() * c;
      exact.alpha(i, n) = s(2 * n + 1).real();
    }
  }
  return exact;
}

}  // namespace

TEST_CASE(
    "a march of a mistuned 5-bladed rotor with a fast lag pole in 100 steps agrees with one "
    "ten times finer",
    "[march][accuracy]") {
  const int blades = 5;
  const RotorAeroModel model = rotor_model(blades, fast_pole_model);
  MarchOptions coarse;
  coarse.end_time = 0.06;
  coarse.steps = 100;
  MarchOptions fine = coarse;
  fine.steps = 1000;
  fine.output_every = 10;
  const auto rotor = mistuned_rotor(blades, 0.0);
  const MarchResult a = march(rotor, reference_flow(), model, start(blades), coarse);
  const MarchResult b = march(rotor, reference_flow(), model, start(blades), fine);
  CHECK(a.summary.substeps > 1);  // 0.6 ms under-resolves the 108 Hz modes: substeps
  CHECK(a.summary.internal_steps == 100L * a.summary.substeps);
  CHECK(b.summary.substeps == 1);
  CHECK(relative_gap(a.histories, b.histories) < 1e-3);
  CHECK(b.histories.h.cwiseAbs().maxCoeff() < 0.01);  // bounded: no spurious growth
}

TEST_CASE("the record does not depend on how often it is taken", "[march][accuracy]") {
  const int blades = 5;
  const RotorAeroModel model = rotor_model(blades, fast_pole_model);
  MarchOptions every;
  every.end_time = 0.03;
  every.steps = 140;
  MarchOptions sparse = every;
  sparse.output_every = 7;
  const auto rotor = mistuned_rotor(blades, 0.2);
  const MarchHistories a = march(rotor, reference_flow(), model, start(blades), every).histories;
  const MarchHistories b = march(rotor, reference_flow(), model, start(blades), sparse).histories;
  REQUIRE(b.t.size() == 21);
  for (std::size_t i = 0; i < b.t.size(); ++i) {
    CHECK(b.t[i] == a.t[7 * i]);
    CHECK(b.h.row(i) == a.h.row(7 * i));
    CHECK(b.alpha.row(i) == a.alpha.row(7 * i));
    CHECK(b.lift.row(i) == a.lift.row(7 * i));
  }
}

TEST_CASE("mass mistuning of any size marches as the exact propagation of the linear model",
          "[march][accuracy][mistuning]") {
  // (B, mass spread): +-20 % mass, inertia and cg offsets on 5 blades; one blade +10 % mass.
  for (int blades : {5, 4}) {
    const RotorAeroModel model = rotor_model(blades, synthetic_model);
    std::vector<BladeProperties> rotor = mistuned_rotor(blades, 0.2);
    if (blades == 4) {
      rotor.assign(blades, reference_blade());
      rotor[0].mass *= 1.1;
    }
    const InitialConditions initial = start(blades);
    MarchOptions options;
    options.end_time = 0.03;
    options.steps = 600;
    const MarchHistories marched =
        march(rotor, reference_flow(), model, initial, options).histories;
    const LinearRotor system = assemble(rotor, reference_flow(), model, initial);
    CHECK(relative_gap(marched, exact_histories(system, marched)) < 1e-6);
  }
}

TEST_CASE("coarse samples of a smooth motion give the forces of fine samples", "[forces]") {
  // 128 samples per cycle of a 20 Hz traveling wave: 0.29 chord transits per sample, beyond the
  // RK4 bound 2.8 / 16 of the fast lag pole.
  const int blades = 5;
  const RotorAeroModel model = rotor_model(blades, fast_pole_model);
  const double frequency = 20.0, cycles = 2.0;
  auto motion = [&](int per_cycle) {
    PrescribedMotion m;
    m.time_step = 1.0 / (frequency * per_cycle);
    const int samples = static_cast<int>(cycles * per_cycle) + 1;
    m.h.resize(blades);
    m.alpha.resize(blades);
    for (int n = 0; n < blades; ++n) {
      for (int i = 0; i < samples; ++i) {
        const double phase = 2 * kPi * frequency * i * m.time_step - 2 * kPi * n / blades;
        m.h[n].push_back(0.002 * std::cos(phase));
        m.alpha[n].push_back(0.01 * std::cos(phase + 0.7));
      }
    }
    return m;
  };
  const auto coarse = prescribed_motion_forces(model, reference_flow(), motion(128));
  const auto fine = prescribed_motion_forces(model, reference_flow(), motion(1280));
  double gap = 0.0, size = 0.0;
  for (int n = 0; n < blades; ++n) {
    for (std::size_t i = 0; i < coarse.t.size(); ++i) {
      CHECK(coarse.t[i] == Approx(fine.t[10 * i]));
      gap = std::max({gap, std::abs(coarse.blades[n].lift[i] - fine.blades[n].lift[10 * i]),
                      std::abs(coarse.blades[n].moment[i] - fine.blades[n].moment[10 * i]) /
                          reference_flow().chord});
      size = std::max(size, std::abs(fine.blades[n].lift[10 * i]));
    }
  }
  CHECK(gap / size < 1e-4);
}

TEST_CASE("a march beyond the internal-step bound or the floating-point range names the field",
          "[march][accuracy]") {
  const int blades = 5;
  const RotorAeroModel model = rotor_model(blades, fast_pole_model);
  const auto rotor = mistuned_rotor(blades, 0.0);
  MarchOptions options;
  options.end_time = 10.0;
  options.steps = 100;
  options.max_internal_steps = 10000;
  try {
    march(rotor, reference_flow(), model, start(blades), options);
    FAIL("no error");
  } catch (const InputError& error) {
    CHECK(error.field() == "time/end");
  }
  options.end_time = 0.01;
  options.steps = 200000;
  try {
    march(rotor, reference_flow(), model, start(blades), options);
    FAIL("no error");
  } catch (const InputError& error) {
    CHECK(error.field() == "time/steps");
  }
  FlowConditions fast = reference_flow();
  fast.velocity = 1e300;
  options.max_internal_steps = MarchOptions{}.max_internal_steps;
  options.steps = 10;
  try {
    march(rotor, fast, model, start(blades), options);
    FAIL("no error");
  } catch (const InputError& error) {
    CHECK(error.field() == "flow/velocity");
  }
}

TEST_CASE("a coupled rotor marches as the exact propagation of the linear model",
          "[march][accuracy][coupling]") {
  // Mistuned blades and springs and dampers that differ per interface (blade-space path, B = 5
  // by the direct transform, B = 17 by the FFT), and tuned blades with uniform coupling (per
  // wave).
  for (int blades : {5, 4, 17}) {
    const bool tuned = blades == 4;
    const RotorAeroModel model = rotor_model(blades, synthetic_model);
    const std::vector<BladeProperties> rotor =
        tuned ? std::vector<BladeProperties>(blades, reference_blade())
              : mistuned_rotor(blades, 0.2);
    const BladeProperties blade = reference_blade();
    InterbladeCoupling shroud;
    for (int n = 0; n < (tuned ? 1 : blades); ++n) {
      shroud.bending_stiffness.push_back(0.2 * blade.bending_stiffness * (1.0 + 0.3 * std::cos(n)));
      shroud.torsion_stiffness.push_back(0.1 * blade.torsion_stiffness * (1.0 + 0.4 * std::sin(n)));
      shroud.bending_damping.push_back(3.0 + n);
      shroud.torsion_damping.push_back(2e-3 * (1.0 + 0.5 * n));
    }
    const InitialConditions initial = start(blades);
    MarchOptions options;
    options.end_time = 0.02;
    options.steps = 400;
    options.output_every = blades == 17 ? 40 : 1;  // few matrix exponentials of the large system
    const MarchHistories marched =
        march(rotor, reference_flow(), model, initial, options, {}, nullptr, shroud).histories;
    const LinearRotor coupled =
        assemble(rotor, reference_flow(), model, initial, written_out_coupling(shroud, blades));
    INFO("B = " << blades);
    CHECK(relative_gap(marched, exact_histories(coupled, marched)) < 1e-6);
    // The coupling matters: the uncoupled rotor's propagation is far from the march.
    const LinearRotor uncoupled = assemble(rotor, reference_flow(), model, initial);
    CHECK(relative_gap(marched, exact_histories(uncoupled, marched)) > 1e-2);
  }
}
