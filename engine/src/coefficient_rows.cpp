#include "coefficient_rows.h"

#include <cmath>

#include "radiated_modes.h"

namespace indicial {
namespace {

bool finite(std::complex<double> value) {
  return std::isfinite(value.real()) && std::isfinite(value.imag());
}

}  // namespace

UnsteadyCoefficients conjugate(const UnsteadyCoefficients& c) {
  return {std::conj(c.lift_h), std::conj(c.lift_alpha), std::conj(c.moment_h),
          std::conj(c.moment_alpha)};
}

CoefficientRow mirrored(const Cascade& cascade, const CoefficientRow& solved) {
  CoefficientRow row = solved;
  row.coefficients = conjugate(solved.coefficients);
  if (solved.gust)
    row.gust = GustCoefficients{std::conj(solved.gust->lift), std::conj(solved.gust->moment)};
  row.acoustic_modes = mirrored_modes(cascade, solved.ibpa, solved.acoustic_modes);
  return row;
}

bool finite(const CoefficientRow& row) {
  const UnsteadyCoefficients& c = row.coefficients;
  bool all =
      finite(c.lift_h) && finite(c.lift_alpha) && finite(c.moment_h) && finite(c.moment_alpha);
  if (row.gust) all = all && finite(row.gust->lift) && finite(row.gust->moment);
  for (const RadiatedMode& mode : row.acoustic_modes) {
    for (const ModePressure& p : {mode.upstream, mode.downstream}) {
      all = all && finite(p.bending) && finite(p.pitch) && finite(p.gust);
    }
  }
  return all;
}

}  // namespace indicial
