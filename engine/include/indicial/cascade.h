// The geometry of a two-dimensional cascade of flat plates and the interblade phase angles of
// a rotor. Engine units: lengths in chords.
#pragma once

#include <vector>

namespace indicial {

inline constexpr double kPi = 3.14159265358979323846;

// A cascade of flat plates at zero mean incidence in a uniform subsonic stream. Blade m + 1 sits
// at pitch_chord_ratio * (sin stagger, cos stagger) from blade m in chord axes.
struct Cascade {
  double stagger = 0.0;            // xi, angle between chord and axial direction [rad]
  double pitch_chord_ratio = 1.0;  // s/c, blade spacing along the line of leading edges
  double elastic_axis = 0.5;       // x_ea/c, pivot of the pitching motion from the leading edge
  double mach = 0.0;               // M, free-stream Mach number, 0 <= M < 1 (0: incompressible)
};

// The interblade phase angles 2*pi*l/B, l = 0..B-1, of a B-bladed rotor [rad].
std::vector<double> rotor_ibpas(int blades);

// The phase angle in [0, 2*pi) equivalent to `ibpa` [rad].
double wrap_ibpa(double ibpa);

}  // namespace indicial
