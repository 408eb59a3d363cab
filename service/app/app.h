// The service application: the store, the limits, the request schemas, the job runner and the
// HTTP server, with every route of the API (docs/service.md) registered on it.
//
// Each request body must be application/json (else 415), well-formed JSON (400), nested at most
// kMaxRequestNesting deep (400) and valid against the schema the OpenAPI document names for its
// route (422, every offending field by pointer); only then is the operation called, which checks
// the physics and throws RequestError in turn. Synchronous computations run on the HTTP threads,
// a bounded number at once (ComputeSlots); jobs run on the runner's workers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "access_tokens.h"
#include "caller_shares.h"
#include "compute_slots.h"
#include "http_server.h"
#include "indicial/abandon.h"
#include "job_runner.h"
#include "request_document.h"
#include "schema_validator.h"
#include "service_limits.h"
#include "store.h"

namespace indicial::service {

struct AppOptions {
  std::string database = "var/indicial.db";  // the SQLite file of fits, jobs and results
  StoreOptions store;
  // Listener, threads and logs; max_body_bytes is replaced by limits.max_body_bytes.
  ServerOptions server;
  JobRunnerOptions runner;  // workers, polling; its log is where runner failures go
  Limits limits;
  int retry_after_s = 1;  // Retry-After (s) of a queued or running job and of a full queue
  // Heavy synchronous computations (coefficients, fits, stability, forces) run at once, and
  // requests that may wait for a turn; beyond both, 503 with Retry-After.
  std::size_t max_running_computations = 2;
  std::size_t max_waiting_computations = 16;
  // Called on the HTTP thread when a synchronous computation gets its turn, before it runs
  // (an observer for tests and instrumentation; none by default).
  std::function<void()> computation_started;
  // The API tokens requests must bring (access_policy.h); none: every request is let in, as
  // made by an admin without a name.
  std::optional<TokenTable> tokens;
  bool metrics_need_admin = false;  // with tokens: GET /metrics needs the admin role
  // With tokens, each token's fair share of the totals above: the jobs it may have queued, and
  // the synchronous computations it may have running or waiting; beyond, 429 with Retry-After.
  // 0: half of the total, at least 1.
  std::int64_t max_queued_jobs_per_token = 0;
  std::size_t max_computations_per_token = 0;
};

class Application {
 public:
  // Opens (creating or migrating) the database and registers the routes; nothing runs yet.
  // `schemas` must outlive the application. Jobs are marched by `march`, by default the job
  // request's march (job_result_document); tests pass a stand-in. Throws if the database cannot
  // be opened or the options are invalid.
  Application(AppOptions options, const SchemaValidator& schemas, JobFunction march = {});
  ~Application();  // stops
  Application(const Application&) = delete;
  Application& operator=(const Application&) = delete;

  // Recovers jobs a dead process left running, starts the job runner and then the HTTP server;
  // returns the bound port.
  int start();
  // Graceful stop: the HTTP server stops accepting and finishes its in-flight requests, then the
  // runner stops its marches, which a later start() re-runs. No-op if not running.
  void stop();

  // Answers `request` as the server would, without a socket (no body size limit is applied
  // there beyond the one of the route handlers).
  HttpResponse handle(HttpRequest request) const { return server_.handle(std::move(request)); }

  int port() const { return server_.port(); }
  Store& store() { return *store_; }
  JobRunner& runner() { return *runner_; }
  HttpServer& server() { return server_; }
  const Limits& limits() const { return options_.limits; }

 private:
  void add_routes();
  // Adds a POST route whose JSON body is read and validated against the schema the OpenAPI
  // document names for it before `answer` gets it.
  void add_document_route(
      const std::string& pattern,
      std::function<HttpResponse(const HttpRequest&, const nlohmann::json&)> answer);
  nlohmann::json read_document(const HttpRequest& request, const std::string& route) const;
  // A document route whose answer is a heavy computation: it runs when a ComputeSlots turn is
  // free, and not at all (503) when the pool is full or the client left while it waited. An
  // answer given the AbandonCheck polls it and stops (ComputationAbandoned) once the client has
  // closed its connection.
  void add_computation_route(
      const std::string& pattern,
      std::function<HttpResponse(const nlohmann::json&, const AbandonCheck&)> answer);
  void add_computation_route(const std::string& pattern,
                             std::function<HttpResponse(const nlohmann::json&)> answer);
  // A computation route answered in one of the media types `offers` (the first by default):
  // the Accept header picks one before the body is read, 406 naming them when it takes none;
  // `answer` gets the type picked. Every answer of the route varies by Accept.
  void add_negotiated_computation_route(
      const std::string& pattern, std::vector<std::string> offers,
      std::function<HttpResponse(const nlohmann::json&, const std::string&)> answer);
  // The handler of a computation route (see add_computation_route).
  HttpHandler computation_handler(
      const std::string& pattern,
      std::function<HttpResponse(const HttpRequest&, const nlohmann::json&, const AbandonCheck&)>
          answer);

  HttpResponse create_fit(const nlohmann::json& request);
  HttpResponse list_fits(const HttpRequest& request) const;
  HttpResponse get_fit(const HttpRequest& request) const;
  HttpResponse get_fit_plot(const HttpRequest& request) const;
  HttpResponse submit_job(const HttpRequest& request, const nlohmann::json& document);
  HttpResponse list_jobs(const HttpRequest& request) const;
  HttpResponse get_job(const HttpRequest& request) const;
  HttpResponse get_job_result(const HttpRequest& request) const;
  HttpResponse get_job_plot(const HttpRequest& request) const;
  // The stored plot.svg of the job's result, else rendered now and kept with the result.
  std::string cached_job_plot(const Job& job, const JobResult& result) const;
  HttpResponse cancel_job(const HttpRequest& request);

  // The pieces jobs and sweeps share; `resource` is the document of a job of the kind.
  using JobResource = std::function<nlohmann::json(const Job&)>;
  // 202 with the queued job and its Location, or 429 when the queue or the caller's share of it
  // is full.
  HttpResponse queue_job(const HttpRequest& request, const nlohmann::json& document, JobKind kind,
                         const JobResource& resource);
  HttpResponse list_jobs_of_kind(const HttpRequest& request, JobKind kind,
                                 const JobResource& resource) const;
  HttpResponse cancel_job_of_kind(const HttpRequest& request, JobKind kind,
                                  const JobResource& resource);
  // The stored JSON result of a succeeded job of `kind`, with its ETag (304 on a match).
  HttpResponse json_result(const HttpRequest& request, JobKind kind) const;
  // The sweep routes (sweep_routes.cpp): POST and GET /v1/sweeps, GET and DELETE
  // /v1/sweeps/{id}, GET /v1/sweeps/{id}/result; `route` adds a route answering request errors.
  void add_sweep_routes(
      const std::function<void(const std::string&, const std::string&, HttpHandler)>& route);
  // The sweep resource; its statistics so far are reduced only when `with_statistics`.
  nlohmann::json sweep_document(const Job& job, bool with_statistics) const;
  // The HTML pages (report_routes.cpp): GET /, /v1/jobs/{id}/report.html,
  // /v1/fits/{id}/report.html.
  HttpResponse index_page(const HttpRequest& request) const;
  HttpResponse get_job_report(const HttpRequest& request) const;
  HttpResponse get_fit_report(const HttpRequest& request) const;
  HttpResponse health() const;
  HttpResponse metrics();

  // The job `id` of `kind` if the caller of `request` may see it: its owner or an admin.
  std::optional<Job> visible_job(const HttpRequest& request, const std::string& id,
                                 JobKind kind = JobKind::kMarch) const;
  // The jobs of `kind` the caller of `request` may see, newest first.
  Page<Job> visible_jobs(const HttpRequest& request, const std::optional<std::string>& cursor,
                         int limit, JobKind kind = JobKind::kMarch) const;
  // The stored result of a succeeded job of `kind` the caller may see, or the 404/409 problem to
  // answer instead.
  struct FinishedResult;
  FinishedResult finished_result(const HttpRequest& request, JobKind kind = JobKind::kMarch) const;

  AppOptions options_;
  const SchemaValidator& schemas_;
  std::unique_ptr<Store> store_;
  std::unique_ptr<JobRunner> runner_;
  HttpServer server_;
  ComputeSlots computations_;
  std::unique_ptr<CallerShares> computations_by_token_;  // with tokens only
  std::mutex submission_mutex_;  // makes counting the queue and queueing one step
  bool running_ = false;
};

}  // namespace indicial::service
