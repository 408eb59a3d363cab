// The upwash kernel of a cascade of flat plates in subsonic flow: the normal velocity K(x0) that
// a unit pressure jump at chord position xi on every blade (phases exp(j m beta)) induces on the
// reference blade at x = xi + x0, time dependence exp(j k s).
//
// Solving the linearised Euler equations mode by mode (sigma_r = (beta + 2 pi r)/s, see
// acoustic_modes.h) and closing the axial Fourier integral by residues gives
//   K(x0) = -(j/s) sum_r T_r(x0),
//   T_r = x0 > 0: A_d exp(j a_d x0) + c k^2 exp(-j k x0) / (j (sigma^2 + 2 k sigma sin xi + k^2)),
//         x0 < 0: A_u exp(j a_u x0),
// with a = gamma cos xi + sigma sin xi the chordwise wavenumber of the downstream (d) and
// upstream (u) acoustic root, A = (sigma cos xi - gamma sin xi)^2 / (2 lambda (k + a)), and the
// second term the convected wake. The kernel is split as
//   K = K_steady + (j k/(2 pi b)) ln|x0| + (C_2/(2 pi)) x0 ln|x0| + remainder,
// b = sqrt(1 - M^2), C_2 = k^2 (b + M^2/b - M^2/(2 b^3)): K_steady, the k = 0 kernel, is the
// incompressible cascade kernel of the Prandtl-Glauert equivalent cascade (y stretched by b)
// times b; the logarithms are the local singularities of the unsteady part (from the large-
// wavenumber expansion of its symbol); the remainder is continuous with a continuous slope.
// The remainder sums the acoustic terms at k minus those at k = 0 directly over the modes with
// |sigma_r| <= (R + 1/2) 2 pi/s and the tails beyond by the midpoint Euler-Maclaurin formula with
// the integral on a logarithmic grid; the wake sums in closed form (cot of complex arguments).
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <span>
#include <vector>

#include "cascade_kernel.h"
#include "indicial/cascade.h"

namespace indicial {

class CompressibleKernel {
 public:
  using Complex = std::complex<double>;

  // `closest` is the smallest |x0| the remainder will be asked for (sizes the tails).
  // Throws InputError naming "reduced_frequencies" when k is a cut-on frequency.
  CompressibleKernel(const Cascade& cascade, double ibpa, double reduced_frequency, double closest);

  // K_steady(x0) - b/(-2 pi x0): the steady kernel without the Cauchy pole (smooth).
  Complex steady_others(double x0) const;
  // The remainder of the split above at x0 != 0.
  Complex remainder(double x0) const;
  // remainder(x_a - xi_b) for all pairs; the modes and tail nodes of moderate decay rate are
  // summed as one matrix product of exp(j a x_a) and exp(-j a xi_b) (no exponential per pair).
  Eigen::MatrixXcd remainder_matrix(const std::vector<double>& field,
                                    const std::vector<double>& source) const;
  // The sum -(j/s) sum_r T_r(x0) over the modes and tails (tests compare it with the split).
  Complex acoustic_sum(double x0, bool unsteady_minus_steady) const;

  double compressibility() const { return b_; }         // b = sqrt(1 - M^2)
  Complex log_coefficient() const { return log_; }      // j k / (2 pi b)
  Complex x_log_coefficient() const { return x_log_; }  // C_2 / (2 pi)
  // Terms summed, tail nodes included.
  int modes() const {
    return static_cast<int>(direct_.size() + tails_[0].size() + tails_[1].size());
  }

 private:
  // One wavenumber sigma of the sums: the acoustic roots at k and at k = 0 and its weight.
  struct Node {
    double weight;
    Complex down_wavenumber, down_amplitude, up_wavenumber, up_amplitude;  // at k
    Complex steady_down_wavenumber, steady_down_amplitude;                 // at k = 0
    Complex steady_up_wavenumber, steady_up_amplitude;
  };
  struct Roots {
    Complex down_wavenumber, down_amplitude, up_wavenumber, up_amplitude;
  };
  Roots roots(double sigma, double k) const;
  // The wake minus the two logarithms at x0.
  Complex local_terms(double x0) const;
  Node node(double sigma, double k, double weight) const;
  void add_tail(double start, double direction, double k, double closest, std::vector<Node>& tail);
  // The weighted sum of the terms of `nodes` at x0; `ordered` nodes decay ever faster, so the
  // sum stops at the first negligible one.
  Complex sum(std::span<const Node> nodes, double x0, bool unsteady_minus_steady,
              bool ordered) const;

  double mach_, cos_, sin_, pitch_, b_, b2_axial_;
  double k_;
  double ibpa_;                 // centred, (-pi, pi]
  CascadeKernel steady_;        // of the Prandtl-Glauert equivalent cascade
  std::vector<Node> direct_;    // the modes near the cut-on band and the Euler-Maclaurin slopes
  std::vector<Node> tails_[2];  // beyond them, sigma > 0 and sigma < 0, by growing |sigma|
  Complex wake_;  // -(j/s) sum_r of the wake terms: K_wake = wake_ exp(-j k x0) for x0 > 0
  Complex log_, x_log_;
};

}  // namespace indicial
