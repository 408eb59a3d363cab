#include "indicial/forced_response.h"

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>
#include <vector>

#include "aero_test_models.h"
#include "indicial/march.h"
#include "indicial/stability.h"

using namespace indicial;
using namespace indicial::test;

namespace {

std::vector<BladeProperties> tuned_blades(int blades) {
  return std::vector<BladeProperties>(blades, reference_blade());
}

// Blade n's stiffness and mass scaled by 1 + spread cos(2.3 n + 0.7) (and its sine).
std::vector<BladeProperties> mistuned(int blades, double spread) {
  std::vector<BladeProperties> properties = tuned_blades(blades);
  for (int n = 0; n < blades; ++n) {
    properties[n].torsion_stiffness *= 1.0 + spread * std::cos(2.3 * n + 0.7);
    properties[n].bending_stiffness *= 1.0 + spread * std::sin(1.9 * n + 0.2);
    properties[n].mass *= 1.0 + 0.5 * spread * std::cos(1.3 * n);
  }
  return properties;
}

std::vector<double> sweep(double from, double to, int points) {
  std::vector<double> f(points);
  for (int i = 0; i < points; ++i) f[i] = from + (to - from) * i / (points - 1);
  return f;
}

// The steady sinusoid X with x(t) ~ Re(X exp(j w t)) by least squares over samples t >= start.
Complex fitted_harmonic(const std::vector<double>& t, const std::vector<double>& x, double w,
                        double start) {
  std::vector<int> rows;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= start) rows.push_back(static_cast<int>(i));
  }
  Eigen::MatrixXd basis(rows.size(), 2);
  Eigen::VectorXd values(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    basis(r, 0) = std::cos(w * t[rows[r]]);
    basis(r, 1) = std::sin(w * t[rows[r]]);
    values[r] = x[rows[r]];
  }
  const Eigen::Vector2d ab = basis.colPivHouseholderQr().solve(values);
  return {ab[0], -ab[1]};  // a cos + b sin = Re((a - j b) exp(j w t))
}

// The largest relative difference over the blades between the marched record's late harmonic
// (fitted from `start`) and the steady response, for h and for alpha.
std::pair<double, double> largest_harmonic_errors(const MarchHistories& record,
                                                  const std::vector<BladeHarmonic>& steady,
                                                  double w, double start) {
  double h_error = 0.0, alpha_error = 0.0;
  for (std::size_t n = 0; n < steady.size(); ++n) {
    const int blade = static_cast<int>(n);
    const Complex h =
        fitted_harmonic(record.t, MarchHistories::of_blade(record.h, blade), w, start);
    const Complex alpha =
        fitted_harmonic(record.t, MarchHistories::of_blade(record.alpha, blade), w, start);
    h_error = std::max(h_error, std::abs(h - steady[n].h) / std::abs(steady[n].h));
    alpha_error =
        std::max(alpha_error, std::abs(alpha - steady[n].alpha) / std::abs(steady[n].alpha));
  }
  return {h_error, alpha_error};
}

// The aerodynamic force matrix of phase angle l at reduced frequency k, SI (N/m and N per m and
// rad): [L; M] = Q [h; alpha], from the fits' rational functions (theory.md (1.8)).
Eigen::Matrix2cd aerodynamic_matrix(const IbpaModel& model, double k, const FlowConditions& flow,
                                    bool coupling) {
  const double q = flow.density * flow.velocity * flow.velocity;
  const double c = flow.chord;
  const Complex jk = kJ * k;
  Eigen::Matrix2cd matrix;
  matrix << q * jk * evaluate(model.lift_h, k),
      coupling ? q * c * evaluate(model.lift_alpha, k) : 0.0,
      coupling ? q * c * jk * evaluate(model.moment_h, k) : 0.0,
      q * c * c * evaluate(model.moment_alpha, k);
  return matrix;
}

// a x = b by Gaussian elimination with partial pivoting, written here: Eigen's complex solvers
// instantiated in this file would replace the engine's (built with other complex-division flags).
Eigen::VectorXcd gaussian_elimination(Eigen::MatrixXcd a, Eigen::VectorXcd b) {
  const int n = static_cast<int>(b.size());
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    for (int row = col + 1; row < n; ++row) {
      if (std::abs(a(row, col)) > std::abs(a(pivot, col))) pivot = row;
    }
    for (int j = 0; j < n; ++j) std::swap(a(col, j), a(pivot, j));
    std::swap(b[col], b[pivot]);
    for (int row = col + 1; row < n; ++row) {
      const Complex factor = a(row, col) / a(col, col);
      for (int j = col; j < n; ++j) a(row, j) -= factor * a(col, j);
      b[row] -= factor * b[col];
    }
  }
  Eigen::VectorXcd x(n);
  for (int row = n - 1; row >= 0; --row) {
    Complex sum = b[row];
    for (int j = row + 1; j < n; ++j) sum -= a(row, j) * x[j];
    x[row] = sum / a(row, row);
  }
  return x;
}

// Every blade's motion from one dense blade-space solve (2B unknowns, SI):
//   (K_n - w^2 M_n) x_n - sum_p Q(n - p) x_p = F exp(-j 2 pi EO n / B),
//   Q(d) = (1/B) sum_l Q_l exp(j d beta_l).
std::vector<BladeHarmonic> blade_space_solve(const std::vector<BladeProperties>& blades,
                                             const FlowConditions& flow,
                                             const RotorAeroModel& model,
                                             const EngineOrderForcing& forcing, double f_hz,
                                             bool coupling) {
  const int b = static_cast<int>(blades.size());
  const double w = 2 * kPi * f_hz, k = w * flow.chord / flow.velocity;
  Eigen::MatrixXcd system = Eigen::MatrixXcd::Zero(2 * b, 2 * b);
  Eigen::VectorXcd force(2 * b);
  for (int n = 0; n < b; ++n) {
    const BladeProperties& p = blades[n];
    const double md = p.mass * p.cg_offset;
    Eigen::Matrix2d mass, stiffness;
    mass << p.mass, md, md, p.inertia + md * p.cg_offset;
    stiffness << p.bending_stiffness, 0, 0, p.torsion_stiffness;
    system.block<2, 2>(2 * n, 2 * n) += (stiffness - w * w * mass).cast<Complex>();
    const Complex phase = std::polar(1.0, -2 * kPi * forcing.engine_order * n / b);
    force[2 * n] = forcing.lift_amplitude * phase;
    force[2 * n + 1] = forcing.moment_amplitude * phase;
    for (int m = 0; m < b; ++m) {
      Eigen::Matrix2cd influence = Eigen::Matrix2cd::Zero();
      for (int l = 0; l < b; ++l) {
        influence += aerodynamic_matrix(model.ibpas[l], k, flow, coupling) *
                     std::polar(1.0 / b, 2 * kPi * l * (n - m) / b);
      }
      system.block<2, 2>(2 * n, 2 * m) -= influence;
    }
  }
  const Eigen::VectorXcd x = gaussian_elimination(system, force);
  std::vector<BladeHarmonic> result(b);
  for (int n = 0; n < b; ++n) result[n] = {x[2 * n], x[2 * n + 1]};
  return result;
}

double largest_deviation(const std::vector<BladeHarmonic>& a, const std::vector<BladeHarmonic>& b,
                         double h_scale, double alpha_scale) {
  double deviation = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    deviation = std::max({deviation, std::abs(a[n].h - b[n].h) / h_scale,
                          std::abs(a[n].alpha - b[n].alpha) / alpha_scale});
  }
  return deviation;
}

double largest_h(const std::vector<BladeHarmonic>& x) {
  double h = 0.0;
  for (const BladeHarmonic& blade : x) h = std::max(h, std::abs(blade.h));
  return h;
}

double largest_alpha(const std::vector<BladeHarmonic>& x) {
  double alpha = 0.0;
  for (const BladeHarmonic& blade : x) alpha = std::max(alpha, std::abs(blade.alpha));
  return alpha;
}

}  // namespace

TEST_CASE("without aerodynamics the steady response is the 2-DOF harmonic solution", "[forced]") {
  // (K - w^2 M) x = F by Cramer's rule, M = [[m, m d], [m d, I_G + m d^2]], K = diag(K_h, K_a).
  const int b = 5;
  BladeProperties blade = reference_blade();
  blade.cg_offset = 0.004;
  blade.torsion_stiffness *= 2.0;
  const RotorAeroModel still = rotor_model(b, still_air_model);
  const EngineOrderForcing forcing{2, 0.0, 40.0, 0.3};
  for (double f : {30.0, 95.0, 131.0, 400.0}) {
    const double w = 2 * kPi * f, md = blade.mass * blade.cg_offset;
    const double a11 = blade.bending_stiffness - w * w * blade.mass, a12 = -w * w * md;
    const double a22 = blade.torsion_stiffness - w * w * (blade.inertia + md * blade.cg_offset);
    const double det = a11 * a22 - a12 * a12;
    const double h = (forcing.lift_amplitude * a22 - a12 * forcing.moment_amplitude) / det;
    const double alpha = (a11 * forcing.moment_amplitude - a12 * forcing.lift_amplitude) / det;
    const auto x = steady_response(std::vector<BladeProperties>(b, blade), reference_flow(), still,
                                   forcing, f);
    for (int n = 0; n < b; ++n) {
      const Complex phase = std::polar(1.0, -2 * kPi * forcing.engine_order * n / b);
      CHECK(std::abs(x[n].h - h * phase) < 1e-12 * std::abs(h));
      CHECK(std::abs(x[n].alpha - alpha * phase) < 1e-12 * std::abs(alpha));
    }
  }
}

TEST_CASE("the tuned steady amplitude is the late-time amplitude of a long march", "[forced]") {
  // Every mode of the rotor must decay for the march to settle: the torsion-stiff variant of the
  // reference blade (torsion 215 Hz) with the phase-dependent fits.
  const int b = 4;
  const RotorAeroModel model = rotor_model(b, synthetic_model);
  std::vector<BladeProperties> blades = tuned_blades(b);
  for (BladeProperties& blade : blades) blade.torsion_stiffness *= 4.0;
  // The slowest structural decay of the rotor sets the march's length: 16 decay times.
  double slowest = 0.0;
  for (const IbpaModes& wave : tuned_rotor_modes(blades[0], reference_flow(), model)) {
    for (const AeroelasticMode& mode : wave.modes) {
      REQUIRE(mode.decay_time);
      slowest = std::max(slowest, *mode.decay_time);
    }
  }
  for (int order : {1, 2}) {
    const EngineOrderForcing forcing{order, 104.0, 60.0, 0.2};
    const double period = 1.0 / forcing.frequency_hz;
    MarchOptions settings;
    settings.end_time = std::ceil(16.0 * slowest / period) * period;
    settings.steps = static_cast<int>(std::lround(settings.end_time / period)) * 64;
    const MarchHistories record =
        march(blades, reference_flow(), model, {}, settings, forcing).histories;
    const auto steady = steady_response(blades, reference_flow(), model, forcing, 104.0);
    const double start = settings.end_time - 5.0 * period, w = 2 * kPi * forcing.frequency_hz;
    const auto [h_error, alpha_error] = largest_harmonic_errors(record, steady, w, start);
    INFO("slowest decay " << slowest << " s, march " << settings.end_time << " s");
    CHECK(h_error < 1e-5);
    CHECK(alpha_error < 1e-5);
  }
}

TEST_CASE(
    "with mistuned coupling between blades the steady amplitude is the late-time amplitude of a "
    "long march",
    "[forced][coupling]") {
  const int b = 4;
  const RotorAeroModel model = rotor_model(b, synthetic_model);
  std::vector<BladeProperties> blades = mistuned(b, 0.05);
  for (BladeProperties& blade : blades) blade.torsion_stiffness *= 4.0;
  InterbladeCoupling shroud;
  shroud.bending_stiffness = {4e4, 6e4, 5e4, 3e4};
  shroud.torsion_stiffness = {20.0, 10.0, 30.0, 15.0};
  shroud.bending_damping = {5.0};
  const LeastDampedModes modes =
      least_damped_modes(blades, reference_flow(), model, true, 8, 256, shroud);
  REQUIRE(modes.modes.front().mode.decay_time);
  const double slowest = *modes.modes.front().mode.decay_time;
  const EngineOrderForcing forcing{1, 104.0, 60.0, 0.2};
  const double period = 1.0 / forcing.frequency_hz;
  MarchOptions settings;
  settings.end_time = std::ceil(16.0 * slowest / period) * period;
  settings.steps = static_cast<int>(std::lround(settings.end_time / period)) * 64;
  const MarchHistories record =
      march(blades, reference_flow(), model, {}, settings, forcing, nullptr, shroud).histories;
  const auto steady =
      steady_response(blades, reference_flow(), model, forcing, 104.0, true, shroud);
  const auto uncoupled = steady_response(blades, reference_flow(), model, forcing, 104.0);
  const double start = settings.end_time - 5.0 * period, w = 2 * kPi * forcing.frequency_hz;
  const auto [h_error, alpha_error] = largest_harmonic_errors(record, steady, w, start);
  double coupling_effect = 0.0;
  for (int n = 0; n < b; ++n) {
    coupling_effect =
        std::max(coupling_effect, std::abs(uncoupled[n].h - steady[n].h) / std::abs(steady[n].h));
  }
  INFO("slowest decay " << slowest << " s, march " << settings.end_time << " s");
  CHECK(h_error < 1e-5);
  CHECK(alpha_error < 1e-5);
  CHECK(coupling_effect > 1e-2);  // the coupling changes the response
}

TEST_CASE("the mistuned all-wave solve equals a dense blade-space solve", "[forced]") {
  const int b = 5;
  const RotorAeroModel model = rotor_model(b, synthetic_model);
  const auto blades = mistuned(b, 0.08);
  for (bool coupling : {true, false}) {
    for (int order : {1, 3, -2}) {
      const EngineOrderForcing forcing{order, 0.0, 50.0, 0.4};
      for (double f : {90.0, 104.0, 112.0}) {
        const auto x = steady_response(blades, reference_flow(), model, forcing, f, coupling);
        const auto reference =
            blade_space_solve(blades, reference_flow(), model, forcing, f, coupling);
        CHECK(largest_deviation(x, reference, largest_h(reference), largest_alpha(reference)) <
              1e-10);
      }
    }
  }
}

TEST_CASE("the tuned forced response is the blade-space solve of equal blades", "[forced]") {
  const int b = 6;
  const RotorAeroModel model = rotor_model(b, synthetic_model);
  const EngineOrderForcing forcing{4, 0.0, 30.0, 0.5};
  for (double f : {70.0, 106.0}) {
    const auto x = steady_response(tuned_blades(b), reference_flow(), model, forcing, f);
    const auto reference =
        blade_space_solve(tuned_blades(b), reference_flow(), model, forcing, f, true);
    CHECK(largest_deviation(x, reference, largest_h(reference), largest_alpha(reference)) < 1e-10);
  }
}

TEST_CASE("a vanishing mistuning gives the tuned response through the all-wave solve", "[forced]") {
  const int b = 4;
  const RotorAeroModel model = rotor_model(b, synthetic_model);
  const EngineOrderForcing forcing{1, 0.0, 50.0, 0.2};
  const auto tuned = steady_response(tuned_blades(b), reference_flow(), model, forcing, 105.0);
  const auto nearly = steady_response(mistuned(b, 1e-10), reference_flow(), model, forcing, 105.0);
  CHECK(largest_deviation(tuned, nearly, largest_h(tuned), largest_alpha(tuned)) < 1e-8);
}

TEST_CASE("the sweep's peaks do not depend on its spacing and lie at resonance", "[forced]") {
  const int b = 4;
  const RotorAeroModel model = rotor_model(b, synthetic_model);
  const EngineOrderForcing forcing{1, 0.0, 50.0, 0.0};
  ForcedResponseOptions coarse, fine;
  coarse.frequencies_hz = sweep(60.0, 160.0, 41);
  fine.frequencies_hz = sweep(61.0, 159.0, 173);
  const ForcedResponse a =
      forced_response(tuned_blades(b), reference_flow(), model, forcing, coarse);
  const ForcedResponse c = forced_response(tuned_blades(b), reference_flow(), model, forcing, fine);
  REQUIRE(a.peaks.size() == static_cast<std::size_t>(b));
  CHECK_FALSE(a.peaks[0].h.at_sweep_end);
  CHECK(a.peaks[0].h.amplitude == Approx(c.peaks[0].h.amplitude).epsilon(1e-9));
  CHECK(a.peaks[0].h.frequency_hz == Approx(c.peaks[0].h.frequency_hz).epsilon(1e-6));
  // The peak is a maximum of the steady amplitude: no nearby frequency gives more.
  for (double df : {-1e-3, 1e-3, -0.5, 0.5}) {
    const auto x = steady_response(tuned_blades(b), reference_flow(), model, forcing,
                                   a.peaks[0].h.frequency_hz + df);
    CHECK(std::abs(x[0].h) <= a.peaks[0].h.amplitude);
  }
  // The sweep's values are the single-frequency solutions; the peak exceeds every one.
  for (std::size_t i = 0; i < coarse.frequencies_hz.size(); ++i) {
    CHECK(std::abs(a.harmonics[i][2].h) <= a.peaks[2].h.amplitude);
  }
  CHECK(a.solves > 41);
}

TEST_CASE("mistuning magnifies the response against the tuned rotor, which has magnification 1",
          "[forced]") {
  const int b = 5;
  const RotorAeroModel model = rotor_model(b, synthetic_model);
  const EngineOrderForcing forcing{1, 0.0, 50.0, 0.3};
  ForcedResponseOptions options;
  options.frequencies_hz = sweep(80.0, 130.0, 51);
  const ForcedResponse tuned =
      forced_response(tuned_blades(b), reference_flow(), model, forcing, options);
  const AmplitudeMagnification unity = amplitude_magnification(tuned, tuned);
  CHECK(unity.h == 1.0);
  CHECK(unity.alpha == 1.0);
  CHECK_FALSE(tuned.mistuned);
  const ForcedResponse rotor =
      forced_response(mistuned(b, 0.05), reference_flow(), model, forcing, options);
  CHECK(rotor.mistuned);
  const AmplitudeMagnification magnification = amplitude_magnification(rotor, tuned);
  // The largest peak of the mistuned rotor, found independently from the swept values.
  double largest = 0.0;
  for (const auto& at_frequency : rotor.harmonics)
    largest = std::max(largest, largest_h(at_frequency));
  CHECK(magnification.h * tuned.peaks[0].h.amplitude >= largest);
  CHECK(std::isfinite(magnification.alpha));
  CHECK(rotor.peaks[magnification.h_blade].h.amplitude ==
        magnification.h * tuned.peaks[0].h.amplitude);
}

TEST_CASE("inconsistent forced-response input is rejected with a message", "[forced]") {
  const int b = 4;
  const RotorAeroModel model = rotor_model(b, synthetic_model);
  ForcedResponseOptions options;
  options.frequencies_hz = {100.0, 90.0};
  CHECK_THROWS_WITH(
      forced_response(tuned_blades(b), reference_flow(), model, {1, 0.0, 1.0, 0.0}, options),
      "the sweep's frequencies must be positive and ascending");
  options.frequencies_hz = {};
  CHECK_THROWS_WITH(
      forced_response(tuned_blades(b), reference_flow(), model, {1, 0.0, 1.0, 0.0}, options),
      "the sweep has no frequencies");
}
