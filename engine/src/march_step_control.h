// The internal step of the march: RK4 resolves a mode of rate |lambda| to a phase error of
// (|lambda| tau)^5 / 120 per step, so each requested step is cut into the fewest equal substeps
// with |lambda_max| tau <= kLargestPhasePerStep (about 63 substeps per period of the fastest
// mode). The lag decay rates do not enter: their decay is integrated exactly.
#pragma once

#include <optional>

#include "indicial/aero_model.h"
#include "indicial/march.h"
#include "rotor_structure.h"

namespace indicial::detail {

inline constexpr double kLargestPhasePerStep = 0.1;

// An upper estimate of the fastest structural or aeroelastic rate |lambda| [1/engine time],
// over every blade and IBPA: per 2x2 system (M - A_l) x'' = V_l x' + (P_l - K) x, the largest
// root magnitude is at most rho(M^-1 V) + sqrt(rho(M^-1 (K - P))), taken with the lags frozen
// and with the lags at their steady state (their gain / mu added to P or V). `contact_stiffness`
// (2B x 2B over [H, A], or empty) stiffens the rotor further: the friction contacts all stuck.
double fastest_rate(const RotorStructure& structure, const AeroStateSpace& aero,
                    const Eigen::MatrixXd& contact_stiffness = {});

// Substeps per requested step of length ds (engine time).
int substeps_per_step(double fastest_rate, double ds);

// The substeps per requested step that resolve `fastest_rate` [1/engine time] and the forcing
// frequency; throws InputError naming "time/steps" or "time/end" when the march would take more
// than options.max_internal_steps, "flow/velocity" when the scales are not finite.
int budgeted_substeps(double fastest_rate, const FlowConditions& flow, const MarchOptions& options,
                      const std::optional<EngineOrderForcing>& forcing);

}  // namespace indicial::detail
