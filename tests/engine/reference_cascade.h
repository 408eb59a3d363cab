// The reference cascade of the compressible and gust tests: s/c 1, stagger 30 deg, pitch about
// the leading edge, at a given Mach number.
#pragma once

#include "indicial/cascade.h"

namespace indicial::testing {

inline Cascade reference_cascade(double mach) {
  Cascade cascade;
  cascade.stagger = 30.0 * kPi / 180.0;
  cascade.pitch_chord_ratio = 1.0;
  cascade.elastic_axis = 0.0;
  cascade.mach = mach;
  return cascade;
}

}  // namespace indicial::testing
