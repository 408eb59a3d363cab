// An isolated flat plate in subsonic compressible flow by Possio's integral equation, written
// for tests independently of the engine's cascade solver (no acoustic modes, no Galerkin).
//
// Chord units, time dependence exp(j k s), beta = sqrt(1 - M^2). The pressure jump dp (lift
// positive) induces the upwash v(x) = int_0^1 K(x - xi) dp(xi) dxi with Possio's kernel
//   K(x0) = -(j M k/(4 beta)) exp(-j k x0) FP int_{-inf}^{x0} exp(j a u) H1(c |u|)/|u| du,   (P1)
// a = k/beta^2, c = M k/beta^2, H1 the Hankel function of the second kind and FP Hadamard's
// finite part: the pressure of a harmonic doublet (the convected Helmholtz equation's Green's
// function, y-derivative twice) carried into the upwash by the y-momentum equation integrated
// along the stream. Near u = 0, exp(j a u) H1(c|u|)/|u| = (2j/(pi c)) (1/u^2 + j a/u) + O(ln|u|),
// so K = -beta/(2 pi x0) + (j k/(2 pi beta)) ln|x0| + K_r(x0), K_r continuous.
//
// The pressure jump is Birnbaum's series dp = a_0 cot(phi/2) + sum_n a_n sin(n phi),
// x = (1 - cos phi)/2 (leading-edge singularity, Kutta condition), collocated at the upwash
// points theta_i = 2 pi i/(2N + 1): the Cauchy and logarithmic parts by Glauert's integrals, K_r
// by Gauss-Legendre quadrature on either side of the collocation point.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <vector>

#include "indicial/coefficients.h"
#include "quadrature.h"

namespace indicial::testing {

class PossioAerofoil {
 public:
  using Complex = std::complex<double>;

  // 0 < mach < 1, k > 0; `terms` unknowns of the pressure series.
  PossioAerofoil(double mach, double k, int terms)
      : mach_(mach),
        k_(k),
        beta_(std::sqrt(1.0 - mach * mach)),
        a_(k / (1.0 - mach * mach)),
        c_(mach * k / (1.0 - mach * mach)),
        terms_(terms) {
    constant_ = far_upstream() - integral_of_regular(-1.0);  // int_{-1}^0 = -int_0^{-1}
    solve();
  }

  // Lift L = int dp and moment M = int dp (x - x_ea) per unit bending velocity (C_Lh, C_Mh)
  // and per unit pitch (C_La, C_Ma), pitch nose down about x_ea.
  UnsteadyCoefficients coefficients(double elastic_axis) const {
    // Pitch: v = 1 + j k (x - x_ea), a combination of the two solutions.
    const Complex lift_h = lift(bending_);
    const Complex moment_h = first_moment(bending_) - elastic_axis * lift_h;
    const Eigen::VectorXcd pitch = bending_ + kJ * k_ * (slope_ - elastic_axis * bending_);
    const Complex lift_alpha = lift(pitch);
    return {lift_h, lift_alpha, moment_h, first_moment(pitch) - elastic_axis * lift_alpha};
  }

  // The full kernel (P1) at x0 != 0.
  Complex kernel(double x0) const {
    return remainder(x0) - beta_ / (2.0 * kPi * x0) +
           kJ * k_ / (2.0 * kPi * beta_) * std::log(std::abs(x0));
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  static constexpr Complex kJ{0.0, 1.0};

  // The n-point Gauss-Legendre rule on [0, 1] (a generic rule, tested on its own).
  static QuadratureRule unit_rule(int n) { return gauss_legendre(n, 0.0, 1.0); }

  // H1(z) - 2j/(pi z), z > 0 (the series of Y1 for small z avoids the cancellation).
  static Complex hankel_regular(double z) {
    if (z >= 0.5) {
      return Complex(std::cyl_bessel_j(1.0, z), -std::cyl_neumann(1.0, z)) - 2.0 * kJ / (kPi * z);
    }
    // Y1 + 2/(pi z) = (2/pi) ln(z/2) J1 - (1/pi) sum (psi(m+1) + psi(m+2)) (-z^2/4)^m (z/2)
    //                 / (m! (m+1)!)
    const double bessel = std::cyl_bessel_j(1.0, z);
    const double euler = 0.57721566490153286061;
    double psi1 = -euler;       // psi(m + 1)
    double psi2 = 1.0 - euler;  // psi(m + 2)
    double term = 0.5 * z;      // (-z^2/4)^m (z/2) / (m! (m+1)!)
    double series = 0.0;
    for (int m = 0; m < 30; ++m) {
      series += (psi1 + psi2) * term;
      psi1 += 1.0 / (m + 1);
      psi2 += 1.0 / (m + 2);
      term *= -0.25 * z * z / ((m + 1.0) * (m + 2.0));
    }
    const double neumann_regular = 2.0 / kPi * std::log(0.5 * z) * bessel - series / kPi;
    return Complex(bessel, -neumann_regular);
  }

  // (exp(w) - 1 - w)/w^2.
  static Complex second_remainder(Complex w) {
    if (std::abs(w) >= 0.5) return (std::exp(w) - 1.0 - w) / (w * w);
    Complex term = 0.5;
    Complex sum = 0.0;
    for (int n = 2; n < 30; ++n) {
      sum += term;
      term *= w / (n + 1.0);
    }
    return sum;
  }

  // The integrand of (P1), exp(j a u) H1(c|u|)/|u|, u != 0.
  Complex integrand(double u) const {
    const double r = std::abs(u);
    return std::exp(kJ * a_ * u) *
           Complex(std::cyl_bessel_j(1.0, c_ * r), -std::cyl_neumann(1.0, c_ * r)) / r;
  }

  // The integrand minus its singular part (2j/(pi c)) (1/u^2 + j a/u): O(ln|u|).
  Complex regular_integrand(double u) const {
    const double r = std::abs(u);
    const Complex w = kJ * a_ * u;
    return 2.0 * kJ / (kPi * c_) * (-a_ * a_) * second_remainder(w) +
           std::exp(w) * hankel_regular(c_ * r) / r;
  }

  // int_0^x of the regular integrand (u = x t^2 clusters the nodes at the logarithm).
  Complex integral_of_regular(double x) const {
    static const QuadratureRule rule = unit_rule(32);
    Complex sum = 0.0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double t = rule.nodes[i];
      sum += rule.weights[i] * 2.0 * t * regular_integrand(x * t * t);
    }
    return x * sum;
  }

  // int_{-inf}^{-1} of the integrand, i.e. int_1^inf exp(-j a v) H1(c v)/v dv: Gauss panels to
  // c v = 40, beyond by Hankel's expansion, each term integrated on the ray v = V - j t.
  Complex far_upstream() const {
    static const QuadratureRule rule = unit_rule(16);
    const double omega = a_ + c_;
    const double end = std::max(1.0, 40.0 / c_);
    Complex sum = 0.0;
    for (double v = 1.0; v < end;) {
      const double width = std::min({v, kPi / omega, end - v});
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        sum += width * rule.weights[i] * integrand(-(v + width * rule.nodes[i]));
      }
      v += width;
    }
    // H1(z) ~ sqrt(2/(pi z)) exp(-j (z - 3 pi/4)) sum_m (-j)^m a_m / z^m.
    const double hankel_terms[] = {1.0, 3.0 / 8.0, -15.0 / 128.0, 105.0 / 1024.0};
    const Complex phase = std::sqrt(2.0 / (kPi * c_)) * std::exp(kJ * 0.75 * kPi);
    // int_end^inf exp(-j omega v) v^(-3/2 - m) dv = -j exp(-j omega end)
    //   int_0^inf exp(-omega t) (end - j t)^(-3/2 - m) dt, t = tau/omega on [0, 60].
    Complex tail = 0.0;
    for (int panel = 0; panel < 6; ++panel) {
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double tau = 10.0 * (panel + rule.nodes[i]);
        const Complex v = end - kJ * tau / omega;
        Complex expansion = 0.0;
        Complex power = 1.0;
        for (int m = 0; m < 4; ++m) {
          expansion += power * hankel_terms[m];
          power *= -kJ / (c_ * v);
        }
        tail += 10.0 * rule.weights[i] * std::exp(-tau) / omega * std::pow(v, -1.5) * expansion;
      }
    }
    return sum + phase * (-kJ) * std::exp(-kJ * omega * end) * tail;
  }

  // K_r(x0) = K + beta/(2 pi x0) - (j k/(2 pi beta)) ln|x0|, from (P1) with
  // FP int_{-1}^{x0} (1/u^2 + j a/u) du = -1/x0 - 1 + j a ln|x0|.
  Complex remainder(double x0) const {
    const Complex shift = std::exp(-kJ * k_ * x0);
    // (exp(-j k x0) - 1)/x0 without cancellation.
    const Complex difference_quotient =
        -2.0 * kJ * std::sin(0.5 * k_ * x0) * std::exp(-0.5 * kJ * k_ * x0) / x0;
    const Complex regular =
        -kJ * mach_ * k_ / (4.0 * beta_) * shift * (constant_ + integral_of_regular(x0));
    return regular +
           beta_ / (2.0 * kPi) *
               (-difference_quotient - shift + (shift - 1.0) * kJ * a_ * std::log(std::abs(x0)));
  }

  // int_0^pi ln|x - xi| cos(m phi) dphi at x = (1 - cos theta)/2 (Glauert).
  static double log_integral(int m, double theta) {
    if (m == 0) return -2.0 * kPi * std::log(2.0);
    return -kPi / m * std::cos(m * theta);
  }

  // The collocation matrix and the pressure series of bending (v = 1) and of pitch about the
  // leading edge's j k x part (v = x).
  void solve() {
    static const QuadratureRule rule = unit_rule(40);
    const int n = terms_;
    Eigen::MatrixXcd system(n, n);
    Eigen::MatrixXcd upwash(n, 2);
    for (int i = 0; i < n; ++i) {
      const double theta = 2.0 * kPi * (i + 1) / (2.0 * n + 1.0);
      const double x = 0.5 * (1.0 - std::cos(theta));
      upwash(i, 0) = 1.0;
      upwash(i, 1) = x;
      const Complex log_factor = kJ * k_ / (2.0 * kPi * beta_);
      // Cauchy: -(beta/2 pi) int psi_n sin(phi)/(cos phi - cos theta) dphi.
      system(i, 0) =
          -0.5 * beta_ + log_factor * 0.5 * (log_integral(0, theta) + log_integral(1, theta));
      for (int m = 1; m < n; ++m) {
        system(i, m) =
            0.5 * beta_ * std::cos(m * theta) +
            log_factor * 0.25 * (log_integral(m - 1, theta) - log_integral(m + 1, theta));
      }
      // K_r on [0, theta] and [theta, pi], phi = theta -+ width s^2.
      for (double side : {-1.0, 1.0}) {
        const double width = side < 0.0 ? theta : kPi - theta;
        for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
          const double s = rule.nodes[q];
          const double phi = theta + side * width * s * s;
          const double weight = rule.weights[q] * 2.0 * width * s;
          const Complex kr = remainder(x - 0.5 * (1.0 - std::cos(phi)));
          const double jacobian = 0.5 * std::sin(phi);  // dxi/dphi
          system(i, 0) += weight * kr * (1.0 + std::cos(phi)) * 0.5;
          for (int m = 1; m < n; ++m) {
            system(i, m) += weight * kr * std::sin(m * phi) * jacobian;
          }
        }
      }
    }
    const Eigen::MatrixXcd series = Eigen::PartialPivLU<Eigen::MatrixXcd>(system).solve(upwash);
    bending_ = series.col(0);
    slope_ = series.col(1);
  }

  // int_0^1 dp dx = (pi/2) a_0 + (pi/4) a_1.
  static Complex lift(const Eigen::VectorXcd& a) {
    return 0.5 * kPi * a(0) + (a.size() > 1 ? 0.25 * kPi * a(1) : Complex(0.0));
  }
  // int_0^1 dp x dx = (pi/8) (a_0 + a_1) - (pi/16) a_2.
  static Complex first_moment(const Eigen::VectorXcd& a) {
    Complex sum = kPi / 8.0 * a(0);
    if (a.size() > 1) sum += kPi / 8.0 * a(1);
    if (a.size() > 2) sum -= kPi / 16.0 * a(2);
    return sum;
  }

  double mach_, k_, beta_, a_, c_;
  int terms_;
  Complex constant_;  // int_{-inf}^{-1} integrand + int_{-1}^0 regular integrand
  Eigen::VectorXcd bending_, slope_;
};

}  // namespace indicial::testing
