// POST /v1/stability and `indicial stability`: the eigen-analysis of a fitted rotor.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "indicial/structure.h"
#include "rotor_request.h"
#include "service_limits.h"

namespace indicial::service {

class Store;

struct StabilityRequest {
  RotorSource rotor;
  FlowConditions flow;
  BladeProperties nominal;                 // "structure": the tuned rotor's blade
  std::vector<BladeProperties> structure;  // per blade, mistuning applied
  bool coupling = true;                    // aero.coupling: lift and moment couple h and alpha
  InterbladeCoupling interblade;           // "coupling": structural coupling between blades
};

// Reads and checks the request, listing every violation; reads no store, computes nothing.
StabilityRequest read_stability_request(const nlohmann::json& body, const Limits& limits);

// Eigenvalues per IBPA of the tuned rotor (the "structure" blade, with the coupling averaged over
// the rotor) and, when "mistuning" makes the blades differ or the coupling differs between
// interfaces, of the whole rotor.
nlohmann::json stability_response(const StabilityRequest& request, const RotorRequest& rotor);

// The response document of a request document: read, resolve the rotor, analyse.
nlohmann::json stability_document(const nlohmann::json& body, const Limits& limits, Store* store);

}  // namespace indicial::service
