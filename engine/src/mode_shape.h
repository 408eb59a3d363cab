// What an eigenvector of the rotor's system (aeroelastic_system.h) says about the blade motion of
// its mode: how its strain energy splits between bending and torsion, and which blades and
// traveling waves carry it.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "aeroelastic_system.h"
#include "indicial/stability.h"
#include "indicial/structure.h"

namespace indicial::detail {

// A mode's motion per wave (H, A) scaled by the square roots of the mean blade's stiffnesses,
// (sqrt(K_h) h, sqrt(K_a) alpha) in SI: its squared entries are the strain energies.
using StrainMotion = Eigen::VectorXcd;

// The factors (c sqrt(K_h), sqrt(K_a)) from the engine's (H = h / c, A) to StrainMotion, with the
// mean of the blades' stiffnesses.
Eigen::Vector2d strain_scale(const std::vector<BladeProperties>& blades, double chord);

// The blade states of `eigenvector` (every wave of `system`) as StrainMotion.
StrainMotion strain_motion(const AeroelasticSystem& system, const Eigen::VectorXcd& eigenvector,
                           const Eigen::Vector2d& scale);

// K_h |h|^2 / (K_h |h|^2 + K_a |alpha|^2) over the waves: the share of the strain energy in
// bending.
double bending_share(const StrainMotion& motion);

// Where the mode of eigenvector z (every wave of a whole rotor's system) lives: per blade and per
// traveling wave, the shares of |h|^2 + |alpha|^2 with h in chords; and its bending share, with
// `scale` the rotor's strain_scale.
RotorMode rotor_mode(const AeroelasticSystem& system, const Eigen::VectorXcd& z,
                     const AeroelasticMode& mode, const Eigen::Vector2d& scale);

}  // namespace indicial::detail
