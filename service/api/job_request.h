// POST /v1/jobs and `indicial march`: the time-marching request and its result document.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "indicial/march.h"
#include "job_phase.h"
#include "rotor_request.h"

namespace indicial::service {

struct JobRequest {
  RotorRequest rotor;
  FlowConditions flow;
  std::vector<BladeProperties> structure;  // per blade, mistuning applied
  InterbladeCoupling interblade;           // "coupling": structural coupling between blades
  FrictionDampers friction;                // "friction": friction dampers (none when absent)
  InitialConditions initial;               // SI, radians
  MarchOptions settings;
  std::optional<EngineOrderForcing> forcing;
};

// request["forcing"]: engine_order, lift_amplitude and moment_amplitude, and frequency_hz
// (required, >= 0) when `with_frequency` (a frequency sweep names its own frequencies).
EngineOrderForcing read_engine_order_forcing(const ObjectReader& request, bool with_frequency);

// Reads and checks the job request; the fit is obtained (cached in `store` when given).
JobRequest read_job_request(const nlohmann::json& body, const Limits& limits, Store* store);

// The checks of read_job_request that need no fit: sizes, limits, output volume.
void check_job_limits(const nlohmann::json& body, const Limits& limits);

// Marches the job, telling `progress` (may be empty) its phases; nullopt when `progress`
// cancelled it.
std::optional<nlohmann::json> march_document(const JobRequest& job, const JobProgress& progress);

// POST /v1/jobs, before queueing: every check of the job request that needs no fit computed
// (sizes, limits, output volume, the stored fit of fit_id). Throws RequestError.
void check_job_request(const nlohmann::json& body, const Limits& limits, const Store* store);

// A job's march and `indicial march`: the result document (GET /v1/jobs/{id}/result) of a job
// request, nullopt when `progress` returned false (cancelled).
std::optional<nlohmann::json> job_result_document(const nlohmann::json& body, const Limits& limits,
                                                  Store* store, const JobProgress& progress);

}  // namespace indicial::service
