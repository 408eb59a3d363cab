#include "indicial/indicial.h"

#include <cmath>

namespace indicial {

Complex IndicialFunction::smooth(double s) const {
  Complex value = ramp * s + step;
  for (std::size_t i = 0; i < decay_rate.size(); ++i) {
    value += lag_amplitude[i] * std::exp(-decay_rate[i] * s);
  }
  for (std::size_t j = 0; j < damped_rate.size(); ++j) {
    value += damped_amplitude[j] * std::exp(-damped_rate[j] * s);
  }
  return value;
}

IndicialFunction indicial_function(const RationalFit& fit) {
  const int poles = fit.poles();
  IndicialFunction function;
  function.decay_rate = fit.mu;
  function.lag_amplitude.assign(fit.a.begin() + 1, fit.a.begin() + 1 + poles);
  function.damped_rate = fit.nu;
  function.damped_amplitude.assign(fit.a.end() - fit.damped_terms(), fit.a.end());
  if (fit.form == CoefficientForm::bending) {
    function.step = fit.a[0];
    function.impulse = fit.a[poles + 1];
  } else {
    function.ramp = fit.a[0];
    function.step = fit.a[poles + 1];
    function.impulse = fit.a[poles + 2];
  }
  return function;
}

}  // namespace indicial
