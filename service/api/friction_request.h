// The "friction" object of a job request (friction dampers at the shroud interfaces and the blade
// roots) and the friction part of the job result.
#pragma once

#include <nlohmann/json.hpp>

#include "indicial/friction_damper.h"
#include "indicial/march.h"
#include "json_reader.h"

namespace indicial::service {

// request["friction"]: {"shroud": contact, "root": contact, "amplitude_window": fraction}, each
// contact {"dof": "bending" | "torsion", "slip_force": value(s), "contact_stiffness": value(s)},
// one value for every contact or B; none when absent. Throws RequestError at the field's pointer.
FrictionDampers read_friction(const ObjectReader& request, int blades);

// The result's "friction": per blade the dissipated energy and the limit-cycle amplitude.
nlohmann::json friction_document(const FrictionSummary& summary, double amplitude_window);

}  // namespace indicial::service
