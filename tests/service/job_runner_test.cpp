// The job runner: claiming, progress, cancellation, restart recovery and concurrency.
#include "job_runner.h"

#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "app_fixture.h"

using namespace indicial::service;
using namespace indicial::service::testing;
using std::chrono::milliseconds;

namespace {

JobRunnerOptions quiet_runner(std::size_t workers = 1) {
  JobRunnerOptions options;
  options.workers = workers;
  options.poll_interval = milliseconds(20);
  options.log = nullptr;
  return options;
}

// Polls the store until job `id` has `status`, waiting generously (a minute) for a slow machine.
Job wait_for_status(const Store& store, const std::string& id, JobStatus status) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  std::optional<Job> job = store.get_job(id);
  while (job && job->status != status && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(1));
    job = store.get_job(id);
  }
  REQUIRE(job);
  return *job;
}

// What a march that runs until told to stop has done.
struct MarchCounts {
  std::atomic<int> reports{0};  // progress reports answered "go on"
  std::atomic<bool> stopped{false};
};

// A march that reports progress every millisecond until told to stop.
JobFunction march_until_stopped(MarchCounts& counts) {
  return [&counts](const Json&, const JobProgress& progress) -> std::optional<Json> {
    while (progress(JobPhase::kMarching, 0.5)) {
      ++counts.reports;
      std::this_thread::sleep_for(milliseconds(1));
    }
    counts.stopped = true;
    return std::nullopt;
  };
}

// Waits generously (a minute) until `done` holds.
template <class Predicate>
bool eventually(Predicate done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(1));
  }
  return done();
}

JobFunction echo_march() {
  return [](const Json& request, const JobProgress& progress) -> std::optional<Json> {
    if (!progress(JobPhase::kMarching, 1.0)) return std::nullopt;
    return Json{{"echo", request}};
  };
}

std::string queue_job(Store& store, const Json& request = {{"n", 1}}) {
  return store.create_job(new_job_id(), request.dump()).id;
}

}  // namespace

TEST_CASE("a strong ETag is a quoted 128-bit digest of the representation", "[runner]") {
  const std::string etag = strong_etag("{\"t\":[]}");
  REQUIRE(etag.size() == 34);
  CHECK(etag.front() == '"');
  CHECK(etag.back() == '"');
  CHECK(etag.substr(1, 32) == sha256_hex("{\"t\":[]}").substr(0, 32));
  CHECK(strong_etag("{\"t\":[0]}") != etag);
}

TEST_CASE("runner options are checked", "[runner]") {
  TemporaryFolder folder;
  auto store = Store::open((folder.path() / "jobs.db").string());
  JobRunnerOptions options = quiet_runner();
  options.workers = 0;
  std::string error;
  CHECK_FALSE(options.is_valid(&error));
  CHECK(error == "workers must be at least 1");
  CHECK_THROWS_AS(JobRunner(*store, echo_march(), options), std::invalid_argument);
}

TEST_CASE("workers claim queued jobs in order and store each result with its ETag", "[runner]") {
  TemporaryFolder folder;
  auto store = Store::open((folder.path() / "jobs.db").string());
  std::vector<std::string> ids;
  for (int n = 0; n < 3; ++n) ids.push_back(queue_job(*store, {{"n", n}}));
  JobRunner runner(*store, echo_march(), quiet_runner());
  runner.start();
  for (int n = 0; n < 3; ++n) {
    const Job job = wait_for_status(*store, ids[n], JobStatus::kSucceeded);
    CHECK(job.status == JobStatus::kSucceeded);
    CHECK(job.attempts == 1);
    const std::optional<JobResult> result = store->get_result(ids[n]);
    REQUIRE(result);
    CHECK(Json::parse(result->body) == Json{{"echo", {{"n", n}}}});
    CHECK(result->etag == strong_etag(result->body));
  }
  CHECK(*store->get_job(ids[0])->started <= *store->get_job(ids[2])->started);
}

TEST_CASE("a submission wakes an idle worker without waiting for the poll", "[runner]") {
  TemporaryFolder folder;
  auto store = Store::open((folder.path() / "jobs.db").string());
  JobRunnerOptions options = quiet_runner();
  options.poll_interval = std::chrono::hours(1);  // far longer than wait_for_status waits
  JobRunner runner(*store, echo_march(), options);
  runner.start();
  std::this_thread::sleep_for(milliseconds(20));  // the worker is now waiting
  const std::string id = queue_job(*store);
  runner.notify();
  CHECK(wait_for_status(*store, id, JobStatus::kSucceeded).status == JobStatus::kSucceeded);
}

TEST_CASE("a job queued by another process is picked up by polling", "[runner]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "jobs.db").string();
  auto store = Store::open(path);
  JobRunner runner(*store, echo_march(), quiet_runner());
  runner.start();
  std::this_thread::sleep_for(milliseconds(5));
  auto other_process = Store::open(path);
  const std::string id = queue_job(*other_process);
  CHECK(wait_for_status(*store, id, JobStatus::kSucceeded).status == JobStatus::kSucceeded);
}

TEST_CASE("the first progress report is written at once, later ones once an interval passed",
          "[runner]") {
  // After every report the march reads the stored progress: with an interval of an hour only the
  // first report reaches the store, with no interval every one does.
  for (const milliseconds interval : {milliseconds(3'600'000), milliseconds(0)}) {
    TemporaryFolder folder;
    auto store = Store::open((folder.path() / "jobs.db").string());
    const std::string id = queue_job(*store);
    std::vector<double> stored;
    const JobFunction march = [&](const Json&, const JobProgress& progress) -> std::optional<Json> {
      for (int step = 1; step <= 20; ++step) {
        if (!progress(JobPhase::kMarching, step / 100.0)) return std::nullopt;
        stored.push_back(store->get_job(id)->progress);
      }
      return Json::object();
    };
    JobRunnerOptions options = quiet_runner();
    options.progress_interval = interval;
    JobRunner runner(*store, march, options);
    runner.start();
    REQUIRE(wait_for_status(*store, id, JobStatus::kSucceeded).status == JobStatus::kSucceeded);
    REQUIRE(stored.size() == 20);
    for (std::size_t i = 0; i < stored.size(); ++i) {
      CHECK(stored[i] == (interval.count() > 0 ? 0.01 : (i + 1) / 100.0));
    }
    CHECK(store->get_job(id)->progress == 1.0);
  }
}

TEST_CASE("a running job cancelled here stops at its next progress report", "[runner]") {
  TemporaryFolder folder;
  auto store = Store::open((folder.path() / "jobs.db").string());
  MarchCounts counts;
  JobRunner runner(*store, march_until_stopped(counts), quiet_runner());
  const std::string id = queue_job(*store);
  runner.start();
  REQUIRE(eventually([&] { return counts.reports > 0; }));

  REQUIRE(store->cancel_job(id).changed);
  CHECK(runner.cancel(id));
  const int reports_at_cancel = counts.reports;
  REQUIRE(eventually([&] { return counts.stopped.load(); }));
  // At most the report that was under way when cancel() returned went on.
  CHECK(counts.reports - reports_at_cancel <= 1);
  CHECK(store->get_job(id)->status == JobStatus::kCancelled);
  CHECK_FALSE(store->get_result(id));
  CHECK_FALSE(runner.cancel("not-running-here"));
}

TEST_CASE("a job cancelled by another process stops at its next progress write", "[runner]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "jobs.db").string();
  auto store = Store::open(path);
  MarchCounts counts;
  JobRunnerOptions options = quiet_runner();
  options.progress_interval = milliseconds(0);  // every report is a write
  JobRunner runner(*store, march_until_stopped(counts), options);
  const std::string id = queue_job(*store);
  runner.start();
  REQUIRE(eventually([&] { return counts.reports > 0; }));
  REQUIRE(Store::open(path)->cancel_job(id).changed);
  const int reports_at_cancel = counts.reports;
  REQUIRE(eventually([&] { return counts.stopped.load(); }));
  CHECK(counts.reports - reports_at_cancel <= 1);
  CHECK(eventually([&] { return runner.running_jobs() == 0; }));
  CHECK(store->get_job(id)->status == JobStatus::kCancelled);
}

TEST_CASE("a stopped runner leaves its running job for the next start to re-run", "[runner]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "jobs.db").string();
  std::string id;
  {
    auto store = Store::open(path);
    MarchCounts counts;
    JobRunner runner(*store, march_until_stopped(counts), quiet_runner());
    id = queue_job(*store);
    runner.start();
    wait_for_status(*store, id, JobStatus::kRunning);
    runner.stop();
    CHECK(counts.stopped);
    CHECK(store->get_job(id)->status == JobStatus::kRunning);
  }
  auto store = Store::open(path);
  JobRunner runner(*store, echo_march(), quiet_runner());
  const RecoveryCounts recovered = runner.start();
  CHECK(recovered.requeued == 1);
  const Job job = wait_for_status(*store, id, JobStatus::kSucceeded);
  CHECK(job.status == JobStatus::kSucceeded);
  CHECK(job.attempts == 2);
}

TEST_CASE("a job left running by a dead process is re-run when the application starts",
          "[runner]") {
  TemporaryFolder folder;
  const auto path = folder.path() / "indicial.db";
  std::string id;
  {
    auto store = Store::open(path.string());
    id = store->create_job(new_job_id(), job_request().dump()).id;
    REQUIRE(store->claim_next_queued()->id == id);  // the process dies while marching
  }
  auto march = std::make_shared<FakeMarch>();
  Application app(test_options(path), SchemaValidator::published(), fake_march(march));
  app.start();
  const Json job = wait_for_job(app, id, [](const Json& j) { return j["status"] == "succeeded"; });
  CHECK(job["status"] == "succeeded");
  CHECK(march->completed == 1);
  CHECK(app.store().get_job(id)->attempts == 2);
}

TEST_CASE("a job interrupted by max_attempts restarts fails with the reason", "[runner]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "jobs.db").string();
  auto store = Store::open(path);
  const std::string id = queue_job(*store);
  for (int attempt = 1; attempt <= 3; ++attempt) {
    REQUIRE(store->claim_next_queued());
    if (attempt < 3) store->recover_after_restart(3);
  }
  JobRunner runner(*store, echo_march(), quiet_runner());
  CHECK(runner.start().failed == 1);
  const Job job = *store->get_job(id);
  CHECK(job.status == JobStatus::kFailed);
  REQUIRE(job.error);
  CHECK(job.error->find("restart") != std::string::npos);
}

TEST_CASE("concurrent submissions over HTTP each queue one job and every job runs", "[runner]") {
  RunningApp running([](AppOptions& options) { options.runner.workers = 2; });
  constexpr int kClients = 8;
  constexpr int kJobsEach = 5;
  std::vector<std::vector<std::string>> ids(kClients);
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c) {
    clients.emplace_back([&, c] {
      httplib::Client client = running.client();
      for (int j = 0; j < kJobsEach; ++j) {
        const httplib::Result response =
            client.Post("/v1/jobs", job_request().dump(), "application/json");
        if (response && response->status == 202) {
          ids[c].push_back(Json::parse(response->body)["id"]);
        }
      }
    });
  }
  for (std::thread& client : clients) client.join();
  std::set<std::string> unique;
  for (const auto& list : ids) unique.insert(list.begin(), list.end());
  REQUIRE(unique.size() == kClients * kJobsEach);
  for (const std::string& id : unique) {
    const Json job =
        wait_for_job(running.app, id, [](const Json& j) { return j["status"] == "succeeded"; });
    CHECK(job["status"] == "succeeded");
  }
  CHECK(running.march->completed == kClients * kJobsEach);
  CHECK(running.march->started == kClients * kJobsEach);
}

TEST_CASE("a DELETE over HTTP stops a running march at its next progress report", "[runner]") {
  RunningApp running;
  running.march->hold = true;
  httplib::Client client = running.client();
  const httplib::Result accepted =
      client.Post("/v1/jobs", job_request().dump(), "application/json");
  REQUIRE(accepted);
  const std::string id = Json::parse(accepted->body)["id"];
  wait_for_job(running.app, id, [](const Json& j) { return j["status"] == "running"; });
  const httplib::Result cancelled = client.Delete(("/v1/jobs/" + id).c_str());
  REQUIRE(cancelled);
  CHECK(cancelled->status == 200);
  const int reports_at_cancel = running.march->reports;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (running.march->stopped == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(1));
  }
  CHECK(running.march->stopped == 1);
  CHECK(running.march->reports - reports_at_cancel <= 1);
}
