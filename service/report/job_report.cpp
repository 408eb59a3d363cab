#include "job_report.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "html_page.h"
#include "plots.h"
#include "svg_plot.h"

namespace indicial::service {
namespace {

using Json = nlohmann::json;

constexpr int kUnfinishedRefreshS = 2;  // the report of a queued or running job reloads itself

std::string status_class(JobStatus status) {
  switch (status) {
    case JobStatus::kSucceeded:
      return "good";
    case JobStatus::kFailed:
    case JobStatus::kCancelled:
      return "bad";
    default:
      return "neutral";
  }
}

// The request as submitted, or null when the stored text is not JSON.
Json parsed_request(const Job& job) {
  const Json request = Json::parse(job.request, nullptr, false);
  return request.is_discarded() ? Json() : request;
}

std::string status_section(const Job& job) {
  std::string html = "<section>\n<h2>Status</h2>\n<p><span class=\"verdict " +
                     status_class(job.status) + "\">" + escape_xml(to_string(job.status)) +
                     "</span></p>\n";
  std::vector<std::vector<std::string>> rows = {{"progress", short_number(job.progress)},
                                                {"created", escape_xml(job.created)}};
  if (job.phase) rows.push_back({"phase", escape_xml(to_string(*job.phase))});
  if (job.started) rows.push_back({"started", escape_xml(*job.started)});
  if (job.finished) rows.push_back({"finished", escape_xml(*job.finished)});
  if (job.error) rows.push_back({"error", escape_xml(*job.error)});
  return html + html_table({}, rows) + "</section>\n";
}

// The verdict of the result's stability block, when it has one.
std::string verdict_section(const Json& result) {
  if (!result.contains("stability") || !result["stability"].is_object()) return "";
  const Json& stability = result["stability"];
  const bool stable = stability.value("stable", false);
  const bool diverging = stability.value("diverging", false);
  std::string html = "<section>\n<h2>Stability</h2>\n<p><span class=\"verdict " +
                     std::string(stable ? "good" : "bad") + "\">" +
                     (stable ? "Stable: every aeroelastic mode is damped"
                             : "Unstable: a mode grows (flutter or divergence)") +
                     "</span></p>\n";
  html += "<p>The marched envelope " +
          std::string(diverging ? "grows over the last three quarters of the record."
                                : "does not grow.") +
          "</p>\n";
  if (stability.contains("least_damped_mode")) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [name, value] : stability["least_damped_mode"].items()) {
      if (name == "participation") continue;
      rows.push_back({escape_xml(name), html_cell(value)});
    }
    rows.push_back({"method", html_cell(stability.value("method", Json()))});
    rows.push_back({"modes examined", html_cell(stability.value("modes_examined", Json()))});
    html += "<h3>Least-damped mode</h3>\n" + html_table({}, rows);
  }
  if (stability.contains("checks") && !stability["checks"].empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const Json& check : stability["checks"]) {
      const bool pass = check.value("pass", false);
      rows.push_back(
          {html_cell(check.value("name", Json())), html_cell(check.value("dof", Json())),
           html_cell(check.value("blade", Json())), html_cell(check.value("value", Json())),
           html_cell(check.value("reference", Json())),
           html_cell(check.value("relative_difference", Json())),
           html_cell(check.value("tolerance", Json())),
           std::string(pass ? "<td>" : "<td class=\"fail\">") + (pass ? "yes" : "no") + "</td>"});
    }
    html += "<h3>Self-checks of the decay times</h3>\n" +
            html_table({"check", "dof", "blade", "value [s]", "reference [s]", "difference",
                        "tolerance", "pass"},
                       rows);
  }
  return html + "</section>\n";
}

double largest_magnitude(const Json& values) {
  double largest = 0.0;
  for (const Json& value : values) {
    if (value.is_number()) largest = std::max(largest, std::abs(value.get<double>()));
  }
  return largest;
}

// Per blade: the largest |h| and |alpha| and the decay times of the summary.
std::string summary_section(const Json& result) {
  const char* times[] = {"tau_h",     "tau_h_eigen",     "tau_h_frequency_domain",
                         "tau_alpha", "tau_alpha_eigen", "tau_alpha_frequency_domain"};
  const Json no_summary = Json::array();
  const Json& summary = result.contains("summary") && result["summary"].contains("blades")
                            ? result["summary"]["blades"]
                            : no_summary;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t n = 0; n < result.at("blades").size(); ++n) {
    const Json& blade = result["blades"][n];
    std::vector<std::string> row = {html_cell(blade.value("blade", Json(n))),
                                    short_number(1000.0 * largest_magnitude(blade.at("h"))),
                                    short_number(largest_magnitude(blade.at("alpha_deg")))};
    for (const char* time : times) {
      row.push_back(n < summary.size() ? html_cell(summary[n].value(time, Json())) : "–");
    }
    rows.push_back(std::move(row));
  }
  return "<section>\n<h2>Per blade</h2>\n<p>Largest amplitudes over the record, and the decay "
         "times (1/e of the envelope) from the marched peaks, the eigenvalues and the frequency "
         "domain.</p>\n" +
         html_table({"blade", "max |h| [mm]", "max |alpha| [deg]", "tau_h [s]", "tau_h eigen [s]",
                     "tau_h freq. domain [s]", "tau_alpha [s]", "tau_alpha eigen [s]",
                     "tau_alpha freq. domain [s]"},
                    rows) +
         "</section>\n";
}

std::string warnings_and_timing(const Json& result) {
  std::string html = html_warnings_section(result.value("warnings", Json::array()));
  if (result.contains("timing") && result["timing"].is_object()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [name, value] : result["timing"].items()) {
      rows.push_back({escape_xml(name), html_cell(value)});
    }
    html += html_section("Timing", html_table({}, rows));
  }
  return html;
}

}  // namespace

std::string job_report_html(const Job& job, const Json& result, const std::string& plot_svg) {
  const std::string self = "/v1/jobs/" + job.id;
  const Json request = parsed_request(job);
  const bool finished = result.is_object();
  const std::string title = job_case_title(request, finished ? result : Json());
  std::string body = "<header>\n<nav>" + html_link("/", "indicial") + html_link(self, "job JSON");
  if (finished) {
    body += html_link(self + "/result", "result JSON") + html_link(self + "/plot.svg", "plot.svg");
  }
  body += "</nav>\n<h1>Job " + escape_xml(job.id) + "</h1>\n<p>" + escape_xml(title) +
          "</p>\n</header>\n";
  body += status_section(job);
  if (finished) {
    body += verdict_section(result);
    body += html_figure_section("Response", plot_svg);
    body += summary_section(result);
    body += warnings_and_timing(result);
  }
  body += request.is_null()
              ? html_section("Request", "<pre>" + escape_xml(job.request) + "</pre>\n")
              : html_request_section(request);
  const bool unfinished = job.status == JobStatus::kQueued || job.status == JobStatus::kRunning;
  return html_document("Job " + job.id, body, unfinished ? kUnfinishedRefreshS : 0);
}

}  // namespace indicial::service
