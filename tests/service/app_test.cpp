// The routes of the Application on fake operations: status codes, headers and documents.
#include "app.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "app_fixture.h"
#include "job_runner.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

std::string header(const HttpResponse& response, const std::string& name) {
  return find_header(response.headers, name).value_or("");
}

Json body_of(const HttpResponse& response) { return Json::parse(response.body); }

bool has_status(const Json& job, const std::string& status) { return job["status"] == status; }

// Submits a job and returns its id.
std::string submit(const Application& app, const Json& request = job_request()) {
  const HttpResponse response = call(app, "POST", "/v1/jobs", request.dump());
  REQUIRE(response.status == 202);
  return body_of(response)["id"];
}

}  // namespace

TEST_CASE("POST /v1/coefficients answers the operation's document with 200", "[app]") {
  RunningApp running;
  const HttpResponse response =
      call(running.app, "POST", "/v1/coefficients", coefficients_request().dump());
  CHECK(response.status == 200);
  CHECK(response.content_type == "application/json");
  CHECK(body_of(response)["rows"].size() == 4 * 3);  // 4 IBPAs x 3 reduced frequencies
}

TEST_CASE("a fit is created with 201 and Location, then served from the cache with 200", "[app]") {
  RunningApp running;
  const HttpResponse created = call(running.app, "POST", "/v1/fits", fit_request().dump());
  REQUIRE(created.status == 201);
  const std::string id = body_of(created)["id"];
  CHECK(header(created, "X-Cache") == "miss");
  CHECK(header(created, "Location") == "/v1/fits/" + id);
  CHECK(body_of(created)["cache"] == "miss");

  const HttpResponse again = call(running.app, "POST", "/v1/fits", fit_request().dump());
  CHECK(again.status == 200);
  CHECK(header(again, "X-Cache") == "hit");
  CHECK(header(again, "Location") == "/v1/fits/" + id);
  CHECK(body_of(again)["cache"] == "hit");

  Metrics& metrics = running.app.server().metrics();
  CHECK(metrics.value("indicial_fit_cache_requests_total", {{"result", "miss"}}) == 1);
  CHECK(metrics.value("indicial_fit_cache_requests_total", {{"result", "hit"}}) == 1);
}

TEST_CASE("a stored fit carries a strong ETag that If-None-Match turns into 304", "[app]") {
  RunningApp running;
  const std::string id = body_of(call(running.app, "POST", "/v1/fits", fit_request().dump()))["id"];

  const HttpResponse fit = call(running.app, "GET", "/v1/fits/" + id);
  REQUIRE(fit.status == 200);
  CHECK(body_of(fit)["cache"] == "hit");
  CHECK(header(fit, "X-Cache") == "hit");
  const std::string etag = header(fit, "ETag");
  REQUIRE(etag.size() == 34);
  CHECK(etag.front() == '"');
  CHECK(etag.back() == '"');

  const auto get_if_none_match = [&](const std::string& target, const std::string& tags) {
    return call(running.app, "GET", target, "", {{"If-None-Match", tags}});
  };
  const HttpResponse unchanged = get_if_none_match("/v1/fits/" + id, etag);
  CHECK(unchanged.status == 304);
  CHECK(unchanged.body.empty());
  CHECK(header(unchanged, "ETag") == etag);
  CHECK(get_if_none_match("/v1/fits/" + id, "\"other\", W/" + etag).status == 304);
  CHECK(get_if_none_match("/v1/fits/" + id, "*").status == 304);
  CHECK(get_if_none_match("/v1/fits/" + id, "\"other\"").status == 200);

  const HttpResponse plot = call(running.app, "GET", "/v1/fits/" + id + "/plot.svg");
  REQUIRE(plot.status == 200);
  CHECK(plot.content_type == "image/svg+xml");
  CHECK(plot.body.rfind("<svg", 0) == 0);
  const std::string plot_etag = header(plot, "ETag");
  CHECK(plot_etag != etag);
  CHECK(get_if_none_match("/v1/fits/" + id + "/plot.svg", plot_etag).status == 304);

  CHECK(call(running.app, "GET", "/v1/fits/0123456789abcdef").status == 404);
  CHECK(call(running.app, "GET", "/v1/fits/0123456789abcdef/plot.svg").status == 404);
}

TEST_CASE("the pages of GET /v1/fits list every stored fit once, newest first", "[app]") {
  RunningApp running;
  std::vector<std::string> created;
  for (int blades = 1; blades <= 7; ++blades) {
    created.push_back(
        body_of(call(running.app, "POST", "/v1/fits", fit_request(blades).dump()))["id"]);
  }
  std::vector<std::string> listed;
  std::string cursor;
  int pages = 0;
  do {
    const HttpResponse page =
        call(running.app, "GET", "/v1/fits?limit=3" + (cursor.empty() ? "" : "&cursor=" + cursor));
    REQUIRE(page.status == 200);
    const Json document = body_of(page);
    for (const Json& item : document["items"]) {
      listed.push_back(item["id"]);
      CHECK(item.contains("created"));
      CHECK(item["cascade"]["elastic_axis"] == 0.0);
      CHECK(item["ibpa_deg"].size() == item["blades"].get<std::size_t>());
      CHECK(item["fit"]["samples"] == 101);
      CHECK_FALSE(item.contains("ibpas"));
    }
    cursor = document["next_cursor"].is_null() ? "" : document["next_cursor"].get<std::string>();
    ++pages;
  } while (!cursor.empty() && pages < 10);
  CHECK(pages == 3);
  CHECK(listed == std::vector<std::string>(created.rbegin(), created.rend()));

  CHECK(body_of(call(running.app, "GET", "/v1/fits"))["items"].size() == 7);
  for (const char* bad : {"limit=0", "limit=101", "limit=abc", "limit="}) {
    const HttpResponse rejected = call(running.app, "GET", std::string("/v1/fits?") + bad);
    CHECK(rejected.status == 422);
    CHECK(rejected.content_type == "application/problem+json");
  }
  const HttpResponse forged = call(running.app, "GET", "/v1/fits?cursor=zz");
  CHECK(forged.status == 400);
  CHECK(body_of(forged)["errors"][0]["message"].get<std::string>().find("cursor") !=
        std::string::npos);
}

TEST_CASE("a job is accepted with 202 and Location, and its result is served with an ETag",
          "[app]") {
  RunningApp running;
  const HttpResponse accepted = call(running.app, "POST", "/v1/jobs", job_request().dump());
  REQUIRE(accepted.status == 202);
  const Json job = body_of(accepted);
  const std::string id = job["id"];
  CHECK(header(accepted, "Location") == "/v1/jobs/" + id);
  CHECK(job["progress"] == 0.0);
  CHECK(job["phase"].is_null());
  CHECK(job["eta_seconds"].is_null());
  CHECK(job["started"].is_null());
  CHECK(job["links"]["self"] == "/v1/jobs/" + id);
  CHECK(job["links"]["result"] == "/v1/jobs/" + id + "/result");
  CHECK(job["links"]["plot"] == "/v1/jobs/" + id + "/plot.svg");

  const Json done =
      wait_for_job(running.app, id, [](const Json& j) { return has_status(j, "succeeded"); });
  REQUIRE(done["status"] == "succeeded");
  CHECK(done["progress"] == 1.0);
  CHECK(done["phase"].is_null());
  CHECK(done["eta_seconds"].is_null());
  CHECK(done["error"].is_null());
  const HttpResponse status = call(running.app, "GET", "/v1/jobs/" + id);
  CHECK(header(status, "Retry-After").empty());

  const HttpResponse result = call(running.app, "GET", "/v1/jobs/" + id + "/result");
  REQUIRE(result.status == 200);
  CHECK(body_of(result) == fake_job_result(job_request()));
  const std::string etag = header(result, "ETag");
  CHECK(etag == strong_etag(result.body));
  CHECK(call(running.app, "GET", "/v1/jobs/" + id + "/result", "", {{"If-None-Match", etag}})
            .status == 304);

  const HttpResponse plot = call(running.app, "GET", "/v1/jobs/" + id + "/plot.svg");
  REQUIRE(plot.status == 200);
  CHECK(plot.content_type == "image/svg+xml");
  const std::string plot_etag = header(plot, "ETag");
  CHECK_FALSE(plot_etag.empty());
  CHECK(call(running.app, "GET", "/v1/jobs/" + id + "/plot.svg", "", {{"If-None-Match", plot_etag}})
            .status == 304);

  const HttpResponse finished_delete = call(running.app, "DELETE", "/v1/jobs/" + id);
  CHECK(finished_delete.status == 409);
  CHECK(finished_delete.content_type == "application/problem+json");
}

TEST_CASE("an unfinished job says Retry-After and its result and plot are 409 until then",
          "[app]") {
  RunningApp running;
  running.march->hold = true;
  const std::string id = submit(running.app);
  wait_for_job(running.app, id, [](const Json& j) { return has_status(j, "running"); });

  const HttpResponse status = call(running.app, "GET", "/v1/jobs/" + id);
  CHECK(body_of(status)["status"] == "running");
  CHECK(header(status, "Retry-After") == "1");
  // Marching at a measured rate: the phase and a time left.
  const Json marching = wait_for_job(running.app, id, [](const Json& j) {
    return j["phase"] == "marching" && j["eta_seconds"].is_number();
  });
  CHECK(marching["eta_seconds"].get<double>() >= 0.0);
  CHECK(marching["progress"].get<double>() > 0.0);
  for (const std::string suffix : {"/result", "/plot.svg"}) {
    const HttpResponse early = call(running.app, "GET", "/v1/jobs/" + id + suffix);
    CHECK(early.status == 409);
    CHECK(early.content_type == "application/problem+json");
    CHECK(header(early, "Retry-After") == "1");
  }

  const HttpResponse cancelled = call(running.app, "DELETE", "/v1/jobs/" + id);
  REQUIRE(cancelled.status == 200);
  CHECK(body_of(cancelled)["status"] == "cancelled");
  CHECK(call(running.app, "DELETE", "/v1/jobs/" + id).status == 409);
  const HttpResponse never = call(running.app, "GET", "/v1/jobs/" + id + "/result");
  CHECK(never.status == 409);
  CHECK(header(never, "Retry-After").empty());

  CHECK(call(running.app, "DELETE", "/v1/jobs/feedface").status == 404);
  CHECK(call(running.app, "GET", "/v1/jobs/feedface").status == 404);
  CHECK(call(running.app, "GET", "/v1/jobs/feedface/result").status == 404);
  CHECK(call(running.app, "GET", "/v1/jobs/feedface/plot.svg").status == 404);
}

TEST_CASE("a queued job can be cancelled before a worker claims it", "[app]") {
  RunningApp running;
  running.march->hold = true;
  const std::string first = submit(running.app);
  wait_for_job(running.app, first, [](const Json& j) { return has_status(j, "running"); });
  const std::string second = submit(running.app);
  const HttpResponse cancelled = call(running.app, "DELETE", "/v1/jobs/" + second);
  CHECK(cancelled.status == 200);
  CHECK(body_of(cancelled)["started"].is_null());
  CHECK(body_of(cancelled)["finished"].is_string());
}

TEST_CASE("a march that fails leaves the job failed with the reason", "[app]") {
  RunningApp running;
  running.march->fail = true;
  const std::string id = submit(running.app);
  const Json job =
      wait_for_job(running.app, id, [](const Json& j) { return has_status(j, "failed"); });
  REQUIRE(job["status"] == "failed");
  CHECK(job["error"] == "/structure/mass: the fake march refuses this rotor");
  CHECK(job["finished"].is_string());
}

TEST_CASE("POST /v1/jobs answers 429 with Retry-After while the queue is full", "[app]") {
  RunningApp running([](AppOptions& options) { options.limits.max_queued_jobs = 2; });
  running.march->hold = true;
  const std::string first = submit(running.app);
  wait_for_job(running.app, first, [](const Json& j) { return has_status(j, "running"); });
  submit(running.app);
  const std::string third = submit(running.app);
  const HttpResponse full = call(running.app, "POST", "/v1/jobs", job_request().dump());
  CHECK(full.status == 429);
  CHECK(full.content_type == "application/problem+json");
  CHECK(header(full, "Retry-After") == "1");
  CHECK(running.app.store().count_jobs_with_status(JobStatus::kQueued) == 2);

  REQUIRE(call(running.app, "DELETE", "/v1/jobs/" + third).status == 200);
  CHECK(call(running.app, "POST", "/v1/jobs", job_request().dump()).status == 202);
}

TEST_CASE("GET /v1/jobs pages every job once, newest first", "[app]") {
  RunningApp running;
  std::vector<std::string> submitted;
  for (int i = 0; i < 5; ++i) submitted.push_back(submit(running.app));
  std::vector<std::string> listed;
  std::string cursor;
  for (int page = 0; page < 10; ++page) {
    const Json document = body_of(
        call(running.app, "GET", "/v1/jobs?limit=2" + (cursor.empty() ? "" : "&cursor=" + cursor)));
    for (const Json& job : document["items"]) listed.push_back(job["id"]);
    if (document["next_cursor"].is_null()) break;
    cursor = document["next_cursor"];
  }
  CHECK(listed == std::vector<std::string>(submitted.rbegin(), submitted.rend()));
  CHECK(call(running.app, "GET", "/v1/jobs?limit=-1").status == 422);
}

TEST_CASE("a request the operation rejects gets its status and pointer", "[app]") {
  RunningApp running([](AppOptions& options) { options.limits.max_blades = 8; });
  Json request = coefficients_request();
  request["blades"] = 9;
  const HttpResponse too_many = call(running.app, "POST", "/v1/coefficients", request.dump());
  CHECK(too_many.status == 422);
  CHECK(body_of(too_many)["errors"][0]["pointer"] == "/blades");

  Json job = job_request();
  job.erase("fit");
  job["fit_id"] = "0123456789abcdef";
  const HttpResponse unknown_fit = call(running.app, "POST", "/v1/jobs", job.dump());
  CHECK(unknown_fit.status == 404);
  CHECK(body_of(unknown_fit)["errors"][0]["pointer"] == "/fit_id");
  Json stability = stability_request();
  stability["fit_id"] = "0123456789abcdef";
  CHECK(call(running.app, "POST", "/v1/stability", stability.dump()).status == 404);
  CHECK(running.app.store().count_jobs_with_status(JobStatus::kQueued) == 0);
}

TEST_CASE("a schema violation is answered 422 before the operation runs", "[app]") {
  RunningApp running;
  Json job = job_request();
  job["time"]["steps"] = 0;
  job["flow"]["velocity"] = -1;
  const HttpResponse rejected = call(running.app, "POST", "/v1/jobs", job.dump());
  CHECK(rejected.status == 422);
  const Json problem = body_of(rejected);
  std::set<std::string> pointers;
  for (const Json& error : problem["errors"]) pointers.insert(error["pointer"]);
  CHECK(pointers == std::set<std::string>{"/flow/velocity", "/time/steps"});
  CHECK(running.march->started == 0);
  CHECK(body_of(call(running.app, "GET", "/v1/jobs"))["items"].empty());
}

TEST_CASE("the operations routes report health, limits, the OpenAPI document and metrics",
          "[app]") {
  RunningApp running([](AppOptions& options) { options.limits.max_steps = 1234; });
  const HttpResponse health = call(running.app, "GET", "/v1/health");
  CHECK(health.status == 200);
  CHECK(body_of(health) ==
        Json{{"status", "ok"}, {"database", "ok"}, {"version", INDICIAL_VERSION}});
  CHECK(body_of(call(running.app, "GET", "/v1/limits"))["max_steps"] == 1234);
  CHECK(body_of(call(running.app, "GET", "/v1/openapi.json")) ==
        SchemaValidator::published().document());

  httplib::Client client = running.client();
  REQUIRE(client.Get("/v1/health"));
  // A request is counted once its response is written, so its client may read the response
  // before the count: wait (generously) for it.
  const std::string counted =
      "indicial_http_requests_total{method=\"GET\",route=\"/v1/health\",status=\"200\"} 1";
  httplib::Result metrics = client.Get("/metrics");
  for (int attempt = 0;
       attempt < 1000 && metrics && metrics->body.find(counted) == std::string::npos; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    metrics = client.Get("/metrics");
  }
  REQUIRE(metrics);
  CHECK(metrics->status == 200);
  CHECK(metrics->get_header_value("Content-Type") == "text/plain; version=0.0.4");
  for (const char* line :
       {"indicial_http_requests_total{method=\"GET\",route=\"/v1/health\",status=\"200\"} 1",
        "indicial_jobs_queued 0", "indicial_jobs_running 0",
        "indicial_fit_cache_requests_total{result=\"hit\"} 0",
        "indicial_http_request_duration_seconds_count{route=\"/v1/health\"} 1"}) {
    CHECK(metrics->body.find(line) != std::string::npos);
  }
}

TEST_CASE("over HTTP: 404, 405 with Allow, 415 and 413 are problem documents", "[app]") {
  RunningApp running([](AppOptions& options) { options.limits.max_body_bytes = 4096; });
  httplib::Client client = running.client();

  const httplib::Result missing = client.Get("/v1/nothing");
  REQUIRE(missing);
  CHECK(missing->status == 404);
  CHECK(missing->get_header_value("Content-Type") == "application/problem+json");

  const httplib::Result wrong_method = client.Put("/v1/fits", "{}", "application/json");
  REQUIRE(wrong_method);
  CHECK(wrong_method->status == 405);
  CHECK(wrong_method->get_header_value("Allow") == "GET, HEAD, POST, OPTIONS");

  const httplib::Result text =
      client.Post("/v1/coefficients", coefficients_request().dump(), "text/plain");
  REQUIRE(text);
  CHECK(text->status == 415);
  CHECK(text->get_header_value("Content-Type") == "application/problem+json");

  const httplib::Result large =
      client.Post("/v1/coefficients", std::string(5000, ' ') + "{}", "application/json");
  REQUIRE(large);
  CHECK(large->status == 413);
  CHECK(large->get_header_value("Content-Type") == "application/problem+json");

  httplib::Client fresh = running.client();
  const httplib::Result fit =
      fresh.Post("/v1/fits", fit_request().dump(), "application/json; charset=utf-8");
  REQUIRE(fit);
  CHECK(fit->status == 201);
  CHECK(fit->get_header_value("X-Cache") == "miss");
  CHECK(fit->get_header_value("Location").rfind("/v1/fits/", 0) == 0);
}

TEST_CASE("http_get_status gives the status of a GET, or nothing when nobody answers", "[app]") {
  RunningApp running;
  const std::string base = "http://127.0.0.1:" + std::to_string(running.port);
  CHECK(http_get_status(base + "/v1/health", std::chrono::seconds(2)) == 200);
  CHECK(http_get_status(base + "/v1/nothing", std::chrono::seconds(2)) == 404);
  CHECK(http_get_status(base, std::chrono::seconds(2)) == 200);  // the index page
  CHECK_FALSE(http_get_status("https://127.0.0.1:1/v1/health", std::chrono::seconds(1)));
  CHECK_FALSE(http_get_status("127.0.0.1/v1/health", std::chrono::seconds(1)));
  running.app.stop();
  CHECK_FALSE(http_get_status(base + "/v1/health", std::chrono::milliseconds(500)));
}

TEST_CASE("a listed fit shows the stored fit's identity, geometry and settings", "[app]") {
  RunningApp running;
  for (int blades = 1; blades <= 3; ++blades) {
    call(running.app, "POST", "/v1/fits", fit_request(blades).dump());
  }
  const Json items = body_of(call(running.app, "GET", "/v1/fits"))["items"];
  REQUIRE(items.size() == 3);
  for (const Json& item : items) {
    const Json stored =
        body_of(call(running.app, "GET", "/v1/fits/" + item["id"].get<std::string>()));
    Json expected = {{"id", stored["id"]},
                     {"created", item["created"]},
                     {"cascade", stored["cascade"]},
                     {"ibpa_deg", stored["ibpa_deg"]},
                     {"fit", stored["fit"]}};
    if (stored.contains("blades")) expected["blades"] = stored["blades"];
    CHECK(item == expected);
  }
}
