// POST /v1/flutter with Accept: text/html: a flutter sweep for a browser. The verdict (flutter
// and divergence velocities), the V-g and V-f diagrams inline, the flutter point with its
// fit-free check, a summary per mode, the warnings and the request.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace indicial::service {

// `response` is the sweep's JSON document, `request` the request it answers and `plot_svg` its
// picture.
std::string flutter_report_html(const nlohmann::json& response, const nlohmann::json& request,
                                const std::string& plot_svg);

}  // namespace indicial::service
