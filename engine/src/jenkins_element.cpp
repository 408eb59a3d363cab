#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "indicial/friction_damper.h"

namespace indicial {

JenkinsElement::JenkinsElement(double slip_force, double contact_stiffness)
    : slip_force_(slip_force), contact_stiffness_(contact_stiffness) {
  if (!(slip_force > 0.0) || !std::isfinite(slip_force)) {
    throw std::invalid_argument("the slip force must be finite and > 0");
  }
  if (!(contact_stiffness > 0.0) || !std::isfinite(contact_stiffness)) {
    throw std::invalid_argument("the contact stiffness must be finite and > 0");
  }
}

double JenkinsElement::force(double displacement) const {
  return std::clamp(contact_stiffness_ * (displacement - slider_), -slip_force_, slip_force_);
}

void JenkinsElement::advance(double displacement) {
  const double trial = contact_stiffness_ * (displacement - slider_);
  if (std::abs(trial) <= slip_force_) return;  // stick
  const double moved = displacement - std::copysign(slip_force_, trial) / contact_stiffness_;
  dissipated_ += slip_force_ * std::abs(moved - slider_);
  slider_ = moved;
}

}  // namespace indicial
