// Rational fits of a cascade's coefficients at a set of interblade phase angles (SPEC section 4):
// the four coefficients sampled on [-k_max, k_max] (negative k from the symmetry), fitted at
// beta in [0, pi], and conjugated for 2 pi - beta so that pairs are exact conjugates with equal
// decay rates; at beta = 0 and pi the a's are real.
#pragma once

#include <vector>

#include "indicial/aero_model.h"
#include "indicial/cascade.h"
#include "indicial/rational_fit.h"

namespace indicial {

struct CascadeFitSettings {
  RationalFitOptions options;  // poles (0 = the fewest meeting tolerance) and tolerance
  double k_max = 10.0;         // samples on [-k_max, k_max]
  int samples = 101;           // evenly spaced
  int terms = 0;               // Galerkin terms of the coefficient solver; 0 = default
};

// The fits at each of `ibpas` [rad], in that order.
std::vector<IbpaModel> fit_cascade(const Cascade& cascade, const std::vector<double>& ibpas,
                                   const CascadeFitSettings& settings);

// The rotor model of a B-bladed rotor (ibpas 2 pi l / B).
RotorAeroModel fit_rotor(const Cascade& cascade, int blades, const CascadeFitSettings& settings);

}  // namespace indicial
