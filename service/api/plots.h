// The pictures of GET /v1/jobs/{id}/plot.svg and GET /v1/fits/{id}/plot.svg.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace indicial::service {

// Rotors of more blades than this are drawn as an envelope and per-blade amplitudes rather than
// one curve per blade.
inline constexpr int kMostBladesDrawnEach = 8;

// The rotor of a request in a line, as far as it says it: "B = 4, stagger 30°, s/c 1".
std::string rotor_case_words(const nlohmann::json& request);

// The case of a job in a line: blades, stagger, s/c, flow velocity, mistuning, forcing and the
// IBPA of a single traveling wave, as far as `request` (and `result`) say them.
std::string job_case_title(const nlohmann::json& request, const nlohmann::json& result);

// What a job's picture shows besides h and alpha.
struct JobPlotOptions {
  bool forces = false;  // lift and moment against time too
};

// h and alpha (and lift and moment) against time from a job result document, titled by the case
// of its request: per blade up to kMostBladesDrawnEach blades, else the envelope over the blades
// and, per blade, the largest and RMS amplitude.
std::string job_plot_svg(const nlohmann::json& result, const nlohmann::json& request,
                         JobPlotOptions options = {});

// From a fit document: the fit error of every coefficient against IBPA, the residual of each
// coefficient against k, and every coefficient against k with its fitted curve, at every IBPA
// (at most nine evenly spaced ones and the worst fitted for a large rotor).
std::string fit_plot_svg(const nlohmann::json& fit_document);

}  // namespace indicial::service
