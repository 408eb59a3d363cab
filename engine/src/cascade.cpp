#include "indicial/cascade.h"

#include <cmath>

namespace indicial {

std::vector<double> rotor_ibpas(int blades) {
  std::vector<double> ibpas(blades);
  for (int l = 0; l < blades; ++l) ibpas[l] = 2.0 * kPi * l / blades;
  return ibpas;
}

double wrap_ibpa(double ibpa) {
  double wrapped = std::fmod(ibpa, 2.0 * kPi);
  if (wrapped < 0.0) wrapped += 2.0 * kPi;
  if (wrapped >= 2.0 * kPi) wrapped = 0.0;
  return wrapped;
}

}  // namespace indicial
