// The friction contacts of a rotor (friction_damper.h) in the march's engine units: displacements
// H_n = h_n / c and A_n, forces per rho U^2 c (lift) and rho U^2 c^2 (moment). The friction force
// on the blades is a blade-space force (theory.md (5.25)): a shroud contact n pushes blade n by -f
// and blade n + 1 by +f, a root contact blade n by -f, f the element's force.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "indicial/friction_damper.h"
#include "indicial/march.h"
#include "indicial/structure.h"

namespace indicial::detail {

class RotorFriction {
 public:
  // Validates the contacts (validate(FrictionDampers, int)) and scales them to engine units.
  RotorFriction(const FrictionDampers& friction, int blades, const FlowConditions& flow);

  // The friction force on every blade at displacements h, a (B values each), sliders held, into
  // force_h(), force_a().
  void evaluate(const double* h, const double* a);
  const std::vector<double>& force_h() const { return force_h_; }
  const std::vector<double>& force_a() const { return force_a_; }
  // Ends an internal step at displacements h, a: the return map of every contact; the peak
  // displacements grow to h, a when `in_amplitude_window`.
  void advance(const double* h, const double* a, bool in_amplitude_window);

  // The stiffness of every contact stuck, 2B x 2B over [H_0.., A_0..]: the fastest the friction
  // can make the rotor, for the step control.
  const Eigen::MatrixXd& stuck_stiffness() const { return stuck_stiffness_; }
  // Per blade the work the slip forces have done (a root contact's to its blade, half a shroud
  // contact's to each of its two blades) and the peak displacements, in SI.
  FrictionSummary summary(const FlowConditions& flow) const;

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
  std::vector<double> force_h_, force_a_, peak_h_, peak_a_;
};

}  // namespace indicial::detail
