#include "lag_layout.h"

#include <algorithm>

namespace indicial::detail {

LagLayout lag_layout(const AeroStateSpace& aero) {
  const int nl = aero.ibpa_count;
  LagLayout layout;
  layout.ibpa_count = nl;
  std::vector<double> decay, frequency;
  std::vector<Complex> gain;
  for (int force = 0; force < 2; ++force) {
    for (int dof = 0; dof < 2; ++dof) {
      std::vector<std::vector<const LagChannel*>> per_ibpa(nl);
      int poles = 0;
      for (const LagChannel& channel : aero.channels) {
        if (channel.force != force || channel.dof != dof) continue;
        per_ibpa[channel.ibpa].push_back(&channel);
        poles = std::max(poles, static_cast<int>(per_ibpa[channel.ibpa].size()));
      }
      if (poles == 0) continue;
      layout.kinds.push_back({force, dof, static_cast<int>(decay.size()), poles});
      for (int p = 0; p < poles; ++p) {
        for (int l = 0; l < nl; ++l) {
          const bool present = p < static_cast<int>(per_ibpa[l].size());
          decay.push_back(present ? per_ibpa[l][p]->decay_rate.real() : 1.0);
          frequency.push_back(present ? per_ibpa[l][p]->decay_rate.imag() : 0.0);
          gain.push_back(present ? per_ibpa[l][p]->gain : Complex(0.0));
        }
      }
    }
  }
  layout.decay_rate = Eigen::Map<const Eigen::ArrayXd>(decay.data(), decay.size());
  layout.frequency = Eigen::Map<const Eigen::ArrayXd>(frequency.data(), frequency.size());
  layout.gain = Eigen::Map<const Eigen::ArrayXcd>(gain.data(), gain.size());
  return layout;
}

}  // namespace indicial::detail
