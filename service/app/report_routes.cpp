// The HTML pages of the application: the index and the reports of a job and of a fit.
#include <optional>

#include "app.h"
#include "fit_report.h"
#include "fit_service.h"
#include "html_page.h"
#include "index_page.h"
#include "job_report.h"
#include "plots.h"
#include "problem.h"

namespace indicial::service {

namespace {
constexpr int kIndexRows = 20;  // jobs and fits listed on the index, newest first
}

HttpResponse Application::index_page(const HttpRequest& request) const {
  return html_response(index_html(visible_jobs(request, std::nullopt, kIndexRows).items,
                                  store_->list_fits(std::nullopt, kIndexRows).items,
                                  INDICIAL_VERSION));
}

HttpResponse Application::get_job_report(const HttpRequest& request) const {
  const std::string id = request.path_param("id");
  const std::optional<Job> job = visible_job(request, id);
  if (!job) return problem_response(404, "There is no job " + id + ".");
  const std::optional<JobResult> result =
      job->status == JobStatus::kSucceeded ? store_->get_result(id) : std::nullopt;
  if (!result) return html_response(job_report_html(*job, nlohmann::json(), ""));
  return html_response(
      job_report_html(*job, nlohmann::json::parse(result->body), cached_job_plot(*job, *result)));
}

HttpResponse Application::get_fit_report(const HttpRequest& request) const {
  const std::string id = request.path_param("id");
  const std::optional<nlohmann::json> fit = stored_fit_document(*store_, id);
  if (!fit) return problem_response(404, "There is no fit " + id + ".");
  return html_response(fit_report_html(*fit, fit_plot_svg(*fit)));
}

}  // namespace indicial::service
