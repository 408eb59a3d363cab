// POST /v1/stability with Accept: text/html: an eigen-analysis for a browser. The verdict and
// the least-damped mode, the damping against IBPA inline, the modes of every traveling wave (and
// of the mistuned rotor), the warnings and the request.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace indicial::service {

// `response` is the stability document, `request` the request it answers and `plot_svg` its
// picture.
std::string stability_report_html(const nlohmann::json& response, const nlohmann::json& request,
                                  const std::string& plot_svg);

}  // namespace indicial::service
