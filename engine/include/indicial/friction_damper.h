// Friction dampers at the shroud interfaces and the blade roots (theory.md (5.21)-(5.26)).
//
// Each contact is a Jenkins element: a Coulomb slider of slip force f_s = mu N in series with a
// contact stiffness k_t. With u the displacement across the contact and s the slider's position,
// the contact transmits f = k_t (u - s) while |f| < f_s (stick) and f = +-f_s while the slider
// moves (slip).
//
// Integration: a stick-slip state machine with the exact return map, not a regularisation. Per
// step, the trial force of a stuck contact k_t (u - s_n) is clamped to +-f_s; when it is clamped
// the slider moves to s_{n+1} = u - f / k_t, and the slip force does the work f_s |s_{n+1} - s_n|.
// The force is a continuous, piecewise-linear function of u: no event location, no smoothing
// parameter whose value would change the answer, and the loop area (the dissipated energy) is
// exact for any displacement history sampled at its turning points. A regularised (e.g. tanh)
// slider would need a stiffness far above k_t to stick, and the march a step to resolve it.
#pragma once

#include <string>
#include <vector>

namespace indicial {

// One Jenkins element, in any consistent units (the march uses engine units).
class JenkinsElement {
 public:
  // Throws std::invalid_argument unless both are finite and > 0.
  JenkinsElement(double slip_force, double contact_stiffness);

  // f(u) = clamp(k_t (u - s), -f_s, f_s), the slider where the last advance left it (5.22).
  double force(double displacement) const;
  // Ends a step at displacement u: the return map moves the slider if the trial force exceeds
  // f_s (5.23) and adds the slip force's work to dissipated() (5.24).
  void advance(double displacement);

  double slider() const { return slider_; }
  double dissipated() const { return dissipated_; }
  double slip_force() const { return slip_force_; }
  double contact_stiffness() const { return contact_stiffness_; }

 private:
  double slip_force_;
  double contact_stiffness_;
  double slider_ = 0.0;
  double dissipated_ = 0.0;
};

// Friction contacts of one place and one degree of freedom, every blade or interface with its own
// values (friction may be mistuned) or one value for all.
struct FrictionContacts {
  enum class Place {
    shroud,  // across interface n, between blades n and n + 1 (mod B): u = x_n - x_{n+1}
    root,    // at the root of blade n: u = x_n
  };
  enum class Dof { bending, torsion };

  Place place = Place::shroud;
  Dof dof = Dof::bending;
  // One value per contact (B of them) or one for every contact; each finite and > 0.
  std::vector<double> slip_force;         // f_s = mu N: [N/m] in bending, [N] (a moment) in torsion
  std::vector<double> contact_stiffness;  // k_t: [N/m^2] in bending, [N] (per rad) in torsion

  // "shroud" or "root": the request field of these contacts.
  std::string place_name() const;
};

struct FrictionDampers {
  std::vector<FrictionContacts> contacts;
  // The limit-cycle amplitudes are the peaks over this last fraction of the run (0, 1].
  double amplitude_window = 0.25;

  bool none() const { return contacts.empty(); }
};

// Throws InputError naming the field ("friction/shroud/slip_force/2", "friction/root/
// contact_stiffness", "friction/amplitude_window") for a wrong count or a value out of range.
void validate(const FrictionDampers& friction, int blades);

}  // namespace indicial
