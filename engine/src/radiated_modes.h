// The acoustic modes a cascade radiates: the far-field pressure of each cut-on mode, from the
// pressure jump's Fourier transform at the mode's chordwise wavenumber (the residue of the mode
// sum of compressible_kernel.h at the acoustic root):
//   P_r = j n D(a) / (2 s lambda_r),   D(a) = int_0^1 dp(x) exp(-j a x) dx,
// for each root gamma of mode r, a = gamma cos xi + sigma_r sin xi (along the chord) and
// n = sigma_r cos xi - gamma sin xi (normal to it), lambda_r = B^2 (gamma_d - gamma_u) / (2 j).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "indicial/cascade.h"
#include "indicial/coefficients.h"

namespace indicial {

// F_n(a) = int_0^pi B_n(phi) exp(-j a x(phi)) d phi, x = (1 - cos phi)/2, of the Glauert basis
// B_0 = 1 + cos phi, B_n = sin(n phi) sin(phi), n < terms, at real a (Bessel functions), so
// that D(a) = F(a) . a_n for dp dx = sum_n a_n B_n(phi) d phi.
Eigen::RowVectorXcd glauert_fourier_transform(int terms, double wavenumber);

// The modes cut on at phase angle `ibpa` and k >= 0 with the pressure of the three solutions
// whose Glauert coefficients are the columns of `pressure_jumps` (bending, pitch, gust).
std::vector<RadiatedMode> radiated_modes(const Cascade& cascade, double ibpa,
                                         double reduced_frequency,
                                         const Eigen::MatrixXcd& pressure_jumps);

// The modes of the row at (-k, beta) from those at (k, -beta): the fields are complex
// conjugates, so sigma and gamma change sign and the amplitudes are conjugated.
std::vector<RadiatedMode> mirrored_modes(const Cascade& cascade, double ibpa,
                                         const std::vector<RadiatedMode>& modes);

}  // namespace indicial
