// The name of a mode after its motion.
#pragma once

namespace indicial::service {

// A mode is called after the motion with the larger share of its strain energy.
inline const char* mode_label(double bending_share) {
  return bending_share >= 0.5 ? "bending" : "torsion";
}

}  // namespace indicial::service
