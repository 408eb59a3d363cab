// The pictures of the aeroelastic modes: the V-g and V-f diagrams of POST /v1/flutter and the
// damping against IBPA of POST /v1/stability, drawn from their response documents.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace indicial::service {

// Sweeps of more IBPAs than this are drawn as the critical IBPA's modes and envelopes over every
// IBPA rather than one curve per IBPA and mode.
inline constexpr int kMostIbpasDrawnEach = 8;

// Damping ratio and frequency against flow velocity, titled by the rotor of `request`: a curve
// per (IBPA, mode), coloured by IBPA and dashed by mode (or, for more than kMostIbpasDrawnEach
// IBPAs, the critical IBPA, the least damping and the frequency range over every IBPA); the zero
// damping line, the flutter point marked in both panels (class "flutter-point", data-x its
// velocity) and the divergence velocity as a labelled vertical line (both when there is one).
std::string flutter_plot_svg(const nlohmann::json& response, const nlohmann::json& request);

// Damping ratio and frequency of each mode of the tuned rotor against IBPA, with the zero damping
// line and the least-damped mode marked (class "least-damped-mode", data-x its IBPA in degrees);
// for a mistuned rotor also the least damping of the whole rotor as a horizontal line.
std::string stability_plot_svg(const nlohmann::json& response, const nlohmann::json& request);

}  // namespace indicial::service
