// What the stability analysis says about each mode's motion: its bending share against exact
// bending and torsion and against the closed-form in-vacuum eigenvector of the typical section,
// and where a mistuned rotor's modes live (a localised mode, a nearly tuned rotor's waves).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "aero_test_models.h"
#include "indicial/stability.h"

using namespace indicial;
using namespace indicial::test;

namespace {

// The bending share K_h h^2 / (K_h h^2 + K_a alpha^2) of the in-vacuum mode of frequency f_hz:
// its eigenvector from the first row of (K - w^2 M) x = 0 with M = [m, m d; m d, I_G + m d^2],
// K = diag(K_h, K_a): h = w^2 m d / (K_h - w^2 m) for alpha = 1.
double in_vacuum_bending_share(const BladeProperties& blade, double f_hz) {
  const double w2 = std::pow(2.0 * kPi * f_hz, 2);
  const double h = w2 * blade.mass * blade.cg_offset / (blade.bending_stiffness - w2 * blade.mass);
  const double bending = blade.bending_stiffness * h * h;
  return bending / (bending + blade.torsion_stiffness);
}

// The in-vacuum frequencies from det(K - w^2 M) = 0, solved here as a quadratic in w^2.
std::pair<double, double> in_vacuum_hz(const BladeProperties& b) {
  const double i_ea = b.inertia + b.mass * b.cg_offset * b.cg_offset;
  const double a = b.mass * i_ea - std::pow(b.mass * b.cg_offset, 2);
  const double sum = b.bending_stiffness * i_ea + b.torsion_stiffness * b.mass;
  const double product = b.bending_stiffness * b.torsion_stiffness;
  const double root = std::sqrt(sum * sum - 4.0 * a * product);
  return {std::sqrt((sum - root) / (2.0 * a)) / (2.0 * kPi),
          std::sqrt((sum + root) / (2.0 * a)) / (2.0 * kPi)};
}

double sum(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0);
}

}  // namespace

TEST_CASE("uncoupled aerodynamics make the modes pure bending and pure torsion",
          "[stability][mode-shape]") {
  BladeProperties blade = reference_blade();  // no static unbalance: d = 0
  blade.torsion_stiffness *= 4.0;             // torsion an octave above bending
  const RotorAeroModel model = rotor_model(4, synthetic_model);
  for (const IbpaModes& wave :
       tuned_rotor_modes(blade, reference_flow(), model, /*coupling=*/false)) {
    REQUIRE(wave.modes.size() == 2);
    CHECK(wave.modes[0].bending_share == Approx(1.0).margin(1e-12));
    CHECK(wave.modes[1].bending_share == Approx(0.0).margin(1e-12));
  }
  // The whole rotor, mistuned: every mode is one of the two motions.
  std::vector<BladeProperties> rotor(4, blade);
  rotor[1].bending_stiffness *= 1.05;
  const auto shapes = rotor_mode_shapes(rotor, reference_flow(), model, /*coupling=*/false);
  REQUIRE(shapes.size() == 8);
  for (std::size_t m = 0; m < shapes.size(); ++m) {
    CHECK(shapes[m].mode.bending_share == Approx(m < 4 ? 1.0 : 0.0).margin(1e-12));
  }
}

TEST_CASE("in still air the bending share is the closed-form eigenvector's",
          "[stability][mode-shape]") {
  BladeProperties blade = reference_blade();
  blade.cg_offset = GENERATE(0.002, 0.01, -0.005);
  const auto [lower_hz, upper_hz] = in_vacuum_hz(blade);
  const auto waves = tuned_rotor_modes(blade, reference_flow(), rotor_model(4, still_air_model));
  const IbpaModes& antiphase = waves[2];  // beta = 180 deg
  REQUIRE(antiphase.modes.size() == 2);
  CHECK(antiphase.modes[0].frequency_hz == Approx(lower_hz).epsilon(1e-10));
  CHECK(antiphase.modes[0].bending_share ==
        Approx(in_vacuum_bending_share(blade, lower_hz)).margin(1e-9));
  CHECK(antiphase.modes[1].bending_share ==
        Approx(in_vacuum_bending_share(blade, upper_hz)).margin(1e-9));
  // The two modes of one wave split the strain energy of both motions between them.
  CHECK(antiphase.modes[0].bending_share + antiphase.modes[1].bending_share ==
        Approx(1.0).margin(1e-9));
}

TEST_CASE("a much stiffer blade carries a mode of its own", "[stability][mode-shape]") {
  const int blades = 8;
  std::vector<BladeProperties> rotor(blades, reference_blade());
  rotor[5].bending_stiffness *= 2.0;
  rotor[5].torsion_stiffness *= 2.0;
  const auto shapes =
      rotor_mode_shapes(rotor, reference_flow(), rotor_model(blades, synthetic_model));
  REQUIRE(shapes.size() == 2 * blades);
  double most_localised = 0.0;
  for (const RotorMode& shape : shapes) {
    REQUIRE(shape.blade_participation.size() == blades);
    CHECK(sum(shape.blade_participation) == Approx(1.0).margin(1e-12));
    CHECK(sum(shape.ibpa_content) == Approx(1.0).margin(1e-12));
    const auto largest =
        std::max_element(shape.blade_participation.begin(), shape.blade_participation.end());
    CHECK(shape.dominant_blade == largest - shape.blade_participation.begin());
    if (shape.dominant_blade == 5) most_localised = std::max(most_localised, *largest);
  }
  CHECK(most_localised > 0.9);
  // The stiff blade's modes are the highest: above every tuned mode of the other blades.
  CHECK(shapes.back().dominant_blade == 5);
}

TEST_CASE("a nearly tuned rotor's modes are traveling waves shared by every blade",
          "[stability][mode-shape]") {
  const int blades = 6;
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  std::vector<BladeProperties> rotor(blades, reference_blade());
  rotor[2].bending_stiffness *= 1.0 + 1e-9;
  const auto tuned = tuned_rotor_modes(reference_blade(), reference_flow(), model);
  const auto shapes = rotor_mode_shapes(rotor, reference_flow(), model);
  REQUIRE(shapes.size() == 2 * blades);
  for (const RotorMode& shape : shapes) {
    for (double share : shape.blade_participation)
      CHECK(share == Approx(1.0 / blades).margin(1e-5));
    // The dominant wave is the phase angle whose tuned mode has this eigenvalue.
    double nearest = INFINITY, nearest_ibpa = -1.0;
    for (const IbpaModes& wave : tuned) {
      for (const AeroelasticMode& mode : wave.modes) {
        const double gap = std::abs(mode.eigenvalue - shape.mode.eigenvalue);
        if (gap < nearest) {
          nearest = gap;
          nearest_ibpa = std::fmod(wave.ibpa + 2.0 * kPi, 2.0 * kPi);
        }
      }
    }
    CHECK(nearest < 1e-6 * std::abs(shape.mode.eigenvalue));
    CHECK(shape.dominant_ibpa == Approx(nearest_ibpa).margin(1e-12));
  }
}
