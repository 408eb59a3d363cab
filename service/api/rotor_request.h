// What job, stability and forces requests share: the rotor (cascade, blades, fit or fit_id),
// the flow and the blades' structure with its mistuning.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cascade_request.h"
#include "fit_request.h"
#include "indicial/aero_model.h"
#include "indicial/interblade_coupling.h"
#include "indicial/structure.h"
#include "json_reader.h"

namespace indicial::service {

class Store;

struct RotorRequest {
  CascadeInput cascade;
  int blades = 0;
  RotorAeroModel aerodynamics;
  nlohmann::json warnings;  // the fit's misses of its tolerance (fit_warnings), for the result
  double fit_k_max = 0.0;   // the fit's reduced-frequency range [0, k_max] (0 when not stated)
};

// Where a rotor's aerodynamics come from, as the request says it: the settings of a fit to
// obtain through the cache, or the id of a stored fit.
struct RotorSource {
  CascadeInput cascade;
  int blades = 0;
  std::optional<FitRequest> fit;      // request["fit"] (its defaults when neither is given)
  std::optional<std::string> fit_id;  // request["fit_id"]
};

// request["cascade"], ["blades"] and ["fit"] or ["fit_id"]; reads no store, computes nothing.
RotorSource read_rotor_source(const ObjectReader& request, const Limits& limits);

// The fitted model of the source: the fit obtained through the cache of `store` (computed and
// stored on a miss; computed afresh without a store), or the stored fit of fit_id (404 when
// unknown, 422 when it is the fit of another rotor).
RotorRequest resolve_rotor(const RotorSource& source, Store* store);

// The checks of resolve_rotor that compute nothing: the stored fit of fit_id exists and is of
// this rotor. Returns its model (empty when the source is a fit still to obtain).
std::optional<RotorAeroModel> check_rotor_source(const RotorSource& source, const Store* store);

// read_rotor_source, then resolve_rotor.
RotorRequest read_rotor_request(const ObjectReader& request, const Limits& limits, Store* store);

// request["flow"]: density, velocity, chord, all > 0.
FlowConditions read_flow(const ObjectReader& request);

// request["structure"]: the nominal blade, before any mistuning.
BladeProperties read_structure(const ObjectReader& request);

// request["structure"] for every blade, overridden per blade by request["mistuning"].
std::vector<BladeProperties> read_blade_properties(const ObjectReader& request, int blades);

// request["coupling"]: the structural coupling between neighbouring blades, checked for a rotor
// of `blades` blades (none when absent): bending_stiffness, torsion_stiffness, bending_damping,
// torsion_damping, each a number (every interface) or one per interface, or a stiffness_matrix
// (2B rows of 2B numbers) instead of the two stiffnesses. 422 at the field to blame.
InterbladeCoupling read_interblade_coupling(const ObjectReader& request, int blades);

// True when the coupling ties the traveling waves together (it differs between interfaces or is
// a general matrix): the rotor is then solved whole, like a mistuned one.
bool couples_waves(const InterbladeCoupling& coupling, int blades);

// request["aero"]["coupling"]: whether lift and moment couple bending and torsion (default true).
bool read_aero_coupling(const ObjectReader& request);

// Every blade's structure against the flow within the nondimensional envelope
// (validate_nondimensional): 422 at the field to blame, "/mistuning" for a mistuned blade.
void check_nondimensional(const std::vector<BladeProperties>& blades, const FlowConditions& flow);

// True when the blades differ from one another.
bool is_mistuned(const std::vector<BladeProperties>& blades);

}  // namespace indicial::service
