#include "app.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "access_policy.h"
#include "coefficients_request.h"
#include "content_negotiation.h"
#include "digests.h"
#include "fit_service.h"
#include "flutter_report.h"
#include "flutter_request.h"
#include "forced_response_request.h"
#include "forces_request.h"
#include "html_page.h"
#include "ids.h"
#include "job_document.h"
#include "job_request.h"
#include "mode_plots.h"
#include "plots.h"
#include "problem.h"
#include "result_tables.h"
#include "stability_report.h"
#include "stability_request.h"
#include "sweep_job.h"
#include "utc_time.h"

namespace indicial::service {
namespace {

using Json = nlohmann::json;

constexpr int kDefaultPageSize = 20;
constexpr int kMaxPageSize = 100;
constexpr int kStoreRetryAfterS = 10;  // Retry-After of a write the database cannot take now

HttpResponse with_header(HttpResponse response, const std::string& name, const std::string& value) {
  response.headers.emplace(name, value);
  return response;
}

// RFC 9110 section 13.1.2: If-None-Match holds "*" or a list of entity tags, compared weakly.
bool matches_if_none_match(const HttpRequest& request, const std::string& etag) {
  const std::optional<std::string> header = request.header("If-None-Match");
  if (!header) return false;
  const auto opaque = [](std::string_view tag) {
    return tag.substr(0, 2) == "W/" ? tag.substr(2) : tag;
  };
  std::string_view list = *header;
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    std::string_view tag = list.substr(0, comma);
    const std::size_t first = tag.find_first_not_of(" \t");
    tag = first == std::string_view::npos ? std::string_view() : tag.substr(first);
    tag = tag.substr(0, tag.find_last_not_of(" \t") + 1);
    if (tag == "*" || (!tag.empty() && opaque(tag) == opaque(etag))) return true;
    list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 1);
  }
  return false;
}

// 200 with `body` and its ETag, or 304 when the client holds that representation already.
HttpResponse conditional(const HttpRequest& request, const std::string& etag,
                         const std::function<HttpResponse()>& representation) {
  if (matches_if_none_match(request, etag)) {
    HttpResponse not_modified;
    not_modified.status = 304;
    return with_header(std::move(not_modified), "ETag", etag);
  }
  return with_header(representation(), "ETag", etag);
}

HttpResponse svg_response(std::string svg) {
  HttpResponse response;
  response.content_type = "image/svg+xml";
  response.body = std::move(svg);
  return response;
}

struct PageRequest {
  std::optional<std::string> cursor;
  int limit = kDefaultPageSize;
};

// ?cursor=...&limit=N with 1 <= N <= 100.
PageRequest page_request(const HttpRequest& request) {
  PageRequest page;
  page.cursor = request.query("cursor");
  if (const std::optional<std::string> limit = request.query("limit")) {
    const bool digits =
        !limit->empty() && limit->size() <= 3 &&
        std::all_of(limit->begin(), limit->end(), [](unsigned char c) { return std::isdigit(c); });
    page.limit = digits ? std::stoi(*limit) : 0;
    if (page.limit < 1 || page.limit > kMaxPageSize) {
      throw RequestError(422, "Invalid query",
                         {{"", "query parameter limit must be an integer from 1 to " +
                                   std::to_string(kMaxPageSize)}});
    }
  }
  return page;
}

// ?forces=true|false of GET /v1/jobs/{id}/plot.svg (default false).
JobPlotOptions job_plot_options(const HttpRequest& request) {
  JobPlotOptions options;
  if (const std::optional<std::string> forces = request.query("forces")) {
    if (*forces != "true" && *forces != "false") {
      throw RequestError(422, "Invalid query",
                         {{"", "query parameter forces must be true or false"}});
    }
    options.forces = *forces == "true";
  }
  return options;
}

template <class Item, class ToJson>
HttpResponse page_response(const Page<Item>& page, const ToJson& to_json) {
  Json items = Json::array();
  for (const Item& item : page.items) {
    if (std::optional<Json> document = to_json(item)) items.push_back(std::move(*document));
  }
  return json_response(
      200, {{"items", std::move(items)},
            {"next_cursor", page.next_cursor.empty() ? Json(nullptr) : Json(page.next_cursor)}});
}

// A list page, or 400 for a cursor the list did not hand out.
template <class Item, class ToJson>
HttpResponse list_page(const HttpRequest& request,
                       const std::function<Page<Item>(const PageRequest&)>& list,
                       const ToJson& to_json) {
  const PageRequest page = page_request(request);
  try {
    return page_response(list(page), to_json);
  } catch (const InvalidCursor& error) {
    throw RequestError(400, "Invalid query",
                       {{"", std::string("query parameter ") + error.what()}});
  }
}

// "job" or "sweep", as problem details name a job of the kind.
std::string kind_noun(JobKind kind) { return kind == JobKind::kSweep ? "sweep" : "job"; }

std::string capitalised(std::string word) {
  if (!word.empty()) word[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(word[0])));
  return word;
}

// A fit as listed: its identity, geometry and settings without the fitted terms.
Json fit_summary(const FitSummary& fit) {
  Json summary = {{"id", fit.id}, {"created", fit.created}};
  for (const auto& [name, field] :
       {std::pair{"cascade", &fit.cascade}, std::pair{"ibpa_deg", &fit.ibpa_deg},
        std::pair{"fit", &fit.fit}, std::pair{"blades", &fit.blades}}) {
    if (*field) summary[name] = Json::parse(**field);
  }
  return summary;
}

// Counts POST /v1/fits answered from the cache ("hit") or computed ("miss").
void count_fit_request(Metrics& metrics, const std::string& cache, double amount) {
  metrics.increment_counter("indicial_fit_cache_requests_total",
                            "POST /v1/fits answered from the cache (hit) or computed (miss).",
                            {{"result", cache}}, amount);
}

void count_abandoned_computations(Metrics& metrics, double amount) {
  metrics.increment_counter(
      "indicial_computations_abandoned_total",
      "Synchronous computations stopped because their client closed its connection.", {}, amount);
}

// The representations of GET /v1/jobs/{id}/result, the default first.
const std::vector<std::string> kResultMediaTypes = {"application/json", "text/csv",
                                                    "application/x-npz"};

// The representations of POST /v1/stability and of POST /v1/flutter, the default first.
const std::vector<std::string> kModeMediaTypes = {"application/json", "image/svg+xml", "text/html"};

// 406 naming the media types the resource offers.
HttpResponse not_acceptable(const std::vector<std::string>& offered) {
  std::string list;
  for (const std::string& type : offered) list += (list.empty() ? "" : ", ") + type;
  Json problem = problem_document(
      406, "", "This resource is offered as " + list + "; the request's Accept header takes none.");
  problem["offered"] = offered;
  HttpResponse response = json_response(406, problem);
  response.content_type = kProblemContentType;
  return with_header(std::move(response), "Vary", "Accept");
}

HttpResponse not_found(const std::string& what) {
  return problem_response(404, "There is no " + what + ".");
}

// 507 when the database has no room for a write, else 503; both say when to try again.
HttpResponse store_unavailable_problem(const StoreUnavailable& error) {
  const bool full = error.reason() == StoreUnavailable::Reason::kFull;
  return with_header(
      problem_response(full ? 507 : 503, full ? "The database has no room for this write now."
                                              : "The database cannot take this write now."),
      "Retry-After", std::to_string(kStoreRetryAfterS));
}

// Turns the RequestError of a rejected request, and a write the store cannot take now, into
// its problem response.
HttpHandler answering_request_errors(HttpHandler handler) {
  return [handler = std::move(handler)](const HttpRequest& request) {
    try {
      return handler(request);
    } catch (const RequestError& error) {
      return problem_response(error);
    } catch (const StoreUnavailable& error) {
      return store_unavailable_problem(error);
    }
  };
}

// Runs a job's march; a failure that is not the request's (RequestError) is written to `log` with
// an incident id, and the job fails with a message naming only that id: what the library or the
// database said (std::bad_alloc, "SQLite: ...") is for the operator, not for clients.
template <typename March>
auto without_internal_text(std::ostream* log, March march) -> decltype(march()) {
  try {
    return march();
  } catch (const RequestError&) {
    throw;
  } catch (const std::exception& error) {
    const std::string incident = new_job_id();
    if (log != nullptr) {
      const Json line = {{"time", rfc3339_utc(std::chrono::system_clock::now())},
                         {"level", "error"},
                         {"incident", incident},
                         {"message", std::string("job march failed: ") + error.what()}};
      *log << line.dump(-1, ' ', false, Json::error_handler_t::replace) << std::endl;
    }
    throw std::runtime_error(
        "the job could not be computed because of an internal failure, "
        "logged as incident " +
        incident);
  }
}

}  // namespace

struct Application::FinishedResult {
  std::optional<Job> job;
  std::optional<JobResult> result;
  HttpResponse problem;  // when there is no result
};

Application::Application(AppOptions options, const SchemaValidator& schemas, JobFunction march)
    : options_(std::move(options)),
      schemas_(schemas),
      store_(Store::open(options_.database, options_.store)),
      server_([this] {
        ServerOptions server = options_.server;
        server.max_body_bytes = static_cast<std::size_t>(options_.limits.max_body_bytes);
        return server;
      }()),
      computations_(options_.max_running_computations, options_.max_waiting_computations) {
  if (!march) {
    march = [this](const Json& request, const JobProgress& progress) {
      return job_result_document(request, options_.limits, store_.get(), progress);
    };
  }
  JobFunction guarded = [this, march = std::move(march)](const Json& request,
                                                         const JobProgress& progress) {
    return without_internal_text(options_.runner.log, [&] { return march(request, progress); });
  };
  JobKindFunction sweep = [this](const Job& job, const JobProgress& progress) {
    return without_internal_text(options_.runner.log, [&] {
      return run_sweep_job(job, *store_, options_.limits, progress);
    });
  };
  runner_ =
      std::make_unique<JobRunner>(*store_, std::move(guarded), options_.runner, std::move(sweep));
  if (options_.tokens) {
    const std::size_t total_computations =
        options_.max_running_computations + options_.max_waiting_computations;
    computations_by_token_ = std::make_unique<CallerShares>(
        options_.max_computations_per_token > 0 ? options_.max_computations_per_token
                                                : std::max<std::size_t>(1, total_computations / 2));
    if (options_.max_queued_jobs_per_token <= 0) {
      options_.max_queued_jobs_per_token =
          std::max<std::int64_t>(1, options_.limits.max_queued_jobs / 2);
    }
    server_.set_gate([policy = AccessPolicy(*options_.tokens, options_.metrics_need_admin)](
                         HttpRequest& request) { return policy.admit(request); });
  }
  for (const char* cache : {"hit", "miss"}) count_fit_request(server_.metrics(), cache, 0.0);
  count_abandoned_computations(server_.metrics(), 0.0);
  add_routes();
}

Application::~Application() { stop(); }

int Application::start() {
  runner_->start();
  try {
    server_.start();
  } catch (...) {
    runner_->stop();
    throw;
  }
  running_ = true;
  return server_.port();
}

void Application::stop() {
  if (!running_) return;
  server_.stop();
  runner_->stop();
  running_ = false;
}

void Application::add_document_route(
    const std::string& pattern,
    std::function<HttpResponse(const HttpRequest&, const Json&)> answer) {
  request_schema_name(schemas_.document(), pattern);  // throws now if the route has no schema
  server_.add_route("POST", pattern,
                    answering_request_errors([this, pattern, answer](const HttpRequest& request) {
                      return answer(request, read_document(request, pattern));
                    }));
}

void Application::add_computation_route(const std::string& pattern,
                                        std::function<HttpResponse(const Json&)> answer) {
  add_computation_route(pattern,
                        [answer = std::move(answer)](const Json& request, const AbandonCheck&) {
                          return answer(request);
                        });
}

void Application::add_computation_route(
    const std::string& pattern,
    std::function<HttpResponse(const Json&, const AbandonCheck&)> answer) {
  server_.add_route("POST", pattern,
                    computation_handler(pattern, [answer = std::move(answer)](
                                                     const HttpRequest&, const Json& document,
                                                     const AbandonCheck& client_gone) {
                      return answer(document, client_gone);
                    }));
}

void Application::add_negotiated_computation_route(
    const std::string& pattern, std::vector<std::string> offers,
    std::function<HttpResponse(const Json&, const std::string&)> answer) {
  const auto picked = [offers](const HttpRequest& request) {
    return negotiate_media_type(request.header("Accept"), offers);
  };
  const HttpHandler computation = computation_handler(
      pattern, [picked, answer = std::move(answer)](const HttpRequest& request,
                                                    const Json& document, const AbandonCheck&) {
        return answer(document, *picked(request));
      });
  server_.add_route("POST", pattern, [picked, offers, computation](const HttpRequest& request) {
    if (!picked(request)) return not_acceptable(offers);
    return with_header(computation(request), "Vary", "Accept");
  });
}

HttpHandler Application::computation_handler(
    const std::string& pattern,
    std::function<HttpResponse(const HttpRequest&, const Json&, const AbandonCheck&)> answer) {
  request_schema_name(schemas_.document(), pattern);  // throws now if the route has no schema
  return answering_request_errors([this, pattern, answer](const HttpRequest& request) {
    const Json document = read_document(request, pattern);
    const std::optional<CallerShares::Share> share =
        computations_by_token_ ? computations_by_token_->take(request.caller.name) : std::nullopt;
    if (computations_by_token_ && !share) {
      return with_header(
          problem_response(429, "The token " + request.caller.name + " has " +
                                    std::to_string(computations_by_token_->limit()) +
                                    " computations running or waiting, its share; try again "
                                    "later."),
          "Retry-After", std::to_string(options_.retry_after_s));
    }
    const std::optional<ComputeSlots::Turn> turn = computations_.acquire(request.client_gone);
    if (!turn) {
      return with_header(
          problem_response(
              503, "The service is busy: " + std::to_string(computations_.running_limit()) +
                       " computations run and " + std::to_string(computations_.waiting_limit()) +
                       " wait; try again later."),
          "Retry-After", std::to_string(options_.retry_after_s));
    }
    if (options_.computation_started) options_.computation_started();
    try {
      return answer(request, document, request.client_gone);
    } catch (const ComputationAbandoned&) {
      count_abandoned_computations(server_.metrics(), 1.0);
      return problem_response(503,
                              "The client closed its connection; the computation "
                              "was abandoned.");
    }
  });
}

Json Application::read_document(const HttpRequest& request, const std::string& route) const {
  const std::string type = request.content_type();
  if (type != "application/json") {
    throw RequestError(
        415, "Unsupported Media Type",
        {{"", "the body must be application/json" +
                  (type.empty() ? std::string(" (no Content-Type was sent)") : ", not " + type)}});
  }
  if (static_cast<std::int64_t>(request.body.size()) > options_.limits.max_body_bytes) {
    throw RequestError(413, "Content Too Large",
                       {{"", "the body exceeds the limit of " +
                                 std::to_string(options_.limits.max_body_bytes) + " bytes"}});
  }
  return read_request_document(request.body, schemas_, route);
}

void Application::add_routes() {
  const Limits& limits = options_.limits;
  add_computation_route(
      "/v1/coefficients", [&limits](const Json& request, const AbandonCheck& client_gone) {
        return json_response(200, coefficients_document(request, limits, client_gone));
      });
  add_computation_route("/v1/fits", [this](const Json& request) { return create_fit(request); });
  add_document_route("/v1/jobs", [this](const HttpRequest& request, const Json& document) {
    return submit_job(request, document);
  });
  // JSON, or the picture, or the page of the same document.
  const auto stability = [this, &limits](const Json& request, const std::string& type) {
    const Json document = stability_document(request, limits, store_.get());
    if (type == "image/svg+xml") return svg_response(stability_plot_svg(document, request));
    if (type == "text/html") {
      return html_response(
          stability_report_html(document, request, stability_plot_svg(document, request)));
    }
    return json_response(200, document);
  };
  add_negotiated_computation_route("/v1/stability", kModeMediaTypes, stability);
  const auto flutter = [this, &limits](const Json& request, const std::string& type) {
    const Json document = flutter_document(request, limits, store_.get());
    if (type == "image/svg+xml") return svg_response(flutter_plot_svg(document, request));
    if (type == "text/html") {
      return html_response(
          flutter_report_html(document, request, flutter_plot_svg(document, request)));
    }
    return json_response(200, document);
  };
  add_negotiated_computation_route("/v1/flutter", kModeMediaTypes, flutter);
  add_computation_route("/v1/forced-response", [this, &limits](const Json& request) {
    return json_response(200, forced_response_document(request, limits, store_.get()));
  });
  add_computation_route("/v1/forces", [this, &limits](const Json& request) {
    return json_response(200, forces_document(request, limits, store_.get()));
  });

  const auto route = [this](const std::string& method, const std::string& pattern,
                            HttpHandler handler) {
    server_.add_route(method, pattern, answering_request_errors(std::move(handler)));
  };
  route("GET", "/v1/fits", [this](const HttpRequest& request) { return list_fits(request); });
  route("GET", "/v1/fits/{id}", [this](const HttpRequest& request) { return get_fit(request); });
  route("GET", "/v1/fits/{id}/plot.svg",
        [this](const HttpRequest& request) { return get_fit_plot(request); });
  route("GET", "/v1/jobs", [this](const HttpRequest& request) { return list_jobs(request); });
  route("GET", "/v1/jobs/{id}", [this](const HttpRequest& request) { return get_job(request); });
  route("DELETE", "/v1/jobs/{id}",
        [this](const HttpRequest& request) { return cancel_job(request); });
  route("GET", "/v1/jobs/{id}/result",
        [this](const HttpRequest& request) { return get_job_result(request); });
  route("GET", "/v1/jobs/{id}/plot.svg",
        [this](const HttpRequest& request) { return get_job_plot(request); });
  add_sweep_routes(route);
  route("GET", "/v1/health", [this](const HttpRequest&) { return health(); });
  route("GET", "/v1/limits", [this, &limits](const HttpRequest&) {
    return json_response(
        200, {{"max_blades", limits.max_blades},
              {"max_steps", limits.max_steps},
              {"max_output_values", limits.max_output_values},
              {"max_body_bytes", limits.max_body_bytes},
              {"max_queued_jobs", limits.max_queued_jobs},
              {"max_frequencies", limits.max_frequencies},
              {"max_compressible_coefficient_rows", limits.max_compressible_coefficient_rows},
              {"max_running_computations", computations_.running_limit()},
              {"max_waiting_computations", computations_.waiting_limit()}});
  });
  route("GET", "/v1/openapi.json",
        [this](const HttpRequest&) { return json_response(200, schemas_.document()); });
  route("GET", "/metrics", [this](const HttpRequest&) { return metrics(); });
  route("GET", "/", [this](const HttpRequest& request) { return index_page(request); });
  route("GET", "/v1/jobs/{id}/report.html",
        [this](const HttpRequest& request) { return get_job_report(request); });
  route("GET", "/v1/fits/{id}/report.html",
        [this](const HttpRequest& request) { return get_fit_report(request); });
}

// --- fits -----------------------------------------------------------------------------------

HttpResponse Application::create_fit(const Json& request) {
  const FitOutcome outcome = fit_document(request, options_.limits, store_.get());
  const std::string cache = outcome.hit ? "hit" : "miss";
  count_fit_request(server_.metrics(), cache, 1.0);
  HttpResponse response = json_response(outcome.hit ? 200 : 201, outcome.document);
  response.headers.emplace("X-Cache", cache);
  response.headers.emplace("Location", "/v1/fits/" + outcome.document.at("id").get<std::string>());
  return response;
}

HttpResponse Application::list_fits(const HttpRequest& request) const {
  return list_page<FitSummary>(
      request,
      [this](const PageRequest& page) { return store_->list_fits(page.cursor, page.limit); },
      [](const FitSummary& summary) -> std::optional<Json> { return fit_summary(summary); });
}

HttpResponse Application::get_fit(const HttpRequest& request) const {
  const std::string id = request.path_param("id");
  const std::optional<Json> fit = stored_fit_document(*store_, id);
  if (!fit) return not_found("fit " + id);
  HttpResponse response = json_response(200, *fit);
  response.headers.emplace("X-Cache", "hit");
  const std::string etag = strong_etag(response.body);
  return conditional(request, etag, [&] { return response; });
}

HttpResponse Application::get_fit_plot(const HttpRequest& request) const {
  const std::string id = request.path_param("id");
  const std::optional<Json> fit = stored_fit_document(*store_, id);
  if (!fit) return not_found("fit " + id);
  return conditional(request, strong_etag("plot.svg " + fit->dump()),
                     [&] { return svg_response(fit_plot_svg(*fit)); });
}

// --- jobs -----------------------------------------------------------------------------------

HttpResponse Application::submit_job(const HttpRequest& request, const Json& document) {
  check_job_request(document, options_.limits, store_.get());
  return queue_job(request, document, JobKind::kMarch, job_document);
}

HttpResponse Application::queue_job(const HttpRequest& request, const Json& document, JobKind kind,
                                    const JobResource& resource) {
  const std::string& caller = request.caller.name;
  std::optional<Job> job;
  {
    std::lock_guard lock(submission_mutex_);
    if (options_.tokens && store_->count_jobs_with_status(JobStatus::kQueued, caller) >=
                               options_.max_queued_jobs_per_token) {
      return with_header(
          problem_response(429, "The token " + caller + " has " +
                                    std::to_string(options_.max_queued_jobs_per_token) +
                                    " jobs waiting, its share of the queue; try again later."),
          "Retry-After", std::to_string(options_.retry_after_s));
    }
    if (store_->count_jobs_with_status(JobStatus::kQueued) < options_.limits.max_queued_jobs) {
      job = store_->create_job(new_job_id(), document.dump(),
                               caller.empty() ? std::nullopt : std::optional(caller), kind);
    }
  }
  if (!job) {
    return with_header(problem_response(429, "The job queue is full (" +
                                                 std::to_string(options_.limits.max_queued_jobs) +
                                                 " jobs are waiting); try again later."),
                       "Retry-After", std::to_string(options_.retry_after_s));
  }
  runner_->notify();
  const Json document_of_job = resource(*job);
  HttpResponse response = json_response(202, document_of_job);
  return with_header(std::move(response), "Location",
                     document_of_job.at("links").at("self").get<std::string>());
}

HttpResponse Application::list_jobs(const HttpRequest& request) const {
  return list_jobs_of_kind(request, JobKind::kMarch, job_document);
}

HttpResponse Application::list_jobs_of_kind(const HttpRequest& request, JobKind kind,
                                            const JobResource& resource) const {
  return list_page<Job>(
      request,
      [&](const PageRequest& page) { return visible_jobs(request, page.cursor, page.limit, kind); },
      [&](const Job& job) -> std::optional<Json> { return resource(job); });
}

std::optional<Job> Application::visible_job(const HttpRequest& request, const std::string& id,
                                            JobKind kind) const {
  std::optional<Job> job = store_->get_job(id);
  if (job && job->kind != kind) return std::nullopt;
  if (job && !request.caller.admin && job->owner != request.caller.name) return std::nullopt;
  return job;
}

Page<Job> Application::visible_jobs(const HttpRequest& request,
                                    const std::optional<std::string>& cursor, int limit,
                                    JobKind kind) const {
  return store_->list_jobs(cursor, limit,
                           request.caller.admin ? std::nullopt : std::optional(request.caller.name),
                           kind);
}

HttpResponse Application::get_job(const HttpRequest& request) const {
  const std::string id = request.path_param("id");
  const std::optional<Job> job = visible_job(request, id);
  if (!job) return not_found("job " + id);
  HttpResponse response = json_response(200, job_document(*job));
  if (is_unfinished(job->status)) {
    response.headers.emplace("Retry-After", std::to_string(options_.retry_after_s));
  }
  return response;
}

Application::FinishedResult Application::finished_result(const HttpRequest& request,
                                                         JobKind kind) const {
  const std::string job_id = request.path_param("id");
  const std::string noun = kind_noun(kind);
  const std::optional<Job> job = visible_job(request, job_id, kind);
  if (!job) return {std::nullopt, std::nullopt, not_found(noun + " " + job_id)};
  std::optional<JobResult> result =
      job->status == JobStatus::kSucceeded ? store_->get_result(job_id) : std::nullopt;
  if (result) return {job, std::move(result), {}};
  std::string detail =
      capitalised(noun) + " " + job_id + " is " + std::string(to_string(job->status));
  detail += job->error ? " (" + *job->error + ")." : ".";
  if (is_unfinished(job->status)) {
    detail += " Poll the " + noun + " and try again once it has succeeded.";
  }
  HttpResponse problem = problem_response(409, detail);
  if (is_unfinished(job->status)) {
    problem.headers.emplace("Retry-After", std::to_string(options_.retry_after_s));
  }
  return {job, std::nullopt, std::move(problem)};
}

HttpResponse Application::get_job_result(const HttpRequest& request) const {
  FinishedResult finished = finished_result(request);
  if (!finished.result) return finished.problem;
  const std::optional<std::string> type =
      negotiate_media_type(request.header("Accept"), kResultMediaTypes);
  if (!type) return not_acceptable(kResultMediaTypes);
  const std::string job_id = request.path_param("id");
  JobResult& result = *finished.result;
  // JSON is the stored body; each other representation has a strong ETag of its own.
  const bool json = *type == kResultMediaTypes.front();
  const std::string etag = json ? result.etag : strong_etag(*type + " " + result.etag);
  HttpResponse response = conditional(request, etag, [&] {
    HttpResponse representation;
    if (json) {
      representation.body = std::move(result.body);
      return representation;
    }
    const Json document = Json::parse(result.body);
    const bool csv = *type == "text/csv";
    representation.content_type = csv ? "text/csv; header=present" : *type;
    representation.body = csv ? result_csv(document) : result_npz(document);
    representation.headers.emplace(
        "Content-Disposition", "attachment; filename=\"" + job_id + (csv ? ".csv" : ".npz") + "\"");
    return representation;
  });
  return with_header(std::move(response), "Vary", "Accept");
}

HttpResponse Application::get_job_plot(const HttpRequest& request) const {
  const JobPlotOptions options = job_plot_options(request);
  const FinishedResult finished = finished_result(request);
  if (!finished.result) return finished.problem;
  if (!options.forces) {
    return conditional(request, strong_etag("plot.svg " + finished.result->etag), [&] {
      return svg_response(cached_job_plot(*finished.job, *finished.result));
    });
  }
  // The picture with forces is drawn for each request; only the default one is kept.
  return conditional(request, strong_etag("plot.svg?forces=true " + finished.result->etag), [&] {
    return svg_response(job_plot_svg(Json::parse(finished.result->body),
                                     Json::parse(finished.job->request), options));
  });
}

std::string Application::cached_job_plot(const Job& job, const JobResult& result) const {
  if (result.plot) return *result.plot;
  std::string svg = job_plot_svg(Json::parse(result.body), Json::parse(job.request));
  try {
    store_->store_plot(job.id, svg);
  } catch (const StoreUnavailable&) {
    // Rendered again on the next request, once the database takes writes.
  }
  return svg;
}

HttpResponse Application::cancel_job(const HttpRequest& request) {
  return cancel_job_of_kind(request, JobKind::kMarch, job_document);
}

HttpResponse Application::cancel_job_of_kind(const HttpRequest& request, JobKind kind,
                                             const JobResource& resource) {
  const std::string id = request.path_param("id");
  const std::string noun = kind_noun(kind);
  if (!visible_job(request, id, kind)) return not_found(noun + " " + id);
  const JobTransition transition = store_->cancel_job(id);
  if (!transition.job) return not_found(noun + " " + id);
  if (!transition.changed) {
    return problem_response(409, capitalised(noun) + " " + id + " is " +
                                     std::string(to_string(transition.job->status)) +
                                     "; only queued or running " + noun + "s can be cancelled.");
  }
  runner_->cancel(id);
  return json_response(200, resource(*transition.job));
}

HttpResponse Application::json_result(const HttpRequest& request, JobKind kind) const {
  FinishedResult finished = finished_result(request, kind);
  if (!finished.result) return finished.problem;
  return conditional(request, finished.result->etag, [&] {
    HttpResponse representation;
    representation.body = std::move(finished.result->body);
    return representation;
  });
}

// --- operations -----------------------------------------------------------------------------

// Degraded (503) while the database cannot be read, cannot take a write, or holds back the
// outcome of a finished job.
HttpResponse Application::health() const {
  bool usable = false;
  try {
    usable = store_->ping() && store_->check_writable() && runner_->waiting_outcomes() == 0;
  } catch (const std::exception&) {
    usable = false;
  }
  return json_response(usable ? 200 : 503, {{"status", usable ? "ok" : "degraded"},
                                            {"database", usable ? "ok" : "unavailable"},
                                            {"version", INDICIAL_VERSION}});
}

HttpResponse Application::metrics() {
  Metrics& metrics = server_.metrics();
  metrics.set_gauge("indicial_jobs_queued", "Jobs waiting in the queue of the database.",
                    static_cast<double>(store_->count_jobs_with_status(JobStatus::kQueued)));
  metrics.set_gauge("indicial_jobs_running", "Jobs being marched by this process.",
                    static_cast<double>(runner_->running_jobs()));
  metrics.set_gauge("indicial_computations_running",
                    "Synchronous computations (coefficients, fits, stability, forces) running.",
                    static_cast<double>(computations_.running()));
  metrics.set_gauge("indicial_computations_waiting", "Synchronous computations waiting for a turn.",
                    static_cast<double>(computations_.waiting()));
  HttpResponse response;
  response.content_type = "text/plain; version=0.0.4";
  response.body = metrics.exposition();
  return response;
}

}  // namespace indicial::service
