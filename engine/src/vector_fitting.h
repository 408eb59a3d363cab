// The poles of a damped-harmonic fit (theory.md (11.13)-(11.15)): vector fitting (Gustavsen and
// Semlyen 1999) of C(p) ~ sum_t c_t p^t + sum_i r_i / (p + nu_i), p = jk, with every decay rate
// nu_i kept admissible after each relocation (decaying, damping ratio at least the floor).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "indicial/rational_fit.h"

namespace indicial::detail {

// One set of decay rates: the real ones (ascending) and the complex ones. For a real function
// the complex ones come in adjacent conjugate pairs, Im nu > 0 first.
struct DecayRates {
  std::vector<double> mu;
  std::vector<Complex> nu;
};

// Per sample 1 / max(|f_n|, kSampleWeightFloor max |f|): least squares in these weights seek the
// error relative to each sample's own magnitude. Unweighted, they would fit the large added-mass
// values at high k and leave the small damping part at the blade frequencies (Im C_Ma near
// k = 0.9) a few percent off, and with it the torsion damping of the rotor.
inline constexpr double kSampleWeightFloor = 0.02;
Eigen::VectorXd sample_weights(const Eigen::VectorXcd& f);

// The decay rates after each of options.relocations relocations of `poles` poles (poles even),
// starting from damped oscillations spread evenly over the sampled band. polynomial_terms is the
// number of terms p^t (2 or 3); real_function asks for C(-k) = conj C(k) (conjugate pairs).
std::vector<DecayRates> relocated_decay_rates(const Eigen::VectorXcd& p,
                                              const Eigen::VectorXcd& values, int polynomial_terms,
                                              int poles, bool real_function,
                                              const RationalFitOptions& options);

}  // namespace indicial::detail
