#include "flutter_report.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "html_page.h"
#include "plots.h"
#include "svg_plot.h"

namespace indicial::service {
namespace {

using Json = nlohmann::json;

bool has_object(const Json& document, const char* key) {
  return document.contains(key) && document[key].is_object();
}

std::string velocity_range(const Json& response) {
  const Json& velocity = response.at("velocity");
  if (velocity.empty()) return "";
  return short_number(velocity.front().get<double>()) + "–" +
         short_number(velocity.back().get<double>()) + " m/s";
}

std::string verdict_section(const Json& response) {
  std::string html = "<section>\n<h2>Verdict</h2>\n<p>";
  if (has_object(response, "flutter")) {
    const Json& flutter = response["flutter"];
    html += "<span class=\"verdict bad\">Flutter at U = " +
            short_number(flutter.at("velocity").get<double>()) + " m/s: IBPA " +
            html_cell(flutter.value("ibpa_deg", Json())) + "°, " +
            html_cell(flutter.value("label", Json())) + " mode, " +
            html_cell(flutter.value("frequency_hz", Json())) + " Hz</span>";
  } else {
    html += "<span class=\"verdict good\">No flutter in " + velocity_range(response) +
            ": every mode keeps its damping</span>";
  }
  html += "</p>\n<p>";
  if (has_object(response, "divergence")) {
    const Json& divergence = response["divergence"];
    html += "Divergence at U = " + short_number(divergence.at("velocity").get<double>()) +
            " m/s (IBPA " + html_cell(divergence.value("ibpa_deg", Json())) + "°).";
  } else {
    html += "No divergence in " + velocity_range(response) + ".";
  }
  return html + "</p>\n</section>\n";
}

// A bracket [low, high] to nine significant digits: its width is what it says.
std::string bracket_text(const Json& value) {
  std::string text;
  for (const Json& end : value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", end.is_number() ? end.get<double>() : NAN);
    text += (text.empty() ? "" : " – ") + std::string(buffer);
  }
  return text;
}

// Every field of `object` as a row, nested objects flattened with a dot.
void add_rows(const Json& object, const std::string& prefix,
              std::vector<std::vector<std::string>>& rows) {
  for (const auto& [name, value] : object.items()) {
    if (name == "eigenvalue" && value.is_object()) {
      rows.push_back({escape_xml(prefix + name + " [1/s]"), html_complex(value)});
    } else if (value.is_object()) {
      add_rows(value, prefix + name + ".", rows);
    } else if (name == "bracket" && value.is_array()) {
      rows.push_back({escape_xml(prefix + name + " [m/s]"), bracket_text(value)});
    } else {
      rows.push_back({escape_xml(prefix + name), html_cell(value)});
    }
  }
}

std::string points_section(const Json& response) {
  std::string html;
  for (const char* point : {"flutter", "divergence"}) {
    if (!has_object(response, point)) continue;
    std::vector<std::vector<std::string>> rows;
    add_rows(response[point], "", rows);
    html += "<h3>" + std::string(point[0] == 'f' ? "Flutter point" : "Divergence point") +
            "</h3>\n" + html_table({}, rows);
  }
  return html.empty() ? "" : "<section>\n<h2>Critical points</h2>\n" + html + "</section>\n";
}

// Per curve: its IBPA, mode and label, and its least damping ratio over the sweep and where.
std::string curves_section(const Json& response) {
  const Json& velocity = response.at("velocity");
  std::vector<std::vector<std::string>> rows;
  for (const Json& curve : response.at("curves")) {
    double least = std::numeric_limits<double>::infinity();
    Json at;
    const Json& damping = curve.at("damping_ratio");
    for (std::size_t i = 0; i < damping.size() && i < velocity.size(); ++i) {
      if (damping[i].is_number() && damping[i].get<double>() < least) {
        least = damping[i].get<double>();
        at = velocity[i];
      }
    }
    const Json& frequency = curve.at("frequency_hz");
    rows.push_back({html_cell(curve.value("ibpa_deg", Json())),
                    html_cell(curve.value("mode", Json())), html_cell(curve.value("label", Json())),
                    html_cell(curve.value("bending_share", Json())),
                    html_cell(frequency.empty() ? Json() : frequency.front()),
                    std::isfinite(least) ? short_number(least) : "–", html_cell(at)});
  }
  return "<section>\n<h2>Modes</h2>\n<p>One row per IBPA and mode (mode 0, 1: the order of "
         "frequency at the first velocity).</p>\n" +
         html_table({"IBPA [deg]", "mode", "label", "bending share", "frequency at first U [Hz]",
                     "least damping ratio", "at U [m/s]"},
                    rows) +
         "</section>\n";
}

// The sweep's own warnings, then the fitted model's.
Json all_warnings(const Json& response) {
  Json warnings = Json::array();
  for (const char* key : {"sweep_warnings", "warnings"}) {
    if (!response.contains(key)) continue;
    for (const Json& warning : response[key]) warnings.push_back(warning);
  }
  return warnings;
}

}  // namespace

std::string flutter_report_html(const Json& response, const Json& request,
                                const std::string& plot_svg) {
  const std::string words = rotor_case_words(request);
  std::string body = "<header>\n<nav>" + html_link("/", "indicial") +
                     html_link("/v1/openapi.json", "API contract") +
                     "</nav>\n<h1>Flutter sweep</h1>\n<p>" +
                     escape_xml(words.empty() ? velocity_range(response)
                                              : words + ", " + velocity_range(response)) +
                     "</p>\n</header>\n";
  body += verdict_section(response);
  body += html_figure_section("V-g and V-f diagrams", plot_svg);
  body += points_section(response);
  body += curves_section(response);
  body += html_warnings_section(all_warnings(response));
  body += html_request_section(request);
  return html_document("Flutter sweep", body);
}

}  // namespace indicial::service
