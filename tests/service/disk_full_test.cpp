// A database that cannot take writes (its disk or quota full), simulated with a page quota
// (SQLite's max_page_count, StoreOptions::max_pages) and freed again by deleting rows the way
// an operator frees a disk: writes answer 507 with Retry-After, health is degraded, a finished
// job's result is kept and stored once there is room, all without a restart.
#include <catch2/catch.hpp>

#include "app_fixture.h"
#include "sqlite_test_tools.h"
#include "store.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

constexpr int kQuotaPages = 64;  // 256 kB

// Waits generously (a minute) until `done` holds.
template <class Predicate>
bool eventually(Predicate done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return done();
}

FitKey filler_key(const std::string& name) {
  return FitKey{"id-" + name, "key-" + name, "test", "{}"};
}

}  // namespace

TEST_CASE("a store past its quota refuses writes as full until room is freed", "[diskfull]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "quota.db").string();
  StoreOptions quota;
  quota.max_pages = kQuotaPages;
  auto store = Store::open(path, quota);
  CHECK(store->check_writable());
  // Another process without the quota grows the file past it.
  Store::open(path)->insert_fit_if_absent(filler_key("filler"), std::string(300 * 1024, 'x'));

  try {
    store->insert_fit_if_absent(filler_key("big"), std::string(20 * 1024, 'y'));
    FAIL("a write beyond the quota succeeded");
  } catch (const StoreUnavailable& error) {
    CHECK(error.reason() == StoreUnavailable::Reason::kFull);
  }
  CHECK_FALSE(store->writable());
  CHECK_FALSE(store->check_writable());
  CHECK(store->ping());  // reads go on
  CHECK(store->find_fit("id-filler"));
  CHECK_FALSE(store->find_fit("id-big"));

  execute_sql(path, "DELETE FROM fits WHERE id = 'id-filler'");  // the operator frees room
  CHECK(store->check_writable());
  CHECK(store->insert_fit_if_absent(filler_key("big"), std::string(20 * 1024, 'y')).inserted);
  CHECK(store->writable());
}

TEST_CASE("on a full database writes answer 507, health degrades and a result waits for room",
          "[diskfull]") {
  TemporaryFolder folder;
  AppOptions options = test_options(folder.path() / "full.db");
  options.store.max_pages = kQuotaPages;
  options.limits.max_queued_jobs = 100000;
  std::atomic<bool> release{false};
  // Marches until released, then returns a result of about 20 kB: more than a page.
  JobFunction march = [&release](const Json& request,
                                 const JobProgress& progress) -> std::optional<Json> {
    while (!release) {
      if (!progress(JobPhase::kMarching, 0.5)) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    Json result = fake_job_result(request);
    result["t"] = std::vector<double>(3000, 0.125);
    return result;
  };
  Application app(options, SchemaValidator::published(), march);
  app.start();

  const HttpResponse accepted = call(app, "POST", "/v1/jobs", job_request().dump());
  REQUIRE(accepted.status == 202);
  const std::string id = Json::parse(accepted.body)["id"];
  wait_for_job(app, id, [](const Json& job) { return job["status"] == "running"; });

  // Submissions fill the quota; the first one it cannot take is refused, telling when to retry.
  HttpResponse refused;
  for (int submitted = 0; submitted < 5000; ++submitted) {
    refused = call(app, "POST", "/v1/jobs", job_request().dump());
    if (refused.status != 202) break;
  }
  CHECK(refused.status == 507);
  CHECK(refused.content_type == "application/problem+json");
  CHECK(refused.headers.count("Retry-After") == 1);
  CHECK(refused.body.find("SQLite") == std::string::npos);  // no internal text
  const HttpResponse degraded = call(app, "GET", "/v1/health");
  CHECK(degraded.status == 503);
  CHECK(Json::parse(degraded.body)["status"] == "degraded");
  CHECK(call(app, "GET", "/v1/jobs/" + id).status == 200);  // reads are served

  // The finished march's result does not fit: it is kept, the job is not failed.
  release = true;
  REQUIRE(eventually([&] { return app.runner().waiting_outcomes() == 1; }));
  CHECK(app.store().get_job(id)->status == JobStatus::kRunning);
  CHECK(call(app, "GET", "/v1/health").status == 503);

  // Room is freed while the service runs: the kept result is stored and health recovers.
  execute_sql(options.database, "DELETE FROM jobs WHERE status = 'queued'");
  const Json finished =
      wait_for_job(app, id, [](const Json& job) { return job["status"] == "succeeded"; });
  CHECK(finished["status"] == "succeeded");
  const HttpResponse result = call(app, "GET", "/v1/jobs/" + id + "/result");
  REQUIRE(result.status == 200);
  CHECK(Json::parse(result.body)["t"].size() == 3000);
  CHECK(eventually([&] { return call(app, "GET", "/v1/health").status == 200; }));
  CHECK(call(app, "POST", "/v1/jobs", job_request().dump()).status == 202);
}
