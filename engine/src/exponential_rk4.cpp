#include "exponential_rk4.h"

#include "phi_functions.h"

namespace indicial::detail {

namespace {

// The weights of lag state i from the phi functions of the full and the half step.
template <typename Phi>
void set_weights(const Phi& full, const Phi& half, double tau, Eigen::Index i,
                 ExponentialRk4Weights& w) {
  w.e[i] = full[0];
  w.e2[i] = half[0];
  w.q[i] = 0.5 * tau * half[1];
  w.f1[i] = tau * (full[1] - 3.0 * full[2] + 4.0 * full[3]);
  w.f2[i] = tau * (full[2] - 2.0 * full[3]);
  w.f3[i] = tau * (4.0 * full[3] - full[2]);
}

}  // namespace

ExponentialRk4Weights exponential_rk4_weights(const Eigen::ArrayXcd& decay_rate, double tau) {
  const Eigen::Index size = decay_rate.size();
  ExponentialRk4Weights w;
  for (auto* v : {&w.e, &w.e2, &w.q, &w.f1, &w.f2, &w.f3}) v->resize(size);
  for (Eigen::Index i = 0; i < size; ++i) {
    const std::complex<double> rate = decay_rate[i];
    if (rate.imag() == 0.0) {
      set_weights(phi_functions(rate.real() * tau), phi_functions(0.5 * rate.real() * tau), tau, i,
                  w);
    } else {
      set_weights(phi_functions(rate * tau), phi_functions(0.5 * rate * tau), tau, i, w);
    }
  }
  return w;
}

}  // namespace indicial::detail
