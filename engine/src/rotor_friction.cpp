#include "rotor_friction.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "indicial/input_error.h"
#include "indicial/interblade_coupling.h"

namespace indicial {
namespace {

// One value per contact or one for all, each finite and > 0. Returns B values.
std::vector<double> contact_values(const std::vector<double>& given, const std::string& field,
                                   int blades) {
  const int count = static_cast<int>(given.size());
  if (count != 1 && count != blades) {
    throw InputError(field, "needs one value for every contact or one value per contact (" +
                                std::to_string(blades) + "), not " + std::to_string(count));
  }
  for (int i = 0; i < count; ++i) {
    if (!(given[i] > 0.0) || !std::isfinite(given[i])) {
      throw InputError(count == 1 ? field : field + "/" + std::to_string(i),
                       "must be finite and > 0");
    }
  }
  return count == blades ? given : std::vector<double>(blades, given[0]);
}

}  // namespace

std::string FrictionContacts::place_name() const {
  return place == Place::shroud ? "shroud" : "root";
}

void validate(const FrictionDampers& friction, int blades) {
  if (!(friction.amplitude_window > 0.0 && friction.amplitude_window <= 1.0)) {
    throw InputError("friction/amplitude_window", "must be in (0, 1]");
  }
  for (const FrictionContacts& contacts : friction.contacts) {
    const std::string field = "friction/" + contacts.place_name();
    contact_values(contacts.slip_force, field + "/slip_force", blades);
    contact_values(contacts.contact_stiffness, field + "/contact_stiffness", blades);
  }
}

namespace detail {

RotorFriction::RotorFriction(const FrictionDampers& friction, int blades,
                             const FlowConditions& flow)
    : blades_(blades),
      stuck_stiffness_(Eigen::MatrixXd::Zero(2 * blades, 2 * blades)),
      force_h_(blades, 0.0),
      force_a_(blades, 0.0),
      peak_h_(blades, 0.0),
      peak_a_(blades, 0.0) {
  validate(friction, blades);
  const EngineUnits units(flow);
  for (const FrictionContacts& given : friction.contacts) {
    const std::string field = "friction/" + given.place_name();
    const std::vector<double> slip =
        contact_values(given.slip_force, field + "/slip_force", blades);
    const std::vector<double> stiffness =
        contact_values(given.contact_stiffness, field + "/contact_stiffness", blades);
    Contact contact{given.place, given.dof == FrictionContacts::Dof::bending ? 0 : 1, {}};
    const int d = contact.dof;
    // A slip force as the lift or moment, a contact stiffness as the blade's own.
    const double force_scale = d == 0 ? units.lift : units.moment;
    InterbladeCoupling springs;
    for (int n = 0; n < blades; ++n) {
      contact.elements.emplace_back(slip[n] / force_scale, stiffness[n] / units.stiffness(d, d));
    }
    if (given.place == FrictionContacts::Place::shroud) {
      (d == 0 ? springs.bending_stiffness : springs.torsion_stiffness) = stiffness;
      stuck_stiffness_ += engine_coupling(springs, blades, flow).stiffness;
    } else {
      for (int n = 0; n < blades; ++n) {
        stuck_stiffness_(d * blades + n, d * blades + n) += contact.elements[n].contact_stiffness();
      }
    }
    contacts_.push_back(std::move(contact));
  }
}

double RotorFriction::displacement(const Contact& contact, const double* x, int n) const {
  if (contact.place == FrictionContacts::Place::root) return x[n];
  return x[n] - x[(n + 1) % blades_];
}

void RotorFriction::evaluate(const double* h, const double* a) {
  for (int n = 0; n < blades_; ++n) force_h_[n] = force_a_[n] = 0.0;
  for (const Contact& contact : contacts_) {
    const double* x = contact.dof == 0 ? h : a;
    std::vector<double>& force = contact.dof == 0 ? force_h_ : force_a_;
    for (int n = 0; n < blades_; ++n) {
      const double f = contact.elements[n].force(displacement(contact, x, n));
      force[n] -= f;
      if (contact.place == FrictionContacts::Place::shroud) force[(n + 1) % blades_] += f;
    }
  }
}

void RotorFriction::advance(const double* h, const double* a, bool in_amplitude_window) {
  for (Contact& contact : contacts_) {
    const double* x = contact.dof == 0 ? h : a;
    for (int n = 0; n < blades_; ++n) contact.elements[n].advance(displacement(contact, x, n));
  }
  if (!in_amplitude_window) return;
  for (int n = 0; n < blades_; ++n) {
    peak_h_[n] = std::max(peak_h_[n], std::abs(h[n]));
    peak_a_[n] = std::max(peak_a_[n], std::abs(a[n]));
  }
}

FrictionSummary RotorFriction::summary(const FlowConditions& flow) const {
  std::vector<double> energy(blades_, 0.0);
  for (const Contact& contact : contacts_) {
    for (int n = 0; n < blades_; ++n) {
      const double work = contact.elements[n].dissipated();
      if (contact.place == FrictionContacts::Place::root) {
        energy[n] += work;
      } else {
        energy[n] += 0.5 * work;
        energy[(n + 1) % blades_] += 0.5 * work;
      }
    }
  }
  // Energy per rho U^2 c^2 [J/m] (a moment times an angle), H = h / c.
  const EngineUnits units(flow);
  FrictionSummary summary{energy, peak_h_, peak_a_};
  for (int n = 0; n < blades_; ++n) {
    summary.dissipated_energy[n] *= units.moment;
    summary.peak_h[n] *= units.length;
  }
  return summary;
}

}  // namespace detail
}  // namespace indicial
