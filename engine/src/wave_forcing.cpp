#include "wave_forcing.h"

#include <cmath>

#include "indicial/cascade.h"

namespace indicial::detail {

WaveForcing::WaveForcing(const std::optional<EngineOrderForcing>& forcing,
                         const FlowConditions& flow, int blades)
    : nl_(blades / 2 + 1) {
  if (!forcing) return;
  const int b = blades;
  const int wave = ((-forcing->engine_order) % b + b) % b;
  const int mirror = (b - wave) % b;
  sign_ = wave == mirror ? 0 : (wave < nl_ ? 1 : -1);
  ibpa_ = wave < nl_ ? wave : mirror;
  const EngineUnits units(flow);
  frequency_ = units.reduced_frequency(forcing->frequency_hz);
  const double share = sign_ == 0 ? 1.0 : 0.5;
  amplitude_[0] = share * forcing->lift_amplitude / units.lift;
  amplitude_[1] = share * forcing->moment_amplitude / units.moment;
}

void WaveForcing::add(double s, Complex* residual) const {
  if (ibpa_ < 0) return;
  const double phase = frequency_ * s;
  const Complex wave = sign_ == 0 ? Complex(std::cos(phase), 0.0) : std::polar(1.0, sign_ * phase);
  residual[ibpa_] += amplitude_[0] * wave;
  residual[nl_ + ibpa_] += amplitude_[1] * wave;
}

}  // namespace indicial::detail
