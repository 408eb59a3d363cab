// Where the lag states of a rotor model sit in the marcher's flat lag arrays: kind after kind
// (force, dof), pole after pole, the phase angle fastest, so that every operation runs over all
// phase angles and poles of a kind at once. IBPAs with fewer poles carry zero gain.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "indicial/aero_model.h"

namespace indicial::detail {

// The lag states of one kind: `poles` columns of ibpa_count phase angles each, from `first`.
struct LagKind {
  int force = 0;  // 0 lift, 1 moment
  int dof = 0;    // 0 bending (input h'), 1 pitching (input alpha)
  int first = 0;
  int poles = 0;
};

struct LagLayout {
  int ibpa_count = 0;
  std::vector<LagKind> kinds;
  Eigen::ArrayXd decay_rate;  // Re of the decay rate per lag state (mu, or Re nu)
  Eigen::ArrayXd frequency;   // Im of the decay rate (0 but for damped-harmonic lags)
  Eigen::ArrayXcd gain;       // force += gain * y per lag state

  int size() const { return static_cast<int>(gain.size()); }
  // The complex decay rates decay_rate + j frequency.
  Eigen::ArrayXcd rate() const {
    return decay_rate.cast<Complex>() + Complex(0.0, 1.0) * frequency;
  }
  bool all_real() const { return (frequency == 0.0).all(); }
};

LagLayout lag_layout(const AeroStateSpace& aero);

}  // namespace indicial::detail
