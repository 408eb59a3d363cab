#include "phi_functions.h"

#include <cmath>

namespace indicial::detail {
namespace {

// 1 - exp(-x) without cancellation for real x.
double one_minus_exp(double x) { return -std::expm1(-x); }
std::complex<double> one_minus_exp(std::complex<double> x) { return 1.0 - std::exp(-x); }

template <typename Scalar>
std::array<Scalar, 5> phi_series(Scalar x) {
  std::array<Scalar, 5> phi{};
  phi[0] = std::exp(-x);
  if (std::abs(x) < 1.0) {
    // phi_k(-x) = sum_j (-x)^j / (j + k)!: 20 terms leave less than 1/20! for x < 1.
    for (int k = 1; k < 5; ++k) {
      double factorial = 1.0;
      for (int i = 2; i <= k; ++i) factorial *= i;
      Scalar term = 1.0 / factorial, sum = 0.0;
      for (int j = 0; j < 20; ++j) {
        sum += term;
        term *= -x / static_cast<double>(j + k + 1);
      }
      phi[k] = sum;
    }
    return phi;
  }
  // The recursion loses at most k! / |x|^k <= 24 times round-off for |x| >= 1.
  phi[1] = one_minus_exp(x) / x;
  double factorial = 1.0;
  for (int k = 1; k < 4; ++k) {
    phi[k + 1] = (1.0 / factorial - phi[k]) / x;
    factorial *= k + 1;
  }
  return phi;
}

}  // namespace

std::array<double, 5> phi_functions(double x) { return phi_series(x); }

std::array<std::complex<double>, 5> phi_functions(std::complex<double> x) { return phi_series(x); }

}  // namespace indicial::detail
