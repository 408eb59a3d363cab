// The friction contacts of a rotor (friction_damper.h) in the march's engine units: displacements
// H_n = h_n / c and A_n, forces per rho U^2 c (lift) and rho U^2 c^2 (moment). The friction force
// on the blades is a blade-space force (theory.md (5.25)): a shroud contact n pushes blade n by -f
// and blade n + 1 by +f, a root contact blade n by -f, f the element's force.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "indicial/friction_damper.h"
#include "indicial/structure.h"

namespace indicial::detail {

class RotorFriction {
 public:
  // Validates the contacts (validate(FrictionDampers, int)) and scales them to engine units.
  RotorFriction(const FrictionDampers& friction, int blades, const FlowConditions& flow);

  // The friction force on every blade at displacements h, a (B values each), sliders held.
  void forces(const double* h, const double* a, double* force_h, double* force_a) const;
  // Ends an internal step at displacements h, a: the return map of every contact.
  void advance(const double* h, const double* a);

  // The stiffness of every contact stuck, 2B x 2B over [H_0.., A_0..]: the fastest the friction
  // can make the rotor, for the step control.
  const Eigen::MatrixXd& stuck_stiffness() const { return stuck_stiffness_; }
  // Per blade the work the slip forces have done (engine units, energy per rho U^2 c^2): a root
  // contact's to its blade, half a shroud contact's to each of its two blades.
  std::vector<double> dissipated() const;

 private:
  struct Contact {
    FrictionContacts::Place place;
    int dof;  // 0 bending, 1 torsion
    std::vector<JenkinsElement> elements;
  };
  // u of element n of `contact` (5.21).
  double displacement(const Contact& contact, const double* x, int n) const;

  int blades_;
  std::vector<Contact> contacts_;
  Eigen::MatrixXd stuck_stiffness_;
};

}  // namespace indicial::detail
