// POST /v1/flutter and `indicial flutter`: flutter and divergence of a tuned rotor over a sweep of
// flow velocities.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "indicial/structure.h"
#include "rotor_request.h"
#include "service_limits.h"

namespace indicial::service {

class Store;

// The most velocities one sweep may have (the work is B eigen-solves per velocity).
inline constexpr int kMaxFlutterVelocities = 1000;

struct FlutterRequest {
  RotorSource rotor;
  double density = 0.0;                 // flow.density [kg/m^3]
  double chord = 0.0;                   // flow.chord [m]
  BladeProperties structure;            // "structure": the tuned rotor's blade
  std::vector<BladeProperties> blades;  // per blade, mistuning applied
  bool coupling = true;                 // aero.coupling
  std::vector<double> velocities;       // the sweep [m/s], ascending
};

// The most blades of a mistuned sweep: every velocity solves the whole rotor densely.
inline constexpr int kMaxMistunedFlutterBlades = 32;

// Reads and checks the request, listing every violation; reads no store, computes nothing.
// "velocity" is {"from", "to", "points"} (evenly spaced, both ends included) or an ascending list.
FlutterRequest read_flutter_request(const nlohmann::json& body, const Limits& limits);

// The sweep's curves per IBPA and mode, the flutter and divergence points and their checks.
nlohmann::json flutter_response(const FlutterRequest& request, const RotorRequest& rotor);

// The response document of a request document: read, resolve the rotor, analyse.
nlohmann::json flutter_document(const nlohmann::json& body, const Limits& limits, Store* store);

}  // namespace indicial::service
