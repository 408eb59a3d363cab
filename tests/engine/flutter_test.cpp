// The flutter sweep against the stability analysis at the velocities it finds, against the
// flutter equation of the coefficient solver solved here at complex frequency (no fit), and the
// divergence velocity against its closed form. A mistuned rotor's sweep: mistuned by round-off it
// flutters where the tuned rotor does; really mistuned, the stability analysis of the whole
// rotor has a mode of zero damping at its flutter velocity, and its march (time integration, not
// an eigenproblem) decays below that velocity and grows above it.
#include "indicial/flutter.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "indicial/cascade_fit.h"
#include "indicial/coefficients.h"
#include "indicial/input_error.h"
#include "indicial/march.h"
#include "indicial/stability.h"

using indicial::Complex;
using indicial::kPi;

namespace {

const indicial::Cascade kReference{30.0 * kPi / 180.0, 1.0, 0.5};
const indicial::BladeProperties kBlade{0.8640, 0.000462, 0.0, 394600.0, 211.0};
constexpr double kDensity = 1.225;
constexpr double kChord = 0.1;

const indicial::RotorAeroModel& reference_rotor() {
  static const indicial::RotorAeroModel rotor = [] {
    indicial::CascadeFitOptions settings;
    settings.rational.poles = 2;
    return indicial::fit_rotor(kReference, 4, settings);
  }();
  return rotor;
}

indicial::FlutterOptions sweep(double from, double to, int points) {
  indicial::FlutterOptions options;
  options.density = kDensity;
  options.chord = kChord;
  options.fit_k_max = 10.0;
  for (int i = 0; i < points; ++i)
    options.velocities.push_back(from + (to - from) * i / (points - 1));
  return options;
}

const indicial::FlutterAnalysis& reference_sweep() {
  static const indicial::FlutterAnalysis analysis =
      indicial::flutter_analysis(kBlade, reference_rotor(), sweep(20.0, 400.0, 39),
                                 indicial::FlutterCheckInput{kReference, {}});
  return analysis;
}

// The least damping ratio of every structural mode of the tuned rotor at U (the stability
// analysis, not the sweep).
double least_damping(double velocity) {
  double least = INFINITY;
  for (const auto& wave :
       indicial::tuned_rotor_modes(kBlade, {kDensity, velocity, kChord}, reference_rotor())) {
    for (const auto& mode : wave.modes) least = std::min(least, mode.damping_ratio);
  }
  return least;
}

// det(p^2 M + K - Q(k)) of one wave with the coefficient solver, p = j k (engine units).
Complex flutter_determinant(const indicial::CoefficientSolver& solver, double velocity, Complex p) {
  const double rho = kDensity, c = kChord, u = velocity;
  const auto coefficients = solver.at(Complex(0.0, -1.0) * p);
  // Rows lift and moment divided by rho U^2 c and rho U^2 c^2, h in chords.
  const Complex m11 = kBlade.mass / (rho * c * c) * p * p +
                      kBlade.bending_stiffness / (rho * u * u) - p * coefficients.lift_h;
  const Complex m12 = -coefficients.lift_alpha;
  const Complex m21 = -p * coefficients.moment_h;
  const Complex m22 = kBlade.inertia / (rho * c * c * c * c) * p * p +
                      kBlade.torsion_stiffness / (rho * u * u * c * c) - coefficients.moment_alpha;
  return m11 * m22 - m12 * m21;
}

// Torsion stiffness alternating (1 + share), (1 - share) around the blades.
std::vector<indicial::BladeProperties> alternating(double share) {
  std::vector<indicial::BladeProperties> blades(4, kBlade);
  for (int n = 0; n < 4; ++n) blades[n].torsion_stiffness *= n % 2 ? 1 - share : 1 + share;
  return blades;
}

// The largest |h| and |alpha| c (both in m) over the blades in the samples [from, to) of a march.
double largest_motion(const indicial::MarchHistories& histories, std::size_t from, std::size_t to) {
  double largest = 0.0;
  for (std::size_t i = from; i < to; ++i) {
    for (int n = 0; n < 4; ++n) {
      largest = std::max(
          {largest, std::abs(histories.h(i, n)), std::abs(histories.alpha(i, n)) * kChord});
    }
  }
  return largest;
}

}  // namespace

TEST_CASE("the flutter velocity is where the stability analysis's least damping vanishes",
          "[flutter]") {
  const auto& analysis = reference_sweep();
  REQUIRE(analysis.flutter);
  const auto& point = *analysis.flutter;
  INFO("flutter at " << point.velocity << " m/s, " << point.frequency_hz << " Hz, IBPA "
                     << point.ibpa * 180.0 / kPi);
  CHECK(std::abs(least_damping(point.velocity)) < 1e-6);
  CHECK(least_damping(point.velocity * (1.0 - 1e-4)) > 0.0);
  CHECK(least_damping(point.velocity * (1.0 + 1e-4)) < 0.0);
  // The refinement met its tolerance, and the bracket holds the root.
  CHECK((std::abs(point.damping_ratio) <= 1e-9 ||
         point.bracket_high - point.bracket_low <= 1e-8 * point.bracket_high));
  CHECK(point.bracket_low <= point.velocity);
  CHECK(point.velocity <= point.bracket_high);
  CHECK(point.reduced_frequency ==
        Approx(2.0 * kPi * point.frequency_hz * kChord / point.velocity).epsilon(1e-12));
  // Below it every mode of the sweep decays.
  for (const auto& curve : analysis.curves) {
    for (std::size_t i = 0; i < analysis.velocities.size(); ++i) {
      if (analysis.velocities[i] < point.bracket_low && curve.damping_ratio[i]) {
        CHECK(*curve.damping_ratio[i] > 0.0);
      }
    }
  }
}

TEST_CASE("at the flutter point the fit-free flutter determinant vanishes to the fit's error",
          "[flutter]") {
  const auto& point = *reference_sweep().flutter;
  REQUIRE(point.determinant_check);
  const auto& check = *point.determinant_check;
  // Weyl: the fitted flutter matrix is singular there, so the exact one's smallest singular value
  // is at most the distance between the two.
  CHECK(check.relative_singular_value <= check.fit_error_bound * (1.0 + 1e-9));
  CHECK(check.fit_error_bound < 1e-2);
  // The root of the exact equation, found here from the fitted eigenvalue by a secant iteration.
  const indicial::CoefficientSolver solver(kReference, point.ibpa,
                                           2.0 * point.reduced_frequency + 1, {.terms = 24});
  const double scale = point.velocity / kChord;
  Complex previous = point.eigenvalue / scale * 1.001, current = point.eigenvalue / scale;
  Complex f_previous = flutter_determinant(solver, point.velocity, previous);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Complex f_current = flutter_determinant(solver, point.velocity, current);
    const Complex next = current - f_current * (current - previous) / (f_current - f_previous);
    previous = current;
    f_previous = f_current;
    current = next;
    if (std::abs(current - previous) < 1e-13 * std::abs(current)) break;
  }
  const Complex exact = current * scale;
  INFO("fitted " << point.eigenvalue << " exact " << exact << " reported " << check.eigenvalue);
  CHECK(std::abs(exact - check.eigenvalue) < 1e-8 * std::abs(exact));
  // Frequency and implied damping within the fits' stated error at that IBPA (max error relative
  // to max|C|): zero damping at the fitted flutter velocity, up to the fit.
  const auto& fits = reference_rotor().ibpas[point.ibpa_index];
  const double fit_error = std::max({fits.lift_h.max_error, fits.lift_alpha.max_error,
                                     fits.moment_h.max_error, fits.moment_alpha.max_error});
  INFO("the fits' max error " << fit_error);
  CHECK(std::abs(exact.imag() - point.eigenvalue.imag()) < fit_error * std::abs(exact.imag()));
  CHECK(std::abs(check.damping_ratio) < fit_error);
}

TEST_CASE("a sweep below the flutter velocity finds no flutter", "[flutter]") {
  const double flutter = reference_sweep().flutter->velocity;
  const auto analysis =
      indicial::flutter_analysis(kBlade, reference_rotor(), sweep(20.0, 0.9 * flutter, 10));
  CHECK_FALSE(analysis.flutter);
  CHECK(least_damping(0.9 * flutter) > 0.0);
  CHECK(analysis.eigen_solves == 10 * 4);
}

TEST_CASE("the divergence velocity is the closed form K_a = rho U^2 c^2 C_Ma(0)", "[flutter]") {
  // Statically the bending coefficients (which multiply h') vanish, so the static stiffness is
  // triangular: it is singular where the torsion stiffness equals the steady pitching moment.
  double expected = INFINITY;
  for (int l : {0, 2}) {
    const double moment = reference_rotor().ibpas[l].moment_alpha(0.0).real();
    if (moment > 0.0) {
      expected = std::min(
          expected, std::sqrt(kBlade.torsion_stiffness / (kDensity * kChord * kChord * moment)));
    }
  }
  const auto& analysis = reference_sweep();
  if (expected > 400.0) {
    CHECK_FALSE(analysis.divergence);
  } else {
    REQUIRE(analysis.divergence);
    CHECK(analysis.divergence->velocity == Approx(expected).epsilon(1e-7));
  }
}

TEST_CASE("every curve follows one mode through a crossing of frequencies", "[flutter]") {
  // Torsion stiffness x4 (torsion at 215 Hz in vacuum) and no coupling: each mode is pure
  // bending or pure torsion, and the torsion frequency falls through the bending one as U grows.
  indicial::BladeProperties stiff = kBlade;
  stiff.torsion_stiffness *= 4.0;
  auto options = sweep(20.0, 270.0, 26);
  options.coupling = false;
  const auto analysis = indicial::flutter_analysis(stiff, reference_rotor(), options);
  REQUIRE(analysis.curves.size() == 8);
  const double bending_hz = std::sqrt(stiff.bending_stiffness / stiff.mass) / (2.0 * kPi);
  int crossings = 0;
  for (std::size_t c = 0; c < analysis.curves.size(); c += 2) {
    const auto& lower = analysis.curves[c];  // bending, the lower at the first velocity
    const auto& upper = analysis.curves[c + 1];
    CHECK(lower.bending_share > 1.0 - 1e-12);
    CHECK(upper.bending_share < 1e-12);
    for (std::size_t i = 0; i < analysis.velocities.size(); ++i) {
      REQUIRE(lower.frequency_hz[i]);
      CHECK(std::abs(*lower.frequency_hz[i] - bending_hz) < 0.1 * bending_hz);
      if (!upper.frequency_hz[i]) continue;
      if (i > 0 && upper.frequency_hz[i - 1]) {
        CHECK(*upper.frequency_hz[i] < *upper.frequency_hz[i - 1]);
      }
      if (*upper.frequency_hz[i] < *lower.frequency_hz[i]) ++crossings;
    }
  }
  CHECK(crossings > 0);  // the test does cross the frequencies
}

TEST_CASE("a sweep that is empty, unordered or not positive is refused", "[flutter]") {
  auto options = sweep(20.0, 100.0, 3);
  options.velocities = {50.0, 40.0};
  CHECK_THROWS_AS(indicial::flutter_analysis(kBlade, reference_rotor(), options),
                  indicial::InputError);
  options.velocities = {};
  CHECK_THROWS_AS(indicial::flutter_analysis(kBlade, reference_rotor(), options),
                  indicial::InputError);
  options.velocities = {-1.0, 10.0};
  CHECK_THROWS_AS(indicial::flutter_analysis(kBlade, reference_rotor(), options),
                  indicial::InputError);
}

TEST_CASE("reduced frequencies above the fit's range are flagged, never silently trusted",
          "[flutter]") {
  // At 5 m/s the modes near 100 Hz have k = 2 pi f c / U near 13, above k_max = 10.
  const auto low = indicial::flutter_analysis(kBlade, reference_rotor(), sweep(5.0, 60.0, 12));
  REQUIRE_FALSE(low.warnings.empty());
  CHECK(low.warnings.front().find("exceeds the fit's k_max = 10") != std::string::npos);
  const auto inside = indicial::flutter_analysis(kBlade, reference_rotor(), sweep(20.0, 60.0, 5));
  CHECK(inside.warnings.empty());
}

TEST_CASE("a sweep that starts above the flutter velocity says so instead of a crossing",
          "[flutter]") {
  const double flutter = reference_sweep().flutter->velocity;
  const auto analysis = indicial::flutter_analysis(kBlade, reference_rotor(),
                                                   sweep(1.01 * flutter, 1.3 * flutter, 4));
  CHECK_FALSE(analysis.flutter);
  bool warned = false;
  for (const auto& warning : analysis.warnings) {
    warned = warned || warning.find("unstable already at the first velocity") != std::string::npos;
  }
  CHECK(warned);
}

TEST_CASE("a rotor mistuned by round-off flutters where the tuned rotor does", "[flutter]") {
  const indicial::FlutterOptions options = sweep(20.0, 400.0, 39);
  const auto tuned = indicial::flutter_analysis(kBlade, reference_rotor(), options);
  const auto mistuned =
      indicial::mistuned_flutter_analysis(alternating(1e-9), reference_rotor(), options);
  CHECK(mistuned.mistuned);
  CHECK_FALSE(tuned.mistuned);
  CHECK(mistuned.curves.size() == 2 * 4);
  REQUIRE(tuned.flutter);
  REQUIRE(mistuned.flutter);
  CHECK(mistuned.flutter->velocity == Approx(tuned.flutter->velocity).epsilon(1e-6));
  CHECK(mistuned.flutter->frequency_hz == Approx(tuned.flutter->frequency_hz).epsilon(1e-6));
  CHECK(mistuned.flutter->ibpa_index == tuned.flutter->ibpa_index);
  REQUIRE(tuned.divergence);
  REQUIRE(mistuned.divergence);
  CHECK(mistuned.divergence->velocity == Approx(tuned.divergence->velocity).epsilon(1e-6));
}

TEST_CASE(
    "a mistuned rotor's flutter velocity is where the whole rotor has a mode of zero damping "
    "and its march turns from decay to growth",
    "[flutter][march]") {
  const std::vector<indicial::BladeProperties> blades = alternating(0.05);
  const auto analysis =
      indicial::mistuned_flutter_analysis(blades, reference_rotor(), sweep(20.0, 400.0, 39));
  REQUIRE(analysis.flutter);
  const double flutter = analysis.flutter->velocity;
  // The stability analysis of the whole rotor at that velocity.
  double least = INFINITY;
  for (const auto& mode :
       indicial::rotor_modes(blades, {kDensity, flutter, kChord}, reference_rotor())) {
    least = std::min(least, mode.damping_ratio);
  }
  CHECK(std::abs(least) < 1e-6);
  // The march of the same rotor (blade 0 bent, blade 2 twisted), 15 % below and above: over its
  // second half, where the other modes have died away, the least-damped mode alone decays or grows.
  indicial::MarchOptions settings;
  settings.end_time = 1.0;
  settings.steps = 20000;
  indicial::InitialConditions start;
  start.h = {0.002, 0.0, 0.0, 0.0};
  start.alpha = {0.0, 0.0, 0.01, 0.0};
  const std::size_t quarter = static_cast<std::size_t>(settings.steps) / 4;
  for (double factor : {0.85, 1.15}) {
    const auto histories = indicial::march(blades, {kDensity, factor * flutter, kChord},
                                           reference_rotor(), start, settings)
                               .histories;
    const double early = largest_motion(histories, 2 * quarter, 3 * quarter);
    const double late = largest_motion(histories, 3 * quarter, 4 * quarter + 1);
    double least_there = INFINITY;
    for (const auto& mode :
         indicial::rotor_modes(blades, {kDensity, factor * flutter, kChord}, reference_rotor())) {
      least_there = std::min(least_there, mode.damping_ratio);
    }
    INFO("U = " << factor << " U_f, least damping ratio " << least_there << ": largest motion "
                << early << " then " << late);
    CHECK((factor < 1.0 ? least_there > 0.0 : least_there < 0.0));
    CHECK((factor < 1.0 ? late < early : late > early));
  }
}

TEST_CASE("a mistuned sweep needs one blade per phase angle", "[flutter]") {
  std::vector<indicial::BladeProperties> three = alternating(0.05);
  three.pop_back();
  CHECK_THROWS_AS(
      indicial::mistuned_flutter_analysis(three, reference_rotor(), sweep(20.0, 100.0, 3)),
      indicial::InputError);
}
