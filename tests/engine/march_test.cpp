#include "indicial/march.h"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>

#include "aero_test_models.h"

using namespace indicial;
using namespace indicial::test;

namespace {

std::vector<BladeProperties> mistuned_blades(int blades, double spread, bool mass_too) {
  std::vector<BladeProperties> result;
  for (int n = 0; n < blades; ++n) {
    BladeProperties blade = reference_blade();
    const double factor = 1.0 + spread * (n - 0.5 * (blades - 1)) / blades;
    blade.bending_stiffness *= factor;
    blade.torsion_stiffness /= factor;
    if (mass_too) {
      blade.mass *= 1.0 + 0.5 * (factor - 1.0);
      blade.inertia /= 1.0 + 0.3 * (factor - 1.0);
    }
    result.push_back(blade);
  }
  return result;
}

// Blade-space DFT energy of h at phase-angle index l, at output sample i.
double wave_energy(const MarchHistories& result, int l, std::size_t i) {
  const int blades = static_cast<int>(result.h.cols());
  Complex sum = 0.0;
  for (int n = 0; n < blades; ++n) {
    sum += result.h(i, n) * std::polar(1.0, -2.0 * kPi * n * l / blades);
  }
  return std::norm(sum);
}

}  // namespace

TEST_CASE("in-vacuum frequencies solve det(K - w^2 M) = 0 and match the reference example",
          "[structure]") {
  CHECK(in_vacuum_frequencies(reference_blade()).first_hz == Approx(107.6).epsilon(1e-3));
  CHECK(in_vacuum_frequencies(reference_blade()).second_hz == Approx(107.6).epsilon(1e-3));
  BladeProperties blade = reference_blade();
  blade.cg_offset = 0.01;
  blade.torsion_stiffness *= 4.0;
  Eigen::Matrix2d m, k;
  m << blade.mass, blade.mass * blade.cg_offset, blade.mass * blade.cg_offset,
      blade.inertia + blade.mass * blade.cg_offset * blade.cg_offset;
  k << blade.bending_stiffness, 0.0, 0.0, blade.torsion_stiffness;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(k, m);
  const InVacuumFrequencies f = in_vacuum_frequencies(blade);
  CHECK(f.first_hz == Approx(std::sqrt(solver.eigenvalues()[0]) / (2 * kPi)).epsilon(1e-12));
  CHECK(f.second_hz == Approx(std::sqrt(solver.eigenvalues()[1]) / (2 * kPi)).epsilon(1e-12));
}

TEST_CASE(
    "without aerodynamics every blade oscillates at its own in-vacuum frequencies and "
    "the RK4 error falls 16 times when the step halves",
    "[march]") {
  const int blades = 3;
  const RotorAeroModel still = rotor_model(blades, still_air_model);
  const FlowConditions flow = reference_flow();
  for (bool mass_mistuned : {false, true}) {
    const auto properties = mistuned_blades(blades, 0.3, mass_mistuned);
    const InitialConditions initial{
        {0.002, -0.001, 0.0005}, {0.01, 0.02, -0.03}, {0.1, 0.0, -0.3}, {0.0, 5.0, 1.0}};
    double previous_error = 0.0;
    for (int steps : {200, 400, 800}) {
      MarchOptions settings;
      settings.steps = steps;
      settings.end_time = 0.02;
      const MarchResult marched = march(properties, flow, still, initial, settings);
      const MarchHistories& result = marched.histories;
      REQUIRE(result.t.size() == static_cast<std::size_t>(steps + 1));
      double error = 0.0;
      for (int n = 0; n < blades; ++n) {
        const BladeProperties& b = properties[n];
        const double wh = std::sqrt(b.bending_stiffness / b.mass);
        const double wa = std::sqrt(b.torsion_stiffness / b.inertia);
        for (std::size_t i = 0; i < result.t.size(); ++i) {
          const double t = result.t[i];
          const double h =
              initial.h[n] * std::cos(wh * t) + initial.h_dot[n] / wh * std::sin(wh * t);
          const double a =
              initial.alpha[n] * std::cos(wa * t) + initial.alpha_dot[n] / wa * std::sin(wa * t);
          error = std::max({error, std::abs(result.h(i, n) - h) / 0.002,
                            std::abs(result.alpha(i, n) - a) / 0.03});
          CHECK(result.lift(i, n) == 0.0);
        }
      }
      if (previous_error > 0.0) CHECK(previous_error / error == Approx(16.0).epsilon(0.1));
      previous_error = error;
      CHECK(marched.summary.substeps == 1);  // the requested step resolves the modes
    }
    CHECK(previous_error < 1e-6);
  }
}

TEST_CASE("recursive and direct convolution agree to discretisation error and converge together",
          "[march]") {
  const RotorAeroModel model = rotor_model(4, synthetic_model);
  const auto blades = std::vector<BladeProperties>(4, reference_blade());
  const InitialConditions initial{{0.002, 0.0, 0.0, 0.0}, {}, {}, {0.0, 0.0, 3.0, 0.0}};
  auto run = [&](int steps, MarchOptions::Convolution convolution,
                 std::optional<int> history = std::nullopt) {
    MarchOptions settings;
    settings.steps = steps;
    settings.end_time = 0.02;
    settings.convolution = convolution;
    settings.history_steps = history;
    settings.output_every = steps / 50;
    return march(blades, reference_flow(), model, initial, settings).histories;
  };
  auto difference = [](const MarchHistories& a, const MarchHistories& b) {
    REQUIRE(a.t.size() == b.t.size());
    double d = 0.0;
    for (int n = 0; n < a.h.cols(); ++n) {
      for (std::size_t i = 0; i < a.t.size(); ++i) {
        d = std::max({d, std::abs(a.h(i, n) - b.h(i, n)) / 0.002,
                      std::abs(a.lift(i, n) - b.lift(i, n)) / 50.0});
      }
    }
    return d;
  };
  using C = MarchOptions::Convolution;
  const MarchHistories reference = run(3200, C::recursive);
  std::vector<double> gap, direct_error;
  for (int steps : {400, 800, 1600}) {
    const MarchHistories recursive = run(steps, C::recursive);
    const MarchHistories direct = run(steps, C::direct);
    gap.push_back(difference(recursive, direct));
    direct_error.push_back(difference(direct, reference));
  }
  // Second order (linear input between samples) against fourth.
  CHECK(gap[0] / gap[1] == Approx(4.0).epsilon(0.25));
  CHECK(gap[1] / gap[2] == Approx(4.0).epsilon(0.25));
  CHECK(direct_error[1] < direct_error[0] / 3.0);
  CHECK(direct_error[2] < 1e-4);
  // A history window longer than the run is the unbounded sum; a short one changes the answer.
  CHECK(difference(run(400, C::direct, 1000), run(400, C::direct)) < 1e-13);
  CHECK(difference(run(400, C::direct, 20), run(400, C::direct)) > 1e-3);
}

TEST_CASE("a tuned rotor started in one traveling wave stays in it", "[march]") {
  const int blades = 6, wave = 1;
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  InitialConditions initial;
  const double w = 2 * kPi * 107.6;
  for (int n = 0; n < blades; ++n) {
    const double phase = 2 * kPi * wave * n / blades;
    initial.h.push_back(0.002 * std::cos(phase));
    initial.h_dot.push_back(-0.002 * w * std::sin(phase));
    initial.alpha.push_back(0.01 * std::sin(phase));
  }
  MarchOptions settings;
  settings.steps = 600;
  settings.end_time = 0.03;
  for (bool tuned : {true, false}) {
    const auto properties = tuned ? std::vector<BladeProperties>(blades, reference_blade())
                                  : mistuned_blades(blades, 0.1, false);
    const MarchHistories result =
        march(properties, reference_flow(), model, initial, settings).histories;
    double leak = 0.0;
    for (std::size_t i = 0; i < result.t.size(); ++i) {
      double in_wave = 0.0, elsewhere = 0.0;
      for (int l = 0; l < blades; ++l) {
        (l == wave || l == blades - wave ? in_wave : elsewhere) += wave_energy(result, l, i);
      }
      leak = std::max(leak, elsewhere / in_wave);
    }
    if (tuned) {
      CHECK(leak < 1e-24);
    } else {
      CHECK(leak > 1e-6);
    }
  }
}

TEST_CASE("engine-order forcing on blade n is amplitude cos(2 pi f t - 2 pi EO n / B)", "[march]") {
  // Without aerodynamics and torsion, from rest: m h_tt + K h = F cos(w t - phi_n) has
  // h = F / (K - m w^2) [cos(w t - phi) - cos(phi) cos(w0 t) - (w / w0) sin(phi) sin(w0 t)].
  const int blades = 4;
  const RotorAeroModel still = rotor_model(blades, still_air_model);
  const auto properties = mistuned_blades(blades, 0.2, false);
  for (int order : {1, 2, 3, -1, 6}) {
    const EngineOrderForcing forcing{order, 80.0, 50.0, 0.0};
    MarchOptions settings;
    settings.steps = 2000;
    settings.end_time = 0.03;
    const MarchHistories result =
        march(properties, reference_flow(), still, {}, settings, forcing).histories;
    const double w = 2 * kPi * forcing.frequency_hz;
    double error = 0.0;
    for (int n = 0; n < blades; ++n) {
      const double m = properties[n].mass, k = properties[n].bending_stiffness;
      const double w0 = std::sqrt(k / m), phi = 2 * kPi * order * n / blades;
      for (std::size_t i = 0; i < result.t.size(); ++i) {
        const double t = result.t[i];
        const double h = forcing.lift_amplitude / (k - m * w * w) *
                         (std::cos(w * t - phi) - std::cos(phi) * std::cos(w0 * t) -
                          w / w0 * std::sin(phi) * std::sin(w0 * t));
        error = std::max(error, std::abs(result.h(i, n) - h));
      }
    }
    CHECK(error < 1e-9);
  }
}

TEST_CASE("a march cancelled by its progress callback stops early and keeps what it has",
          "[march]") {
  const RotorAeroModel model = rotor_model(4, synthetic_model);
  MarchOptions settings;
  settings.steps = 100000;
  settings.end_time = 0.1;
  int calls = 0;
  const MarchResult result =
      march(std::vector<BladeProperties>(4, reference_blade()), reference_flow(), model,
            {{0.002, 0, 0, 0}, {}, {}, {}}, settings, std::nullopt, [&](double progress) {
              CHECK(progress < 1.0);
              return ++calls < 3;
            });
  CHECK(result.summary.cancelled);
  CHECK(result.summary.steps < 5000);
  CHECK(result.histories.t.size() == static_cast<std::size_t>(result.summary.steps) + 1);
  CHECK(result.histories.moment.rows() == static_cast<long>(result.histories.t.size()));
}

TEST_CASE("output_every decimates the record and always keeps the last step", "[march]") {
  const RotorAeroModel model = rotor_model(4, synthetic_model);
  MarchOptions settings;
  settings.steps = 100;
  settings.end_time = 0.01;
  settings.output_every = 30;
  const MarchResult result =
      march(std::vector<BladeProperties>(4, reference_blade()), reference_flow(), model,
            {{0.002, 0, 0, 0}, {}, {}, {}}, settings);
  REQUIRE(result.histories.t.size() == 5);
  CHECK(result.histories.t[1] == Approx(0.003));
  CHECK(result.histories.t.back() == Approx(0.01));
  CHECK(result.summary.steps == 100);
}

TEST_CASE("inconsistent march input is rejected with a message", "[march]") {
  const RotorAeroModel model = rotor_model(4, synthetic_model);
  MarchOptions settings;
  const auto blades = std::vector<BladeProperties>(4, reference_blade());
  CHECK_THROWS_WITH(march(blades, reference_flow(), model, {{0.1, 0.2}, {}, {}, {}}, settings),
                    "initial h needs 4 entries, has 2");
  CHECK_THROWS_WITH(march(std::vector<BladeProperties>(3, reference_blade()), reference_flow(),
                          model, {}, settings),
                    "the rotor has 3 blades but the aerodynamic model 4 phase angles");
  settings.history_steps = 10;
  CHECK_THROWS_WITH(march(blades, reference_flow(), model, {}, settings),
                    "history_steps applies to the direct convolution only");
  RotorAeroModel broken = model;
  broken.ibpas[3].lift_h.a[1] += Complex(0.0, 0.1);
  CHECK_THROWS_WITH(march(blades, reference_flow(), broken, {}, MarchOptions{}),
                    "C_Lh at IBPA indices 1 and B - 1 are not complex conjugates (same mu, "
                    "conjugate a and nu)");
}
