// Friction dampers: the Jenkins element's hysteresis loop against its closed-form area and first
// harmonic, friction that cannot slip against the linear spring it then is, no change without
// friction, and the refusal of bad input. The limit cycle of a fluttering rotor against the
// describing-function estimate is in friction_limit_cycle_test.cpp.
#include "indicial/friction_damper.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "aero_test_models.h"
#include "friction_describing_function.h"
#include "indicial/input_error.h"
#include "indicial/march.h"

using namespace indicial;
using namespace indicial::test;

namespace {

// The work of the slip force over `cycles` cycles of x = X sin(2 pi i / samples) after one cycle
// of running in, per cycle.
double work_per_cycle(JenkinsElement element, double amplitude, int samples, int cycles) {
  const auto drive = [&](int from, int to) {
    for (int i = from; i < to; ++i) element.advance(amplitude * std::sin(2.0 * kPi * i / samples));
  };
  drive(0, samples);
  const double before = element.dissipated();
  drive(samples, samples * (cycles + 1));
  return (element.dissipated() - before) / cycles;
}

InitialConditions displaced(int blades) {
  InitialConditions start;
  start.h.assign(blades, 0.0);
  start.alpha.assign(blades, 0.0);
  for (int n = 0; n < blades; ++n) {
    start.h[n] = 2e-3 * std::cos(2.0 * n);
    start.alpha[n] = 0.03 * std::sin(1.0 + n);
  }
  return start;
}

std::vector<BladeProperties> mistuned_blades(int blades) {
  std::vector<BladeProperties> rotor(blades, reference_blade());
  for (int n = 0; n < blades; ++n) {
    rotor[n].bending_stiffness *= 1.0 + 0.04 * std::sin(1.9 * n + 0.2);
    rotor[n].torsion_stiffness *= 1.0 + 0.05 * std::cos(2.3 * n + 0.7);
  }
  return rotor;
}

double largest_gap(const BladeSeries& a, const BladeSeries& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE(
    "a harmonically driven Jenkins element dissipates the hysteresis area 4 f_s (X - f_s / k_t) "
    "per cycle, and nothing while it sticks",
    "[friction]") {
  const double slip = 2.0, stiffness = 10.0;
  const JenkinsElement element(slip, stiffness);
  for (double amplitude : {0.25, 1.0, 7.0}) {  // k_t X > f_s
    const double area = 4.0 * slip * (amplitude - slip / stiffness);
    // Samples at the turning points: the return map's loop is exact.
    CHECK(work_per_cycle(element, amplitude, 400, 2) == Approx(area).epsilon(1e-12));
    // Turning points between samples: the loop falls short by O(1 / samples^2).
    const double coarse = std::abs(work_per_cycle(element, amplitude, 101, 2) - area);
    const double fine = std::abs(work_per_cycle(element, amplitude, 1001, 2) - area);
    CHECK(coarse < 1e-2 * area);
    CHECK(fine < coarse / 50.0);
  }
  for (double amplitude : {0.05, 0.2}) {  // k_t X <= f_s: the contact sticks
    CHECK(work_per_cycle(element, amplitude, 400, 2) == 0.0);
  }
}

TEST_CASE("the Jenkins element's first harmonic is the describing function's stiffness and damping",
          "[friction]") {
  const double slip = 2.0, stiffness = 10.0;
  for (double amplitude : {0.3, 1.0, 4.0}) {
    JenkinsElement element(slip, stiffness);
    const int samples = 20000;
    double in_phase = 0.0, quadrature = 0.0;
    for (int cycle = 0; cycle < 2; ++cycle) {
      for (int i = 0; i < samples; ++i) {
        const double theta = 2.0 * kPi * i / samples;
        element.advance(amplitude * std::sin(theta));
        if (cycle == 1) {
          in_phase += element.force(amplitude * std::sin(theta)) * std::sin(theta) * 2.0 / samples;
          quadrature +=
              element.force(amplitude * std::sin(theta)) * std::cos(theta) * 2.0 / samples;
        }
      }
    }
    // f ~ K_eq x + (C_eq omega) x / omega': x = X sin, x' / omega = X cos.
    const JenkinsDescribingFunction equivalent = describing_function(slip, stiffness, amplitude);
    CHECK(in_phase == Approx(equivalent.stiffness * amplitude).epsilon(1e-3));
    CHECK(quadrature == Approx(equivalent.damping_times_frequency * amplitude).epsilon(1e-3));
  }
}

TEST_CASE("friction that cannot slip is the linear spring k_t, at the shroud and at the root",
          "[friction][march]") {
  const int blades = 3;
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  const auto rotor = mistuned_blades(blades);
  const double k_h = 0.3 * reference_blade().bending_stiffness;
  const double k_a = 0.2 * reference_blade().torsion_stiffness;
  MarchOptions options;
  options.steps = 300;
  options.output_every = 7;
  const double stuck = 1e30;  // f_s: never reached

  SECTION("shroud contacts, per interface values, against coupling springs") {
    FrictionDampers friction;
    friction.contacts = {
        {FrictionContacts::Place::shroud, FrictionContacts::Dof::bending, {stuck}, {k_h}},
        {FrictionContacts::Place::shroud,
         FrictionContacts::Dof::torsion,
         {stuck},
         {k_a, 0.5 * k_a, 2.0 * k_a}}};
    InterbladeCoupling springs;
    springs.bending_stiffness = {k_h};
    springs.torsion_stiffness = {k_a, 0.5 * k_a, 2.0 * k_a};
    const MarchResult a = march(rotor, reference_flow(), model, displaced(blades), options, {},
                                nullptr, {}, friction);
    const MarchResult b =
        march(rotor, reference_flow(), model, displaced(blades), options, {}, nullptr, springs);
    CHECK(a.summary.substeps == b.summary.substeps);
    CHECK(largest_gap(a.histories.h, b.histories.h) < 1e-10);
    CHECK(largest_gap(a.histories.alpha, b.histories.alpha) < 1e-10);
    REQUIRE(a.friction);
    for (double energy : a.friction->dissipated_energy) CHECK(energy == 0.0);
    // The recorded friction moment is the spring's: -k (a_n - a_{n+1}) + k (a_{n-1} - a_n).
    const auto& alpha = a.histories.alpha;
    const std::vector<double> k = springs.torsion_stiffness;
    const Eigen::Index last = alpha.rows() - 1;
    for (int n = 0; n < blades; ++n) {
      const int ahead = (n + 1) % blades, behind = (n + blades - 1) % blades;
      const double spring = -k[n] * (alpha(last, n) - alpha(last, ahead)) +
                            k[behind] * (alpha(last, behind) - alpha(last, n));
      CHECK(a.histories.friction_moment(last, n) == Approx(spring).epsilon(1e-9));
    }
  }
  SECTION("root contacts against stiffer blades") {
    FrictionDampers friction;
    friction.contacts = {
        {FrictionContacts::Place::root, FrictionContacts::Dof::bending, {stuck}, {k_h}}};
    auto stiffer = rotor;
    for (BladeProperties& blade : stiffer) blade.bending_stiffness += k_h;
    const MarchResult a = march(rotor, reference_flow(), model, displaced(blades), options, {},
                                nullptr, {}, friction);
    const MarchResult b = march(stiffer, reference_flow(), model, displaced(blades), options);
    CHECK(a.summary.substeps == b.summary.substeps);
    CHECK(largest_gap(a.histories.h, b.histories.h) < 1e-10);
    CHECK(largest_gap(a.histories.alpha, b.histories.alpha) < 1e-10);
  }
}

TEST_CASE("a march without friction is unchanged, bit for bit", "[friction][march]") {
  const int blades = 4;
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  MarchOptions options;
  options.steps = 200;
  const MarchResult a =
      march(mistuned_blades(blades), reference_flow(), model, displaced(blades), options);
  const MarchResult b = march(mistuned_blades(blades), reference_flow(), model, displaced(blades),
                              options, {}, nullptr, {}, FrictionDampers{});
  CHECK(a.summary.substeps == b.summary.substeps);
  CHECK(a.histories.h == b.histories.h);
  CHECK(a.histories.alpha == b.histories.alpha);
  CHECK(a.histories.lift == b.histories.lift);
  CHECK(a.histories.moment == b.histories.moment);
  CHECK(!b.friction);
  CHECK(b.histories.friction_lift.size() == 0);
}

TEST_CASE("friction results do not depend on how often the march records", "[friction][march]") {
  const int blades = 2;
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  FrictionDampers friction;
  friction.contacts = {
      {FrictionContacts::Place::root, FrictionContacts::Dof::torsion, {0.02}, {50.0}}};
  MarchOptions options;
  options.steps = 240;
  const auto run = [&](int every) {
    options.output_every = every;
    return march(mistuned_blades(blades), reference_flow(), model, displaced(blades), options, {},
                 nullptr, {}, friction);
  };
  const MarchResult a = run(1), b = run(16);
  REQUIRE(a.friction);
  REQUIRE(b.friction);
  CHECK(a.friction->dissipated_energy == b.friction->dissipated_energy);
  CHECK(a.friction->peak_alpha == b.friction->peak_alpha);
  CHECK(a.friction->dissipated_energy[0] > 0.0);
  CHECK(a.histories.alpha.bottomRows(1) == b.histories.alpha.bottomRows(1));
}

TEST_CASE("bad friction input is refused naming the field", "[friction]") {
  const int blades = 4;
  const auto field_of = [&](const FrictionDampers& friction) {
    try {
      validate(friction, blades);
    } catch (const InputError& error) {
      return error.field();
    }
    return std::string("accepted");
  };
  using Place = FrictionContacts::Place;
  using Dof = FrictionContacts::Dof;
  FrictionDampers f;
  f.contacts = {{Place::shroud, Dof::bending, {1.0}, {2.0}}};
  CHECK(field_of(f) == "accepted");
  f.contacts = {{Place::shroud, Dof::bending, {1.0, 2.0}, {2.0}}};
  CHECK(field_of(f) == "friction/shroud/slip_force");
  f.contacts = {{Place::root, Dof::torsion, {1.0}, {2.0, 2.0, 0.0, 2.0}}};
  CHECK(field_of(f) == "friction/root/contact_stiffness/2");
  f.contacts = {{Place::root, Dof::torsion, {std::nan("")}, {2.0}}};
  CHECK(field_of(f) == "friction/root/slip_force");
  f.contacts = {{Place::root, Dof::torsion, {}, {2.0}}};
  CHECK(field_of(f) == "friction/root/slip_force");
  f.contacts = {{Place::root, Dof::torsion, {1.0}, {2.0}}};
  f.amplitude_window = 0.0;
  CHECK(field_of(f) == "friction/amplitude_window");
  // The march refuses it too.
  MarchOptions options;
  options.steps = 10;
  CHECK_THROWS_AS(march(std::vector<BladeProperties>(blades, reference_blade()), reference_flow(),
                        rotor_model(blades, synthetic_model), {}, options, {}, nullptr, {}, f),
                  InputError);
  CHECK_THROWS_AS(JenkinsElement(-1.0, 1.0), std::invalid_argument);
}
