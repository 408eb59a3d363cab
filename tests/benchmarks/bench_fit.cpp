// Times rational fits of Theodorsen-like coefficients: 16 and 256 two-pole fits (4
// coefficients x 4 and x 64 phase angles) and one 4-pole auto fit. Prints figures only.
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <ctime>
#include <tuple>
#include <utility>
#include <vector>

#include "indicial/rational_fit.h"

namespace {

using indicial::CoefficientForm;
using indicial::Complex;

constexpr double kPi = 3.14159265358979323846;
const Complex kJ(0.0, 1.0);

// Theodorsen's function of the half-chord reduced frequency (Hankel functions, second kind).
Complex theodorsen(double kb) {
  if (kb == 0.0) return 1.0;
  if (kb < 0.0) return std::conj(theodorsen(-kb));
  const Complex h0(std::cyl_bessel_j(0.0, kb), -std::cyl_neumann(0.0, kb));
  const Complex h1(std::cyl_bessel_j(1.0, kb), -std::cyl_neumann(1.0, kb));
  return h1 / (h1 + kJ * h0);
}

// A cascade-like coefficient: Theodorsen's lift with a phase-angle dependent scale, wake
// delay and (for pitching) the quasi-steady and added-mass terms of a pitching plate. At
// beta = 0 and pi it keeps C(-k) = conj(C(k)).
Complex coefficient(int which, double beta, double k) {
  const double kb = k / 2.0;
  const Complex lift = theodorsen(kb) * (1.0 + 0.3 * std::cos(beta) + 0.2 * kJ * std::sin(beta)) *
                       std::exp(-0.05 * kJ * k * std::sin(beta));
  const Complex p = kJ * k;
  switch (which) {
    case 0:
      return -kPi * lift - kPi * p / 4.0;  // C_Lh
    case 1:
      return -kPi * lift * (1.0 + p / 2.0) - kPi * p / 4.0;  // C_La
    case 2:
      return -0.25 * kPi * lift + 0.1 * p;  // C_Mh
    default:
      return -0.25 * kPi * lift * (1.0 + p / 2.0) - kPi * p * p / 128.0;  // C_Ma
  }
}

struct Figures {
  double seconds = 0.0;      // wall clock
  double cpu_seconds = 0.0;  // processor time of this program
  double worst_error = 0.0;
};

// Wall-clock and processor time of `work`.
template <typename Work>
std::pair<double, double> timed(Work work) {
  const auto wall = std::chrono::steady_clock::now();
  const std::clock_t cpu = std::clock();
  work();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(),
          static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC};
}

Figures fit_rotor(int phase_angles, const indicial::RationalFitOptions& base) {
  std::vector<double> k(101);
  for (int n = 0; n < 101; ++n) k[n] = -10.0 + 0.2 * n;
  std::vector<std::vector<Complex>> samples;
  std::vector<indicial::RationalFitOptions> options;
  std::vector<CoefficientForm> forms;
  for (int l = 0; l < phase_angles; ++l) {
    const double beta = 2.0 * kPi * l / phase_angles;
    for (int which = 0; which < 4; ++which) {
      std::vector<Complex> values(k.size());
      for (std::size_t n = 0; n < k.size(); ++n) values[n] = coefficient(which, beta, k[n]);
      samples.push_back(values);
      options.push_back(base);
      options.back().real_coefficients = (l == 0 || 2 * l == phase_angles);
      forms.push_back(which % 2 == 0 ? CoefficientForm::bending : CoefficientForm::pitching);
    }
  }
  Figures figures;
  std::tie(figures.seconds, figures.cpu_seconds) = timed([&] {
    for (std::size_t f = 0; f < samples.size(); ++f) {
      const auto fit = indicial::fit_rational(forms[f], k, samples[f], options[f]);
      figures.worst_error = std::max(figures.worst_error, fit.max_error);
    }
  });
  return figures;
}

}  // namespace

int main() {
  indicial::RationalFitOptions two_poles;
  two_poles.poles = 2;
  indicial::RationalFitOptions three_poles = two_poles;
  three_poles.poles = 3;
  for (const auto& options : {two_poles, three_poles}) {
    for (int phase_angles : {4, 64}) {
      const Figures figures = fit_rotor(phase_angles, options);
      std::printf(
          "%3d fits, %d poles: %8.2f ms wall, %8.2f ms cpu, %6.3f ms cpu per fit, "
          "worst max error %.2e\n",
          4 * phase_angles, options.poles, 1e3 * figures.seconds, 1e3 * figures.cpu_seconds,
          1e3 * figures.cpu_seconds / (4 * phase_angles), figures.worst_error);
    }
  }

  std::vector<double> k(101);
  std::vector<Complex> values(101);
  for (int n = 0; n < 101; ++n) {
    k[n] = -10.0 + 0.2 * n;
    values[n] = coefficient(0, 0.0, k[n]);
  }
  indicial::RationalFitOptions automatic;
  automatic.poles = 0;
  automatic.tolerance = 1e-9;  // out of reach: every pole count up to 4 is tried
  automatic.real_coefficients = true;
  indicial::RationalFit fit;
  const auto [seconds, cpu_seconds] =
      timed([&] { fit = indicial::fit_rational(CoefficientForm::bending, k, values, automatic); });
  std::printf(
      "auto fit (1..4 poles): %.2f ms wall, %.2f ms cpu, %d poles, max error %.2e, "
      "condition %.2e\n",
      1e3 * seconds, 1e3 * cpu_seconds, fit.poles(), fit.max_error, fit.condition_number);
  return 0;
}
