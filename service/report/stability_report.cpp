#include "stability_report.h"

#include <string>
#include <vector>

#include "html_page.h"
#include "plots.h"
#include "svg_plot.h"

namespace indicial::service {
namespace {

using Json = nlohmann::json;
using Rows = std::vector<std::vector<std::string>>;

// A mode as a table row after its `leading` cells.
std::vector<std::string> mode_row(std::vector<std::string> leading, const Json& mode) {
  leading.push_back(html_cell(mode.at("frequency_hz")));
  leading.push_back(html_cell(mode.at("damping_ratio")));
  leading.push_back(html_cell(mode.at("decay_time")));
  leading.push_back(html_complex(mode.at("eigenvalue")));
  leading.push_back(html_cell(mode.at("label")));
  return leading;
}

const std::vector<std::string> kModeColumns = {"frequency [Hz]", "damping ratio", "decay time [s]",
                                               "eigenvalue [1/s]", "label"};

// The least-damped mode of the rotor that decides the verdict: the mistuned rotor's when there
// is one, else the tuned rotor's over every IBPA; with its description.
std::string least_damped_words(const Json& response) {
  const Json* least = nullptr;
  std::string where;
  const auto consider = [&](const Json& mode, const std::string& place) {
    if (least == nullptr || mode.at("damping_ratio") < least->at("damping_ratio")) {
      least = &mode;
      where = place;
    }
  };
  if (response.at("mistuned").is_object()) {
    for (const Json& mode : response["mistuned"].at("modes")) consider(mode, "mistuned rotor");
  } else {
    for (const Json& wave : response.at("tuned")) {
      for (const Json& mode : wave.at("modes")) {
        consider(mode, "IBPA " + html_cell(wave.at("ibpa_deg")) + "°");
      }
    }
  }
  if (least == nullptr) return "";
  return "Least-damped mode: " + where + ", " + html_cell(least->at("frequency_hz")) +
         " Hz, damping ratio " + html_cell(least->at("damping_ratio")) + ".";
}

std::string verdict_section(const Json& response) {
  const bool stable = response.at("stable").get<bool>();
  return html_section("Verdict",
                      std::string("<p><span class=\"verdict ") + (stable ? "good" : "bad") + "\">" +
                          (stable ? "Stable: every mode decays" : "Unstable: a mode grows") +
                          "</span></p>\n<p>" + least_damped_words(response) + "</p>\n");
}

std::string tuned_section(const Json& response) {
  Rows rows;
  for (const Json& wave : response.at("tuned")) {
    int index = 0;
    for (const Json& mode : wave.at("modes")) {
      rows.push_back(mode_row({html_cell(wave.at("ibpa_deg")), std::to_string(index++)}, mode));
    }
  }
  std::vector<std::string> header = {"IBPA [deg]", "mode"};
  header.insert(header.end(), kModeColumns.begin(), kModeColumns.end());
  return html_section("Tuned rotor",
                      "<p>The modes of every traveling wave, in order of frequency.</p>\n" +
                          html_table(header, rows));
}

std::string mistuned_section(const Json& response) {
  if (!response.at("mistuned").is_object()) return "";
  Rows rows;
  int index = 0;
  for (const Json& mode : response["mistuned"].at("modes")) {
    std::vector<std::string> row = mode_row({std::to_string(index++)}, mode);
    row.push_back(html_cell(mode.at("dominant_blade")));
    rows.push_back(std::move(row));
  }
  std::vector<std::string> header = {"mode"};
  header.insert(header.end(), kModeColumns.begin(), kModeColumns.end());
  header.push_back("dominant blade");
  return html_section("Mistuned rotor",
                      "<p>Every structural mode of the whole rotor, in order of frequency.</p>\n" +
                          html_table(header, rows));
}

}  // namespace

std::string stability_report_html(const Json& response, const Json& request,
                                  const std::string& plot_svg) {
  std::string body = "<header>\n<nav>" + html_link("/", "indicial") +
                     html_link("/v1/openapi.json", "API contract") +
                     "</nav>\n<h1>Aeroelastic stability</h1>\n<p>" +
                     escape_xml(rotor_case_words(request)) + "</p>\n</header>\n";
  body += verdict_section(response);
  body += html_figure_section("Damping against IBPA (tuned rotor)", plot_svg);
  body += tuned_section(response);
  body += mistuned_section(response);
  body += html_warnings_section(response.value("warnings", Json::array()));
  body += html_request_section(request);
  return html_document("Aeroelastic stability", body);
}

}  // namespace indicial::service
