// Mistuning sweeps as durable jobs: the sweep resource's lifecycle, its statistics so far, and a
// sweep that resumes after a restart with the statistics of the sweep run at once, bit for bit.
#include <catch2/catch.hpp>
#include <chrono>
#include <string>
#include <thread>

#include "app_fixture.h"
#include "job_document.h"
#include "job_runner.h"
#include "json_text.h"
#include "mistuning_sweep_request.h"
#include "sweep_job.h"

using namespace indicial::service;
using namespace indicial::service::testing;
using indicial::sample_seed;
using indicial::SweepSample;

namespace {

Json body_of(const HttpResponse& response) { return Json::parse(response.body); }

std::string header(const HttpResponse& response, const std::string& name) {
  return find_header(response.headers, name).value_or("");
}

// The statistics of the request's sweep run at once in this process, as JSON text.
std::string in_process_statistics(const Json& request, Store& store) {
  return json_text(mistuning_sweep_document(request, Limits{}, &store));
}

JobRunnerOptions quiet_runner() {
  JobRunnerOptions options;
  options.workers = 1;
  options.poll_interval = std::chrono::milliseconds(20);
  options.log = nullptr;
  return options;
}

// Waits (a minute at most) until `done` holds for the stored job `id`.
template <class Predicate>
Job wait_for_stored_job(const Store& store, const std::string& id, Predicate done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  Job job = *store.get_job(id);
  while (!done(job) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    job = *store.get_job(id);
  }
  return job;
}

// A progress callback that lets the sweep run until `fraction` of its samples are done, then
// says to stop, as a stopping runner or a cancellation does.
JobProgress stopping_at(double fraction, const JobProgress& inner = {}) {
  return [fraction, inner](JobPhase phase, double done) {
    if (phase == JobPhase::kMarching && done >= fraction) return false;
    return inner ? inner(phase, done) : true;
  };
}

}  // namespace

TEST_CASE("a sweep is queued, runs, and its result is the in-process statistics", "[sweeps]") {
  RunningApp running;
  const Json request = sweep_request(12);
  const HttpResponse submitted = call(running.app, "POST", "/v1/sweeps", request.dump());
  REQUIRE(submitted.status == 202);
  const Json queued = body_of(submitted);
  const std::string id = queued["id"];
  CHECK(header(submitted, "Location") == "/v1/sweeps/" + id);
  CHECK(queued["samples"] == 12);
  CHECK(queued["links"]["result"] == "/v1/sweeps/" + id + "/result");

  const Json done = wait_for_job(
      running.app, id, [](const Json& s) { return s["status"] == "succeeded"; }, "/v1/sweeps/");
  REQUIRE(done["status"] == "succeeded");
  CHECK(done["samples_done"] == 12);
  CHECK(done["progress"] == 1.0);
  CHECK(done["statistics"].is_null());

  const HttpResponse result = call(running.app, "GET", "/v1/sweeps/" + id + "/result");
  REQUIRE(result.status == 200);
  CHECK(result.body == in_process_statistics(request, running.app.store()));
  CHECK_FALSE(header(result, "ETag").empty());

  // Sweeps are listed apart from marches, and are not jobs of /v1/jobs.
  CHECK(body_of(call(running.app, "GET", "/v1/sweeps"))["items"][0]["id"] == id);
  CHECK(body_of(call(running.app, "GET", "/v1/jobs"))["items"].empty());
  CHECK(call(running.app, "GET", "/v1/jobs/" + id).status == 404);
  CHECK(call(running.app, "GET", "/v1/sweeps/" + id + "/nothing").status == 404);
  CHECK(call(running.app, "DELETE", "/v1/sweeps/" + id).status == 409);
}

TEST_CASE("a bad sweep is refused at its field, an unknown one is not found", "[sweeps]") {
  RunningApp running;
  Json no_samples = sweep_request();
  no_samples["distribution"]["samples"] = 0;
  const HttpResponse refused = call(running.app, "POST", "/v1/sweeps", no_samples.dump());
  CHECK(refused.status == 422);
  CHECK(body_of(refused)["errors"][0]["pointer"] == "/distribution/samples");
  Json too_deviating = sweep_request();
  too_deviating["distribution"]["standard_deviation"]["frequency"] = 0.5;
  const HttpResponse deviating = call(running.app, "POST", "/v1/sweeps", too_deviating.dump());
  CHECK(deviating.status == 422);
  CHECK(body_of(deviating)["errors"][0]["pointer"] == "/distribution/standard_deviation/frequency");
  CHECK(body_of(call(running.app, "GET", "/v1/sweeps"))["items"].empty());
  for (const char* method : {"GET", "DELETE"}) {
    CHECK(call(running.app, method, "/v1/sweeps/0123456789abcdef").status == 404);
  }
  CHECK(call(running.app, "GET", "/v1/sweeps/0123456789abcdef/result").status == 404);
}

TEST_CASE("a cancelled sweep keeps the statistics of the samples it had done", "[sweeps]") {
  TemporaryFolder folder;
  std::unique_ptr<Store> store = Store::open((folder.path() / "indicial.db").string());
  const Json request = sweep_request(40);
  store->create_job("sweep-cancelled", request.dump(), std::nullopt, JobKind::kSweep);
  const Job job = *store->claim_next_queued();
  // Cancelled through the store once 10 samples are done, as DELETE does.
  const JobProgress cancelling = [&](JobPhase phase, double done) {
    if (phase == JobPhase::kMarching && done >= 0.25) {
      store->cancel_job(job.id);
      return false;
    }
    return true;
  };
  CHECK_FALSE(run_sweep_job(job, *store, Limits{}, cancelling).has_value());
  const Job cancelled = *store->get_job(job.id);
  CHECK(cancelled.status == JobStatus::kCancelled);

  const SweepState state = sweep_state(cancelled, *store, Limits{}, true);
  CHECK(state.samples == 40);
  CHECK(state.samples_done == 10);
  // Sample i is drawn from (seed, i) alone: the first 10 samples of the 40 are the sweep of 10.
  CHECK(json_text(state.statistics) == in_process_statistics(sweep_request(10), *store));
  // Nothing is stored for a job that no longer runs but the samples it was holding.
  CHECK_FALSE(store->store_sweep_reference(job.id, "{}"));
}

TEST_CASE("DELETE stops a running sweep and its samples done stay shown", "[sweeps]") {
  RunningApp running;
  const HttpResponse submitted =
      call(running.app, "POST", "/v1/sweeps", sweep_request(100000).dump());
  REQUIRE(submitted.status == 202);
  const std::string id = body_of(submitted)["id"];
  wait_for_job(
      running.app, id, [](const Json& s) { return s["status"] == "running"; }, "/v1/sweeps/");
  const HttpResponse cancelled = call(running.app, "DELETE", "/v1/sweeps/" + id);
  REQUIRE(cancelled.status == 200);
  CHECK(body_of(cancelled)["status"] == "cancelled");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (running.app.runner().running_jobs() > 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const Json shown = body_of(call(running.app, "GET", "/v1/sweeps/" + id));
  CHECK(shown["status"] == "cancelled");
  const int done = shown["samples_done"];
  CHECK(done < 100000);
  CHECK(shown["progress"].get<double>() == Approx(done / 100000.0));
  if (done > 0) CHECK(shown["statistics"]["samples"] == done);
  CHECK(call(running.app, "GET", "/v1/sweeps/" + id + "/result").status == 409);
}

TEST_CASE("a sweep stopped by a restart resumes to the uninterrupted statistics", "[sweeps]") {
  TemporaryFolder folder;
  const std::string database = (folder.path() / "indicial.db").string();
  const Json request = sweep_request(40);
  std::string id;
  {
    // A first process: its runner is stopped once a quarter of the samples are done.
    std::unique_ptr<Store> store = Store::open(database);
    id = store->create_job("sweep-restarted", request.dump(), std::nullopt, JobKind::kSweep).id;
    JobRunner runner(*store, {}, quiet_runner(), [&](const Job& job, const JobProgress& progress) {
      return run_sweep_job(job, *store, Limits{}, stopping_at(0.25, progress));
    });
    runner.start();
    runner.notify();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
    while (store->count_sweep_samples(id) < 10 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    runner.stop();
    CHECK(store->get_job(id)->status == JobStatus::kRunning);
    CHECK(store->count_sweep_samples(id) == 10);
  }
  // The next process on the same file queues it again and runs the other 30.
  AppOptions options = test_options(folder.path() / "indicial.db");
  Application app(options, SchemaValidator::published());
  app.start();
  const Json done = wait_for_job(
      app, id, [](const Json& s) { return s["status"] == "succeeded"; }, "/v1/sweeps/");
  REQUIRE(done["status"] == "succeeded");
  CHECK(app.store().get_job(id)->attempts == 2);
  CHECK(call(app, "GET", "/v1/sweeps/" + id + "/result").body ==
        in_process_statistics(request, app.store()));
  app.stop();
}

TEST_CASE("a resumed sweep computes only the samples it has not stored", "[sweeps]") {
  TemporaryFolder folder;
  std::unique_ptr<Store> store = Store::open((folder.path() / "indicial.db").string());
  const Json request = sweep_request(20);
  const std::string id =
      store->create_job("sweep-planted", request.dump(), std::nullopt, JobKind::kSweep).id;
  store->claim_next_queued();
  // Records no computation gives: each of the first 5 samples flutters at damping ratio -0.5.
  std::vector<std::pair<int, std::string>> planted;
  for (int i = 0; i < 5; ++i) {
    SweepSample sample;
    sample.index = i;
    sample.seed = sample_seed(2026, i);
    sample.least_damping_ratio = -0.5;
    sample.least_damped_frequency_hz = 100.0;
    sample.flutter = true;
    planted.emplace_back(i, json_text(sample_json(sample)));
  }
  REQUIRE(store->store_sweep_samples(id, planted));

  JobRunner runner(*store, {}, quiet_runner(), [&](const Job& job, const JobProgress& progress) {
    return run_sweep_job(job, *store, Limits{}, progress);
  });
  CHECK(runner.start().requeued == 1);
  const Job finished =
      wait_for_stored_job(*store, id, [](const Job& job) { return !is_unfinished(job.status); });
  REQUIRE(finished.status == JobStatus::kSucceeded);
  const Json statistics = Json::parse(store->get_result(id)->body);
  const Json in_process = Json::parse(in_process_statistics(request, *store));
  // Every sample of the sweep run at once decays: the flutter found is the planted records'.
  REQUIRE(in_process["flutter"]["count"] == 0);
  CHECK(statistics["samples"] == 20);
  CHECK(statistics["flutter"]["count"] == 5);
  CHECK(statistics["least_damping_ratio"]["min"] == -0.5);
  CHECK(statistics["worst"]["sample"] == 0);
}
