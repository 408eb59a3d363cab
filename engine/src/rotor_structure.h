// The structure of a (mistuned) rotor in engine units: every blade's mass and stiffness, their
// mean (the tuned system the solvers transform to traveling waves) and each blade's deviation.
#pragma once

#include <vector>

#include "indicial/interblade_coupling.h"
#include "indicial/structure.h"

namespace indicial::detail {

struct RotorStructure {
  // Checks the flow, one blade per phase angle of the aerodynamic model (`phase_angles`), and
  // every blade's nondimensional structure and the coupling between blades: the one check of a
  // rotor's inputs.
  RotorStructure(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
                 int phase_angles, const InterbladeCoupling& interblade = {});

  // The waves of the rotor do not move independently: mistuned blades or coupling.
  bool mistuned() const { return mass_mistuned || stiffness_mistuned || coupling_mistuned; }

  std::vector<StructuralMatrices> blades;
  StructuralMatrices mean;
  std::vector<Eigen::Matrix2d> mass_deviation, stiffness_deviation;  // blade - mean
  bool mass_mistuned = false;
  bool stiffness_mistuned = false;
  // The coupling between blades in engine units over [H_0..H_{B-1}, A_0..A_{B-1}] (empty
  // matrices when there is none); mistuned when not uniform (it couples the traveling waves).
  CouplingMatrices coupling;
  bool coupled = false;
  bool coupling_mistuned = false;
};

}  // namespace indicial::detail
