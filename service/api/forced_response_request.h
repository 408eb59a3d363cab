// POST /v1/forced-response and `indicial forced-response`: the steady response of a (mistuned)
// rotor to engine-order forcing over a frequency sweep, and its magnification by mistuning.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "indicial/march.h"
#include "indicial/structure.h"
#include "rotor_request.h"
#include "service_limits.h"

namespace indicial::service {

class Store;

// The most frequencies one sweep may have, and the most blades of a mistuned rotor (each
// frequency is a dense solve of 2 B unknowns, each blade's peak a refinement of ~40 of them).
inline constexpr int kMaxForcedResponseFrequencies = 2000;
inline constexpr int kMaxMistunedForcedBlades = 64;

struct ForcedResponseRequest {
  RotorSource rotor;
  FlowConditions flow;
  BladeProperties nominal;                 // "structure": the tuned rotor's blade
  std::vector<BladeProperties> structure;  // per blade, mistuning applied
  bool coupling = true;                    // aero.coupling
  InterbladeCoupling interblade;           // "coupling": structural coupling between blades
  EngineOrderForcing forcing;              // frequency_hz unused
  std::vector<double> frequencies_hz;      // the sweep, ascending
};

// Reads and checks the request, listing every violation; reads no store, computes nothing.
ForcedResponseRequest read_forced_response_request(const nlohmann::json& body,
                                                   const Limits& limits);

// Per blade the amplitude and phase curves and the peaks; the tuned rotor's peaks and the
// magnification (null for a tuned rotor); warnings for extrapolated aerodynamics, peaks at the
// sweep's ends and an unstable rotor.
nlohmann::json forced_response_response(const ForcedResponseRequest& request,
                                        const RotorRequest& rotor);

// The response document of a request document: read, resolve the rotor, solve.
nlohmann::json forced_response_document(const nlohmann::json& body, const Limits& limits,
                                        Store* store);

}  // namespace indicial::service
