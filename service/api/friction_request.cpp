#include "friction_request.h"

#include <string>

#include "indicial/cascade.h"
#include "input_errors.h"

namespace indicial::service {
namespace {

std::vector<double> contact_values(const ObjectReader& contact, const char* key) {
  const std::vector<double> values =
      contact.at(key).is_number() ? std::vector<double>{contact.number(key)} : contact.numbers(key);
  require(!values.empty(), contact.pointer_to(key), "needs at least one value");
  return values;
}

FrictionContacts read_contacts(const ObjectReader& friction, const char* place) {
  const ObjectReader contact = friction.object(place);
  FrictionContacts contacts;
  contacts.place = std::string(place) == "shroud" ? FrictionContacts::Place::shroud
                                                  : FrictionContacts::Place::root;
  const std::string dof = contact.string("dof");
  require(dof == "bending" || dof == "torsion", contact.pointer_to("dof"),
          "must be \"bending\" or \"torsion\"");
  contacts.dof = dof == "bending" ? FrictionContacts::Dof::bending : FrictionContacts::Dof::torsion;
  contacts.slip_force = contact_values(contact, "slip_force");
  contacts.contact_stiffness = contact_values(contact, "contact_stiffness");
  return contacts;
}

}  // namespace

FrictionDampers read_friction(const ObjectReader& request, int blades) {
  FrictionDampers friction;
  if (!request.has("friction")) return friction;
  const ObjectReader object = request.object("friction");
  for (const char* place : {"shroud", "root"}) {
    if (object.has(place)) friction.contacts.push_back(read_contacts(object, place));
  }
  require(!friction.none(), request.pointer_to("friction"), "needs \"shroud\" or \"root\"");
  friction.amplitude_window = object.number_or("amplitude_window", friction.amplitude_window);
  answering_input_errors([&] { validate(friction, blades); });
  return friction;
}

nlohmann::json friction_document(const FrictionSummary& summary, double amplitude_window) {
  nlohmann::json blades = nlohmann::json::array();
  for (std::size_t n = 0; n < summary.dissipated_energy.size(); ++n) {
    blades.push_back({{"blade", n},
                      {"dissipated_energy", summary.dissipated_energy[n]},
                      {"peak_h", summary.peak_h[n]},
                      {"peak_alpha_deg", summary.peak_alpha[n] * 180.0 / kPi}});
  }
  return {{"amplitude_window", amplitude_window}, {"blades", std::move(blades)}};
}

}  // namespace indicial::service
