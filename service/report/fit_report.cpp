#include "fit_report.h"

#include <vector>

#include "html_page.h"
#include "svg_plot.h"

namespace indicial::service {
namespace {

using Json = nlohmann::json;

constexpr const char* kCoefficients[] = {"C_Lh", "C_La", "C_Mh", "C_Ma"};

std::string settings_section(const Json& fit) {
  std::vector<std::vector<std::string>> rows;
  for (const char* group : {"cascade", "fit"}) {
    if (!fit.contains(group) || !fit[group].is_object()) continue;
    for (const auto& [name, value] : fit[group].items()) {
      rows.push_back({escape_xml(std::string(group) + "." + name), html_cell(value)});
    }
  }
  for (const char* name : {"blades", "ibpa_deg", "terms"}) {
    if (fit.contains(name)) rows.push_back({name, html_cell(fit[name])});
  }
  return "<section>\n<h2>Geometry and settings</h2>\n" + html_table({}, rows) + "</section>\n";
}

// Per IBPA and coefficient: the lag terms, the largest and RMS error relative to max|C|; a
// largest error over the tolerance is marked.
std::string quality_section(const Json& fit) {
  const double tolerance = fit.contains("fit") ? fit["fit"].value("tolerance", 1e-3) : 1e-3;
  std::vector<std::string> header = {"IBPA [deg]"};
  for (const char* name : kCoefficients) {
    header.push_back(std::string(name) + " poles");
    header.push_back(std::string(name) + " max error");
    header.push_back(std::string(name) + " rms error");
  }
  std::vector<std::vector<std::string>> rows;
  int over = 0;
  for (const Json& ibpa : fit.at("ibpas")) {
    std::vector<std::string> row = {html_cell(ibpa.value("ibpa_deg", Json()))};
    for (const char* name : kCoefficients) {
      const Json& term = ibpa.at(name);
      const double max_error = term.value("max_error", 0.0);
      const bool within = max_error <= tolerance;
      over += within ? 0 : 1;
      row.push_back(html_cell(term.contains("mu") ? Json(term["mu"].size()) : Json()));
      row.push_back(std::string(within ? "<td>" : "<td class=\"fail\">") + short_number(max_error) +
                    "</td>");
      row.push_back(html_cell(term.value("rms_error", Json())));
    }
    rows.push_back(std::move(row));
  }
  const std::string verdict =
      over == 0 ? "<span class=\"verdict good\">Every coefficient within the tolerance " +
                      short_number(tolerance) + "</span>"
                : "<span class=\"verdict bad\">" + std::to_string(over) +
                      " coefficient fits over the tolerance " + short_number(tolerance) + "</span>";
  return "<section>\n<h2>Fit quality</h2>\n<p>" + verdict +
         "</p>\n<p>Errors over the k samples, relative to the largest |C| of the coefficient at "
         "that IBPA.</p>\n" +
         html_table(header, rows) + "</section>\n";
}

}  // namespace

std::string fit_report_html(const Json& fit, const std::string& plot_svg) {
  const std::string id = fit.value("id", "");
  const std::string self = "/v1/fits/" + id;
  std::string body = "<header>\n<nav>" + html_link("/", "indicial") + html_link(self, "fit JSON") +
                     html_link(self + "/plot.svg", "plot.svg") + "</nav>\n<h1>Fit " +
                     escape_xml(id) + "</h1>\n</header>\n";
  body += quality_section(fit);
  body += html_figure_section("Coefficients and fits", plot_svg);
  body += settings_section(fit);
  body += html_warnings_section(fit.value("warnings", Json::array()));
  return html_document("Fit " + id, body);
}

}  // namespace indicial::service
