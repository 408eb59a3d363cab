// The acoustic modes of a cascade in subsonic flow: the pressure waves the blade row radiates.
//
// In axes along the blade row (Y, through the leading edges) and normal to it (X, downstream),
// the cascade's periodicity makes every field a sum of modes exp(j (k s + gamma X + sigma_r Y))
// with sigma_r = (beta + 2 pi r)/s. The convected wave equation M^2 (j k + d/dx)^2 p = lap p gives
// the dispersion relation (engine units, stream along the chord x):
//   M^2 (w_r + gamma cos xi)^2 = gamma^2 + sigma_r^2,   w_r = k + sigma_r sin xi,
// whose roots are gamma = (M^2 cos xi w_r -+ sqrt(M^2 w_r^2 - B^2 sigma_r^2)) / B^2 with
// B^2 = 1 - M^2 cos^2 xi. Mode r propagates (is cut on) when M^2 w_r^2 > B^2 sigma_r^2, i.e. for
// k >= 0 above the cut-on frequency k_r = B |sigma_r| / M - sigma_r sin xi; below it both roots
// are complex and the mode decays away from the row.
#pragma once

#include <complex>
#include <vector>

#include "indicial/cascade.h"

namespace indicial {

struct AcousticMode {
  int order = 0;                               // r
  double circumferential_wavenumber = 0.0;     // sigma_r = (beta + 2 pi r)/s [1/chord]
  std::complex<double> upstream_wavenumber;    // gamma of the wave upstream of the row
  std::complex<double> downstream_wavenumber;  // gamma of the wave downstream of the row
  bool cut_on = false;                         // both gamma real: the mode propagates
};

// The roots of the dispersion relation of mode `order` at phase angle `ibpa` [rad] and k >= 0;
// the causal choice (k -> k - j 0) decides which root belongs upstream and which downstream.
AcousticMode acoustic_mode(const Cascade& cascade, double ibpa, double reduced_frequency,
                           int order);

// The modes that propagate at phase angle `ibpa` and k >= 0, in order of r.
std::vector<AcousticMode> cut_on_modes(const Cascade& cascade, double ibpa,
                                       double reduced_frequency);

// The cut-on frequency k_r = B |sigma_r| / M - sigma_r sin xi of mode `order` (k >= 0 above it
// propagates); infinite at M = 0.
double cut_on_frequency(const Cascade& cascade, double ibpa, int order);

// The phase angle in (-pi, pi] equivalent to `ibpa`, so that the modes r and -r mirror.
double centred_ibpa(double ibpa);

}  // namespace indicial
