#include "indicial/acoustic_modes.h"

#include <cmath>
#include <limits>

namespace indicial {
namespace {

using Complex = std::complex<double>;
const Complex kI(0.0, 1.0);

double circumferential_wavenumber(const Cascade& cascade, double ibpa, int order) {
  return (centred_ibpa(ibpa) + 2.0 * kPi * order) / cascade.pitch_chord_ratio;
}

}  // namespace

double centred_ibpa(double ibpa) {
  const double wrapped = wrap_ibpa(ibpa);
  return wrapped > kPi ? wrapped - 2.0 * kPi : wrapped;
}

AcousticMode acoustic_mode(const Cascade& cascade, double ibpa, double reduced_frequency,
                           int order) {
  const double mach = cascade.mach;
  const double c = std::cos(cascade.stagger);
  const double sigma = circumferential_wavenumber(cascade, ibpa, order);
  const double w = reduced_frequency + sigma * std::sin(cascade.stagger);
  const double b2 = 1.0 - mach * mach * c * c;
  // gamma = (M^2 c w -+ j lambda)/B^2, lambda^2 = B^2 sigma^2 - M^2 w^2; when lambda^2 < 0 the
  // causal root lambda = j sign(w) sqrt(M^2 w^2 - B^2 sigma^2) (k -> k - j 0).
  const double discriminant = b2 * sigma * sigma - mach * mach * w * w;
  const Complex lambda = discriminant >= 0.0 ? Complex(std::sqrt(discriminant))
                                             : kI * std::copysign(std::sqrt(-discriminant), w);
  AcousticMode mode;
  mode.order = order;
  mode.circumferential_wavenumber = sigma;
  mode.downstream_wavenumber = (mach * mach * c * w + kI * lambda) / b2;
  mode.upstream_wavenumber = (mach * mach * c * w - kI * lambda) / b2;
  mode.cut_on = discriminant < 0.0;
  return mode;
}

std::vector<AcousticMode> cut_on_modes(const Cascade& cascade, double ibpa,
                                       double reduced_frequency) {
  std::vector<AcousticMode> modes;
  if (cascade.mach <= 0.0) return modes;
  // M |w| > B |sigma| needs |sigma| (B - M |sin xi|) < M k: a finite band of r.
  const double s = cascade.pitch_chord_ratio;
  const double b = std::sqrt(1.0 - std::pow(cascade.mach * std::cos(cascade.stagger), 2));
  const double reach = cascade.mach * std::abs(reduced_frequency) /
                       (b - cascade.mach * std::abs(std::sin(cascade.stagger)));
  const int last = static_cast<int>(std::ceil(reach * s / (2.0 * kPi))) + 1;
  for (int r = -last; r <= last; ++r) {
    const AcousticMode mode = acoustic_mode(cascade, ibpa, reduced_frequency, r);
    if (mode.cut_on) modes.push_back(mode);
  }
  return modes;
}

double cut_on_frequency(const Cascade& cascade, double ibpa, int order) {
  if (cascade.mach <= 0.0) return std::numeric_limits<double>::infinity();
  const double sigma = circumferential_wavenumber(cascade, ibpa, order);
  const double b = std::sqrt(1.0 - std::pow(cascade.mach * std::cos(cascade.stagger), 2));
  return b * std::abs(sigma) / cascade.mach - sigma * std::sin(cascade.stagger);
}

}  // namespace indicial
