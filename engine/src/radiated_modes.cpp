#include "radiated_modes.h"

#include <cmath>

#include "indicial/acoustic_modes.h"

namespace indicial {
namespace {

using Complex = std::complex<double>;
const Complex kI(0.0, 1.0);

// int_0^pi cos(m phi) exp(j z cos phi) d phi = pi j^m J_m(z), J_m(-z) = (-1)^m J_m(z).
Complex cosine_moment(int m, double z) {
  const double bessel = std::cyl_bessel_j(static_cast<double>(m), std::abs(z));
  const double sign = (z < 0.0 && m % 2 == 1) ? -1.0 : 1.0;
  return kPi * std::pow(kI, m) * (sign * bessel);
}

ModePressure pressure(const Eigen::RowVectorXcd& transform, const Eigen::MatrixXcd& jumps,
                      Complex factor) {
  const Eigen::RowVectorXcd d = factor * transform * jumps;
  return {d(0), d(1), d(2)};
}

}  // namespace

Eigen::RowVectorXcd glauert_fourier_transform(int terms, double wavenumber) {
  // exp(-j a x) = exp(-j a/2) exp(j (a/2) cos phi); B_n = (cos((n-1) phi) - cos((n+1) phi))/2.
  const double z = 0.5 * wavenumber;
  std::vector<Complex> moments(terms + 1);
  for (int m = 0; m <= terms; ++m) moments[m] = cosine_moment(m, z);
  const Complex shift = std::exp(-kI * z);
  Eigen::RowVectorXcd transform(terms);
  transform(0) = shift * (moments[0] + moments[1]);
  for (int n = 1; n < terms; ++n) transform(n) = shift * 0.5 * (moments[n - 1] - moments[n + 1]);
  return transform;
}

std::vector<RadiatedMode> radiated_modes(const Cascade& cascade, double ibpa,
                                         double reduced_frequency,
                                         const Eigen::MatrixXcd& pressure_jumps) {
  const double c = std::cos(cascade.stagger);
  const double s = std::sin(cascade.stagger);
  const double b2 = 1.0 - std::pow(cascade.mach * c, 2);
  const int terms = static_cast<int>(pressure_jumps.rows());
  std::vector<RadiatedMode> radiated;
  for (const AcousticMode& mode : cut_on_modes(cascade, ibpa, reduced_frequency)) {
    const double sigma = mode.circumferential_wavenumber;
    const Complex lambda =
        b2 * (mode.downstream_wavenumber - mode.upstream_wavenumber) / (2.0 * kI);
    auto wave = [&](double gamma) {
      const double along = gamma * c + sigma * s;
      const double normal = sigma * c - gamma * s;
      return pressure(glauert_fourier_transform(terms, along), pressure_jumps,
                      kI * normal / (2.0 * cascade.pitch_chord_ratio * lambda));
    };
    RadiatedMode out;
    out.order = mode.order;
    out.circumferential_wavenumber = sigma;
    out.upstream_wavenumber = mode.upstream_wavenumber.real();
    out.downstream_wavenumber = mode.downstream_wavenumber.real();
    out.upstream = wave(out.upstream_wavenumber);
    out.downstream = wave(out.downstream_wavenumber);
    radiated.push_back(out);
  }
  return radiated;
}

std::vector<RadiatedMode> mirrored_modes(const Cascade& cascade, double ibpa,
                                         const std::vector<RadiatedMode>& modes) {
  auto conjugate = [](const ModePressure& p) {
    return ModePressure{std::conj(p.bending), std::conj(p.pitch), std::conj(p.gust)};
  };
  std::vector<RadiatedMode> mirrored;
  for (auto it = modes.rbegin(); it != modes.rend(); ++it) {  // in order of r again
    const RadiatedMode& mode = *it;
    RadiatedMode out = mode;
    out.circumferential_wavenumber = -mode.circumferential_wavenumber;
    const double turns =
        (out.circumferential_wavenumber * cascade.pitch_chord_ratio - centred_ibpa(ibpa)) /
        (2.0 * kPi);
    out.order = static_cast<int>(std::lround(turns));
    out.upstream_wavenumber = -mode.upstream_wavenumber;
    out.downstream_wavenumber = -mode.downstream_wavenumber;
    out.upstream = conjugate(mode.upstream);
    out.downstream = conjugate(mode.downstream);
    mirrored.push_back(out);
  }
  return mirrored;
}

}  // namespace indicial
