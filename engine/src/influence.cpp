#include "indicial/influence.h"

#include <cmath>

#include "indicial/cascade.h"

namespace indicial {

InfluenceFunction::InfluenceFunction(const RotorAeroModel& model, Coefficient coefficient) {
  validate(model);
  for (const IbpaModel& ibpa : model.ibpas) {
    indicial_.push_back(indicial_function(fit_of(ibpa, coefficient)));
  }
}

Complex InfluenceFunction::phase(int l, int separation) const {
  const int b = blades();
  const int wrapped = ((separation % b) + b) % b;
  const double angle = 2.0 * kPi * static_cast<double>((static_cast<long>(l) * wrapped) % b) / b;
  return std::polar(1.0 / b, angle);
}

Complex InfluenceFunction::smooth(double s, int separation) const {
  Complex sum = 0.0;
  for (int l = 0; l < blades(); ++l) sum += indicial_[l].smooth(s) * phase(l, separation);
  return sum;
}

Complex InfluenceFunction::superpose(Complex IndicialFunction::*part, int separation) const {
  Complex sum = 0.0;
  for (int l = 0; l < blades(); ++l) sum += indicial_[l].*part * phase(l, separation);
  return sum;
}

Complex InfluenceFunction::impulse(int separation) const {
  return superpose(&IndicialFunction::impulse, separation);
}

Complex InfluenceFunction::step(int separation) const {
  return superpose(&IndicialFunction::step, separation);
}

Complex InfluenceFunction::ramp(int separation) const {
  return superpose(&IndicialFunction::ramp, separation);
}

}  // namespace indicial
