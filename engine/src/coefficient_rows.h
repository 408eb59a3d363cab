// What every coefficient table does with its rows: the symmetry that gives negative k, and the
// check that a row is finite.
#pragma once

#include "indicial/cascade.h"
#include "indicial/coefficients.h"

namespace indicial {

// C(k, beta) = conj(C(-k, -beta)) for every quantity of a row.
UnsteadyCoefficients conjugate(const UnsteadyCoefficients& c);

// The row at (-k, ibpa) from the row solved at (k, -ibpa), labelled (-k, ibpa) already.
CoefficientRow mirrored(const Cascade& cascade, const CoefficientRow& solved);

// Every coefficient of the row, the gust's and the modes' amplitudes included, is finite.
bool finite(const CoefficientRow& row);

}  // namespace indicial
