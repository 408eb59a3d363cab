// The sweep resource: a mistuning sweep (the request of `indicial sweep`) queued as a job of kind
// sweep, run by the same runner as marches, with its samples kept in the store as they finish.
// Sweeps are listed under /v1/sweeps only; /v1/jobs lists marches.
#include <string>

#include "app.h"
#include "job_document.h"
#include "problem.h"
#include "sweep_job.h"

namespace indicial::service {

using Json = nlohmann::json;

// The job's fields, then samples and samples_done with progress = samples_done / samples (1 once
// succeeded), the owner when the sweep has one, the statistics of the samples done while it is
// not succeeded (null when none is done), and the links under /v1/sweeps.
Json Application::sweep_document(const Job& job, bool with_statistics) const {
  const bool succeeded = job.status == JobStatus::kSucceeded;
  const SweepState state =
      sweep_state(job, *store_, options_.limits, with_statistics && !succeeded);
  Json document = job_document(job);
  document["progress"] = succeeded ? 1.0 : static_cast<double>(state.samples_done) / state.samples;
  document["samples"] = state.samples;
  document["samples_done"] = state.samples_done;
  if (job.owner) document["owner"] = *job.owner;
  document["statistics"] = state.statistics;
  const std::string self = "/v1/sweeps/" + job.id;
  document["links"] = {{"self", self}, {"result", self + "/result"}};
  return document;
}

void Application::add_sweep_routes(
    const std::function<void(const std::string&, const std::string&, HttpHandler)>& route) {
  const JobResource listed = [this](const Job& job) { return sweep_document(job, false); };
  const JobResource shown = [this](const Job& job) { return sweep_document(job, true); };
  add_document_route("/v1/sweeps", [this, listed](const HttpRequest& request, const Json& body) {
    check_sweep_request(body, options_.limits, store_.get());
    return queue_job(request, body, JobKind::kSweep, listed);
  });
  route("GET", "/v1/sweeps", [this, listed](const HttpRequest& request) {
    return list_jobs_of_kind(request, JobKind::kSweep, listed);
  });
  route("GET", "/v1/sweeps/{id}", [this, shown](const HttpRequest& request) {
    const std::string id = request.path_param("id");
    const std::optional<Job> job = visible_job(request, id, JobKind::kSweep);
    if (!job) return problem_response(404, "There is no sweep " + id + ".");
    HttpResponse response = json_response(200, shown(*job));
    if (is_unfinished(job->status)) {
      response.headers.emplace("Retry-After", std::to_string(options_.retry_after_s));
    }
    return response;
  });
  route("DELETE", "/v1/sweeps/{id}", [this, shown](const HttpRequest& request) {
    return cancel_job_of_kind(request, JobKind::kSweep, shown);
  });
  route("GET", "/v1/sweeps/{id}/result",
        [this](const HttpRequest& request) { return json_result(request, JobKind::kSweep); });
}

}  // namespace indicial::service
