// API tokens on the routes: 401 without a known token, 403 below the route's role, and jobs
// seen, read and cancelled only by their owner or an admin.
#include <catch2/catch.hpp>
#include <sstream>

#include "app_fixture.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

// Three tokens: two submitters and an admin, plus a reader.
TokenTable team_tokens() {
  return TokenTable::parse(
      sha256_hex("alice-secret") + " alice submit\n" + sha256_hex("bob-secret") + " bob submit\n" +
      sha256_hex("reader-secret") + " reader read\n" + sha256_hex("ops-secret") + " ops admin\n");
}

HttpHeaders bearer(const std::string& token) {
  return {{"Content-Type", "application/json"}, {"Authorization", "Bearer " + token}};
}

struct TokenApp : RunningApp {
  explicit TokenApp(bool metrics_need_admin = false)
      : RunningApp([metrics_need_admin](AppOptions& options) {
          options.tokens = team_tokens();
          options.metrics_need_admin = metrics_need_admin;
        }) {}

  HttpResponse as(const std::string& token, const std::string& method, const std::string& target,
                  const std::string& body = "") const {
    return call(app, method, target, body, bearer(token));
  }

  // Submits a job as `token`; returns its id.
  std::string submit(const std::string& token) const {
    const HttpResponse response = as(token, "POST", "/v1/jobs", job_request().dump());
    REQUIRE(response.status == 202);
    return Json::parse(response.body).at("id").get<std::string>();
  }

  std::vector<std::string> listed(const std::string& token) const {
    const HttpResponse response = as(token, "GET", "/v1/jobs");
    REQUIRE(response.status == 200);
    const Json page = Json::parse(response.body);
    std::vector<std::string> ids;
    for (const Json& job : page.at("items")) ids.push_back(job.at("id"));
    return ids;
  }
};

void check_unauthenticated(const HttpResponse& response) {
  CHECK(response.status == 401);
  CHECK(response.content_type == "application/problem+json");
  CHECK(find_header(response.headers, "WWW-Authenticate") ==
        std::optional<std::string>("Bearer realm=\"indicial\""));
  CHECK(Json::parse(response.body).at("status") == 401);
}

}  // namespace

TEST_CASE("with tokens, a request without a known token is 401 and changes nothing", "[auth]") {
  TokenApp test;
  check_unauthenticated(call(test.app, "POST", "/v1/jobs", job_request().dump()));
  check_unauthenticated(test.as("wrong-secret", "POST", "/v1/jobs", job_request().dump()));
  check_unauthenticated(call(test.app, "GET", "/v1/jobs"));
  check_unauthenticated(call(test.app, "GET", "/v1/fits"));
  check_unauthenticated(call(test.app, "POST", "/v1/coefficients", coefficients_request().dump(),
                             {{"Content-Type", "application/json"}, {"Authorization", "Basic x"}}));
  for (const char* blank : {"Bearer", "Bearer ", "Bearer  \t ", "Bearerx secret"}) {
    check_unauthenticated(
        call(test.app, "GET", "/v1/openapi.json", "", {{"Authorization", blank}}));
  }
  CHECK(test.app.store().list_jobs(std::nullopt, 10).items.empty());
  CHECK(test.march->computations_started == 0);
}

TEST_CASE("with tokens, health is open and metrics are open unless restricted", "[auth]") {
  TokenApp open;
  CHECK(call(open.app, "GET", "/v1/health").status == 200);
  CHECK(call(open.app, "GET", "/metrics").status == 200);
  TokenApp restricted(true);
  CHECK(call(restricted.app, "GET", "/v1/health").status == 200);
  check_unauthenticated(call(restricted.app, "GET", "/metrics"));
  CHECK(restricted.as("alice-secret", "GET", "/metrics").status == 403);
  CHECK(restricted.as("ops-secret", "GET", "/metrics").status == 200);
}

TEST_CASE("a read token reads but may not submit, the scheme is case-insensitive", "[auth]") {
  TokenApp test;
  CHECK(test.as("reader-secret", "GET", "/v1/limits").status == 200);
  CHECK(
      call(test.app, "GET", "/v1/limits", "", {{"Authorization", "bearer reader-secret"}}).status ==
      200);
  for (const auto& [target, body] :
       {std::pair{"/v1/jobs", job_request()}, std::pair{"/v1/coefficients", coefficients_request()},
        std::pair{"/v1/fits", fit_request()}}) {
    const HttpResponse refused = test.as("reader-secret", "POST", target, body.dump());
    CHECK(refused.status == 403);
    CHECK(refused.content_type == "application/problem+json");
    CHECK(Json::parse(refused.body).at("detail").get<std::string>().find("reader") !=
          std::string::npos);
  }
  CHECK(test.app.store().list_jobs(std::nullopt, 10).items.empty());
  CHECK(test.march->computations_started == 0);
  CHECK(test.as("alice-secret", "POST", "/v1/coefficients", coefficients_request().dump()).status ==
        200);
}

TEST_CASE("a job is seen, read and cancelled by its owner and an admin only", "[auth]") {
  TokenApp test;
  test.march->hold = true;
  const std::string alices = test.submit("alice-secret");
  const std::string bobs = test.submit("bob-secret");
  CHECK(test.app.store().get_job(alices)->owner == std::optional<std::string>("alice"));

  CHECK(test.listed("alice-secret") == std::vector<std::string>{alices});
  CHECK(test.listed("bob-secret") == std::vector<std::string>{bobs});
  CHECK(test.listed("reader-secret").empty());
  CHECK(test.listed("ops-secret") == std::vector<std::string>{bobs, alices});

  // Another caller's job answers exactly as an id that does not exist.
  const auto same_as_missing = [&](const std::string& method, const std::string& suffix) {
    const HttpResponse foreign = test.as("bob-secret", method, "/v1/jobs/" + alices + suffix);
    HttpResponse missing = test.as("bob-secret", method, "/v1/jobs/" + alices + "x" + suffix);
    Json missing_body = Json::parse(missing.body);
    missing_body["detail"] = "There is no job " + alices + ".";
    CHECK(foreign.status == 404);
    CHECK(Json::parse(foreign.body) == missing_body);
  };
  for (const char* suffix : {"", "/result", "/plot.svg", "/report.html"}) {
    same_as_missing("GET", suffix);
  }
  same_as_missing("DELETE", "");
  CHECK(test.as("reader-secret", "GET", "/v1/jobs/" + alices).status == 404);
  CHECK(test.as("alice-secret", "GET", "/v1/jobs/" + alices).status == 200);
  CHECK(test.as("ops-secret", "GET", "/v1/jobs/" + alices).status == 200);
  CHECK(test.app.store().get_job(alices)->status != JobStatus::kCancelled);

  // The owner cancels its own job, the admin anyone's.
  CHECK(test.as("alice-secret", "DELETE", "/v1/jobs/" + alices).status == 200);
  CHECK(test.as("ops-secret", "DELETE", "/v1/jobs/" + bobs).status == 200);
  CHECK(test.app.store().get_job(alices)->status == JobStatus::kCancelled);
  CHECK(test.app.store().get_job(bobs)->status == JobStatus::kCancelled);
  test.march->hold = false;
}

TEST_CASE("a job without an owner is for admins only when tokens are on", "[auth]") {
  TokenApp test;
  const Job ownerless = test.app.store().create_job(new_job_id(), job_request().dump());
  CHECK(test.as("alice-secret", "GET", "/v1/jobs/" + ownerless.id).status == 404);
  CHECK(test.listed("alice-secret").empty());
  CHECK(test.as("ops-secret", "GET", "/v1/jobs/" + ownerless.id).status == 200);
  // The index page lists the caller's jobs only.
  const std::string page = test.as("alice-secret", "GET", "/").body;
  CHECK(page.find(ownerless.id) == std::string::npos);
  CHECK(test.as("ops-secret", "GET", "/").body.find(ownerless.id) != std::string::npos);
}

TEST_CASE("fits are shared by every token", "[auth]") {
  TokenApp test;
  const HttpResponse created = test.as("alice-secret", "POST", "/v1/fits", fit_request().dump());
  REQUIRE(created.status == 201);
  const std::string id = Json::parse(created.body).at("id");
  CHECK(test.as("reader-secret", "GET", "/v1/fits/" + id).status == 200);
  CHECK(test.as("bob-secret", "POST", "/v1/fits", fit_request().dump()).status == 200);  // a hit
}

TEST_CASE("without tokens, jobs submitted stay visible to every caller", "[auth]") {
  RunningApp test;
  const HttpResponse submitted = call(test.app, "POST", "/v1/jobs", job_request().dump());
  REQUIRE(submitted.status == 202);
  const std::string id = Json::parse(submitted.body).at("id");
  CHECK_FALSE(test.app.store().get_job(id)->owner);
  CHECK(call(test.app, "GET", "/v1/jobs/" + id, "", bearer("anything")).status == 200);
  CHECK(Json::parse(call(test.app, "GET", "/v1/jobs").body).at("items").size() == 1);
}

TEST_CASE("the access log names the token's holder, never the token", "[auth]") {
  std::ostringstream log;
  TokenApp test;
  test.app.stop();
  AppOptions options = test.options;
  options.server.access_log = &log;
  Application app(options, SchemaValidator::published(), fake_march(test.march));
  const int port = app.start();
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(5);
  const auto answered = client.Get("/v1/limits", {{"Authorization", "Bearer alice-secret"}});
  REQUIRE(answered);
  CHECK(answered->status == 200);
  const auto refused = client.Get("/v1/limits", {{"Authorization", "Bearer wrong-secret"}});
  REQUIRE(refused);
  CHECK(refused->status == 401);
  app.stop();
  const std::string lines = log.str();
  CHECK(lines.find("\"caller\":\"alice\"") != std::string::npos);
  CHECK(lines.find("alice-secret") == std::string::npos);
  CHECK(lines.find("wrong-secret") == std::string::npos);
  CHECK(lines.find(sha256_hex("alice-secret")) == std::string::npos);
}

TEST_CASE("each token has its share of the job queue, beyond it 429", "[auth][fair]") {
  RunningApp test([](AppOptions& options) {
    options.tokens = team_tokens();
    options.limits.max_queued_jobs = 4;
    options.max_queued_jobs_per_token = 2;
  });
  test.march->hold = true;  // the first job runs and holds the worker; the others queue
  const auto submit = [&](const std::string& token) {
    return call(test.app, "POST", "/v1/jobs", job_request().dump(), bearer(token));
  };
  REQUIRE(submit("alice-secret").status == 202);
  while (test.march->started == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(submit("alice-secret").status == 202);
  REQUIRE(submit("alice-secret").status == 202);
  CHECK(test.app.store().count_jobs_with_status(JobStatus::kQueued, std::string("alice")) == 2);
  const HttpResponse refused = submit("alice-secret");
  CHECK(refused.status == 429);
  CHECK(find_header(refused.headers, "Retry-After"));
  CHECK(Json::parse(refused.body).at("detail").get<std::string>().find("alice") !=
        std::string::npos);
  // Another token still gets its share, up to the total.
  CHECK(submit("bob-secret").status == 202);
  CHECK(submit("bob-secret").status == 202);
  CHECK(submit("ops-secret").status == 429);  // the queue as a whole is full
  test.march->hold = false;
}

TEST_CASE("each token has its share of the synchronous computations, beyond it 429",
          "[auth][fair]") {
  RunningApp test([](AppOptions& options) {
    options.tokens = team_tokens();
    options.max_running_computations = 2;
    options.max_waiting_computations = 4;
    options.max_computations_per_token = 1;
  });
  test.march->hold_computations = true;
  const auto compute = [&](const std::string& token) {
    return call(test.app, "POST", "/v1/coefficients", coefficients_request().dump(), bearer(token));
  };
  int held_status = 0;
  int other_status = 0;
  std::thread held([&] { held_status = compute("alice-secret").status; });
  while (test.march->computations_started == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const HttpResponse refused = compute("alice-secret");
  CHECK(refused.status == 429);
  CHECK(find_header(refused.headers, "Retry-After"));
  std::thread other([&] { other_status = compute("bob-secret").status; });
  while (test.march->computations_started < 2) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  test.march->hold_computations = false;
  held.join();
  other.join();
  CHECK(held_status == 200);
  CHECK(other_status == 200);
  CHECK(compute("alice-secret").status == 200);  // its share is free again
}
