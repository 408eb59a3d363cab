#include "store.h"

#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <latch>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "ids.h"

namespace indicial::service {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temp directory, removed with everything in it.
class TempDirectory {
 public:
  TempDirectory() {
    std::string pattern = (fs::temp_directory_path() / "indicial-store-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDirectory() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// Reads one integer or text value straight from the file with the sqlite3 C API, independent of
// the Store under test.
std::string inspect(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  REQUIRE(sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) == SQLITE_OK);
  std::string value;
  if (sqlite3_step(statement) == SQLITE_ROW) {
    value = reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return value;
}

FitKey fit_key(const std::string& name) {
  return FitKey{"id-" + name, "key-" + name, "0.1.0", R"({"name":")" + name + R"("})"};
}

TEST_CASE("a new store file is created in WAL mode and keeps its rows across reopening",
          "[store]") {
  TempDirectory directory;
  const std::string path = directory.file("store.db");
  std::string job_id;
  int version = 0;
  {
    auto store = Store::open(path);
    version = store->schema_version();
    CHECK(version >= 1);
    store->insert_fit_if_absent(fit_key("a"), R"({"ibpas":[]})");
    job_id = store->create_job(new_job_id(), R"({"blades":4})").id;
  }
  CHECK(inspect(path, "PRAGMA journal_mode") == "wal");
  CHECK(inspect(path, "SELECT version FROM schema_version") == std::to_string(version));

  auto reopened = Store::open(path);
  CHECK(reopened->schema_version() == version);
  const std::optional<StoredFit> fit = reopened->find_fit("id-a");
  REQUIRE(fit);
  CHECK(fit->body == R"({"ibpas":[]})");
  const std::optional<Job> job = reopened->get_job(job_id);
  REQUIRE(job);
  CHECK(job->status == JobStatus::kQueued);
  CHECK(job->request == R"({"blades":4})");
  CHECK(inspect(path, "SELECT COUNT(*) FROM schema_version") == "1");
}

TEST_CASE("a store file from a newer schema is refused", "[store]") {
  TempDirectory directory;
  const std::string path = directory.file("store.db");
  Store::open(path);
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  REQUIRE(sqlite3_exec(db, "UPDATE schema_version SET version = 1000", nullptr, nullptr, nullptr) ==
          SQLITE_OK);
  sqlite3_close(db);
  CHECK_THROWS_WITH(Store::open(path), Catch::Contains("newer than this program"));
}

TEST_CASE("a stored fit is found by its cache key and id, other keys miss", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  CHECK_FALSE(store->find_fit_by_key("key-a"));

  const FitInsertion first = store->insert_fit_if_absent(fit_key("a"), "first body");
  CHECK(first.inserted);
  const std::optional<StoredFit> hit = store->find_fit_by_key("key-a");
  REQUIRE(hit);
  CHECK(hit->id == "id-a");
  CHECK(hit->body == "first body");
  CHECK(hit->request == R"({"name":"a"})");
  CHECK(hit->engine_version == "0.1.0");
  CHECK(hit->created.size() == 24);  // 2026-01-31T12:00:00.000Z
  CHECK(hit->created.back() == 'Z');
  CHECK(store->find_fit("id-a"));
  CHECK_FALSE(store->find_fit_by_key("key-b"));
  CHECK_FALSE(store->find_fit("id-b"));
}

TEST_CASE("inserting a fit whose key is stored keeps the stored row and says so", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  store->insert_fit_if_absent(fit_key("a"), "first body");
  const FitInsertion second = store->insert_fit_if_absent(fit_key("a"), "second body");
  CHECK_FALSE(second.inserted);
  CHECK(second.fit.body == "first body");
  CHECK_THROWS_AS(store->insert_fit_if_absent(fit_key("b"), ""), std::invalid_argument);
}

TEST_CASE("a fit id that names another cache key is refused", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  store->insert_fit_if_absent(fit_key("a"), "body");
  FitKey clash = fit_key("b");
  clash.id = "id-a";
  CHECK_THROWS_WITH(store->insert_fit_if_absent(clash, "body"),
                    Catch::Contains("another cache key"));
  CHECK_FALSE(store->find_fit_by_key("key-b"));
}

TEST_CASE("listing fits walks every row once, newest first", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  CHECK(store->list_fits(std::nullopt, 5).items.empty());
  CHECK(store->list_fits(std::nullopt, 5).next_cursor.empty());

  const int rows = GENERATE(20, 23);
  std::vector<std::string> newest_first;
  for (int i = 0; i < rows; ++i) {
    store->insert_fit_if_absent(fit_key(std::to_string(i)), "body");
    newest_first.insert(newest_first.begin(), "id-" + std::to_string(i));
  }
  std::vector<std::string> walked;
  std::optional<std::string> cursor;
  int pages = 0;
  do {
    const Page<FitSummary> page = store->list_fits(cursor, 5);
    CHECK(page.items.size() <= 5);
    for (const FitSummary& fit : page.items) walked.push_back(fit.id);
    cursor = page.next_cursor;
    ++pages;
  } while (!cursor->empty() && pages <= rows);
  CHECK(walked == newest_first);
  CHECK(pages == (rows + 4) / 5);
}

TEST_CASE("a list cursor that the list did not hand out is refused", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  for (int i = 0; i < 3; ++i) store->create_job(new_job_id(), "{}");
  const std::string job_cursor = store->list_jobs(std::nullopt, 1).next_cursor;
  REQUIRE_FALSE(job_cursor.empty());
  CHECK_THROWS_AS(store->list_fits(job_cursor, 1), InvalidCursor);
  CHECK_THROWS_AS(store->list_jobs(std::string("zz"), 1), InvalidCursor);
  CHECK_THROWS_AS(store->list_jobs(std::string(""), 1), InvalidCursor);
  CHECK_THROWS_AS(store->list_jobs(std::nullopt, 0), std::invalid_argument);
}

TEST_CASE("get_or_compute_fit from 8 threads on one key stores one row, one body for all",
          "[store]") {
  TempDirectory directory;
  const std::string path = directory.file("store.db");
  auto store = Store::open(path);
  constexpr int kThreads = 8;
  std::atomic<int> computations{0};
  std::latch start(kThreads);
  std::vector<FitLookup> lookups(kThreads, FitLookup{StoredFit{}, false});
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      lookups[t] = store->get_or_compute_fit(fit_key("shared"), [&] {
        const int n = ++computations;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        return "body computed by call " + std::to_string(n);
      });
    });
  }
  for (std::thread& thread : threads) thread.join();

  CHECK(computations >= 1);
  CHECK(computations <= kThreads);
  int misses = 0;
  for (const FitLookup& lookup : lookups) {
    CHECK(lookup.fit.body == lookups.front().fit.body);
    CHECK(lookup.fit.id == "id-shared");
    misses += lookup.hit ? 0 : 1;
  }
  CHECK(misses >= 1);
  CHECK(inspect(path, "SELECT COUNT(*) FROM fits") == "1");
  CHECK(store->get_or_compute_fit(fit_key("shared"), [] { return std::string("unused"); }).hit);
}

TEST_CASE("a failed fit computation stores nothing and the next call computes again", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  const auto fail = []() -> std::string { throw std::runtime_error("fit did not converge"); };
  CHECK_THROWS_WITH(store->get_or_compute_fit(fit_key("a"), fail), "fit did not converge");
  CHECK_FALSE(store->find_fit_by_key("key-a"));
  const FitLookup lookup = store->get_or_compute_fit(fit_key("a"), [] { return "body"; });
  CHECK_FALSE(lookup.hit);
  CHECK(lookup.fit.body == "body");
}

TEST_CASE("two stores on one file racing to insert one fit agree on the stored row", "[store]") {
  TempDirectory directory;
  const std::string path = directory.file("store.db");
  auto first = Store::open(path);
  auto second = Store::open(path);
  std::latch start(2);
  FitInsertion a{StoredFit{}, false};
  FitInsertion b{StoredFit{}, false};
  std::thread one([&] {
    start.arrive_and_wait();
    a = first->insert_fit_if_absent(fit_key("race"), "from the first store");
  });
  std::thread two([&] {
    start.arrive_and_wait();
    b = second->insert_fit_if_absent(fit_key("race"), "from the second store");
  });
  one.join();
  two.join();
  CHECK(a.inserted != b.inserted);
  CHECK(a.fit.body == b.fit.body);
  CHECK(inspect(path, "SELECT COUNT(*) FROM fits") == "1");
}

TEST_CASE("a job runs queued -> running -> succeeded and keeps its result", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  const std::string id = new_job_id();
  const Job created = store->create_job(id, R"({"blades":4})");
  CHECK(created.status == JobStatus::kQueued);
  CHECK(created.attempts == 0);
  CHECK(created.progress == 0.0);
  CHECK_FALSE(created.started);

  CHECK_FALSE(store->update_progress(id, JobPhase::kMarching, 0.5));  // not running yet
  const JobTransition early = store->finish_job(id, "{}", "etag");
  CHECK_FALSE(early.changed);
  REQUIRE(early.job);
  CHECK(early.job->status == JobStatus::kQueued);
  CHECK_FALSE(store->get_result(id));

  const std::optional<Job> claimed = store->claim_next_queued();
  REQUIRE(claimed);
  CHECK(claimed->id == id);
  CHECK(claimed->status == JobStatus::kRunning);
  CHECK(claimed->attempts == 1);
  CHECK(claimed->started);
  CHECK(claimed->phase == JobPhase::kFitting);
  CHECK_FALSE(claimed->expected_finish);
  CHECK_FALSE(store->claim_next_queued());

  CHECK(store->update_progress(id, JobPhase::kMarching, 0.25, 1.8e9));
  CHECK(store->get_job(id)->progress == 0.25);
  CHECK(store->get_job(id)->phase == JobPhase::kMarching);
  CHECK(store->get_job(id)->expected_finish == 1.8e9);
  CHECK(store->update_progress(id, JobPhase::kChecking, 1.0));
  CHECK(store->get_job(id)->phase == JobPhase::kChecking);
  CHECK_FALSE(store->get_job(id)->expected_finish);
  CHECK_THROWS_AS(store->update_progress(id, JobPhase::kMarching, 1.5), std::invalid_argument);

  const JobTransition finished = store->finish_job(id, R"({"t":[0]})", R"("abc")");
  CHECK(finished.changed);
  REQUIRE(finished.job);
  CHECK(finished.job->status == JobStatus::kSucceeded);
  CHECK(finished.job->progress == 1.0);
  CHECK_FALSE(finished.job->phase);
  CHECK(finished.job->finished);
  const std::optional<JobResult> result = store->get_result(id);
  REQUIRE(result);
  CHECK(result->body == R"({"t":[0]})");
  CHECK(result->etag == R"("abc")");

  const JobTransition cancel = store->cancel_job(id);
  CHECK_FALSE(cancel.changed);
  CHECK(cancel.job->status == JobStatus::kSucceeded);
  CHECK_FALSE(store->fail_job(id, "late").changed);
  CHECK_FALSE(store->finish_job(id, "{}", "again").changed);
  CHECK(store->get_result(id)->etag == R"("abc")");
}

TEST_CASE("a cancelled job can be neither claimed, advanced nor finished", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  const std::string queued = store->create_job(new_job_id(), "{}").id;
  const JobTransition cancelled = store->cancel_job(queued);
  CHECK(cancelled.changed);
  CHECK(cancelled.job->status == JobStatus::kCancelled);
  CHECK(cancelled.job->finished);
  CHECK_FALSE(store->claim_next_queued());

  const std::string running = store->create_job(new_job_id(), "{}").id;
  REQUIRE(store->claim_next_queued());
  CHECK(store->cancel_job(running).changed);
  CHECK_FALSE(store->update_progress(running, JobPhase::kMarching, 0.5));
  CHECK_FALSE(store->finish_job(running, "{}", "etag").changed);
  CHECK_FALSE(store->get_result(running));
  CHECK_FALSE(store->cancel_job(running).changed);

  const JobTransition unknown = store->cancel_job("no-such-job");
  CHECK_FALSE(unknown.changed);
  CHECK_FALSE(unknown.job);
}

TEST_CASE("failing a job records the reason, from queued or running only", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  const std::string id = store->create_job(new_job_id(), "{}").id;
  const JobTransition failed = store->fail_job(id, "fit did not converge");
  CHECK(failed.changed);
  CHECK(failed.job->status == JobStatus::kFailed);
  CHECK(failed.job->error == "fit did not converge");
  CHECK_FALSE(store->fail_job(id, "twice").changed);
  CHECK(store->get_job(id)->error == "fit did not converge");
}

TEST_CASE("claims take the oldest queued job first", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  std::vector<std::string> ids;
  for (int i = 0; i < 5; ++i) ids.push_back(store->create_job(new_job_id(), "{}").id);
  store->cancel_job(ids[1]);
  CHECK(store->claim_next_queued()->id == ids[0]);
  CHECK(store->claim_next_queued()->id == ids[2]);
  CHECK(store->claim_next_queued()->id == ids[3]);
  CHECK(store->claim_next_queued()->id == ids[4]);
  CHECK_FALSE(store->claim_next_queued());
}

TEST_CASE("4 concurrent claimers claim each queued job exactly once", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  constexpr int kJobs = 40;
  constexpr int kClaimers = 4;
  std::set<std::string> created;
  for (int i = 0; i < kJobs; ++i) created.insert(store->create_job(new_job_id(), "{}").id);

  std::mutex claimed_mutex;
  std::vector<std::string> claimed;
  std::latch start(kClaimers);
  std::vector<std::thread> claimers;
  for (int c = 0; c < kClaimers; ++c) {
    claimers.emplace_back([&] {
      start.arrive_and_wait();
      while (std::optional<Job> job = store->claim_next_queued()) {
        std::lock_guard lock(claimed_mutex);
        claimed.push_back(job->id);
      }
    });
  }
  for (std::thread& claimer : claimers) claimer.join();
  CHECK(claimed.size() == kJobs);
  CHECK(std::set<std::string>(claimed.begin(), claimed.end()) == created);
  CHECK(store->count_jobs_with_status(JobStatus::kRunning) == kJobs);
  CHECK(store->count_jobs_with_status(JobStatus::kQueued) == 0);
}

TEST_CASE("recovery re-queues interrupted jobs and fails them after max attempts", "[store]") {
  TempDirectory directory;
  const std::string path = directory.file("store.db");
  constexpr int kMaxAttempts = 3;
  std::string interrupted;
  std::string waiting;
  std::string done;
  {
    auto store = Store::open(path);
    done = store->create_job(new_job_id(), "{}").id;
    store->claim_next_queued();
    store->finish_job(done, "{}", "etag");
    interrupted = store->create_job(new_job_id(), "{}").id;
    waiting = store->create_job(new_job_id(), "{}").id;
  }
  for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
    auto store = Store::open(path);  // a service starting again
    const std::optional<Job> claimed = store->claim_next_queued();
    REQUIRE(claimed);
    REQUIRE(claimed->id == interrupted);
    REQUIRE(claimed->attempts == attempt);
    store->update_progress(interrupted, JobPhase::kMarching, 0.5);
    // The process dies here, leaving the job running; the next start recovers.
    const RecoveryCounts counts = Store::open(path)->recover_after_restart(kMaxAttempts);
    const Job job = *store->get_job(interrupted);
    if (attempt < kMaxAttempts) {
      CHECK(counts.requeued == 1);
      CHECK(counts.failed == 0);
      CHECK(job.status == JobStatus::kQueued);
      CHECK(job.progress == 0.0);
    } else {
      CHECK(counts.requeued == 0);
      CHECK(counts.failed == 1);
      CHECK(job.status == JobStatus::kFailed);
      CHECK(job.error == "interrupted 3 times by a service restart");
      CHECK(job.finished);
    }
  }
  auto store = Store::open(path);
  CHECK(store->get_job(waiting)->status == JobStatus::kQueued);
  CHECK(store->get_job(waiting)->attempts == 0);
  CHECK(store->get_job(done)->status == JobStatus::kSucceeded);
  CHECK(store->recover_after_restart(kMaxAttempts).requeued == 0);
}

TEST_CASE("listing jobs walks every job once, newest first, and counts by status", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  std::vector<std::string> newest_first;
  for (int i = 0; i < 7; ++i) {
    newest_first.insert(newest_first.begin(), store->create_job(new_job_id(), "{}").id);
  }
  store->cancel_job(newest_first.back());
  std::vector<std::string> walked;
  Page<Job> page = store->list_jobs(std::nullopt, 3);
  for (;;) {
    for (const Job& job : page.items) walked.push_back(job.id);
    if (page.next_cursor.empty() || walked.size() > newest_first.size()) break;
    page = store->list_jobs(page.next_cursor, 3);
  }
  CHECK(walked == newest_first);
  CHECK(store->count_jobs_with_status(JobStatus::kQueued) == 6);
  CHECK(store->count_jobs_with_status(JobStatus::kCancelled) == 1);
  CHECK(store->count_jobs_with_status(JobStatus::kSucceeded) == 0);
}

TEST_CASE("job ids are 32 hex digits and do not repeat", "[store]") {
  std::set<std::string> ids;
  for (int i = 0; i < 1000; ++i) {
    const std::string id = new_job_id();
    CHECK(id.size() == 32);
    CHECK(id.find_first_not_of("0123456789abcdef") == std::string::npos);
    ids.insert(id);
  }
  CHECK(ids.size() == 1000);
}

TEST_CASE("job statuses have their API names", "[store]") {
  for (const char* name : {"queued", "running", "succeeded", "failed", "cancelled"}) {
    const std::optional<JobStatus> status = parse_job_status(name);
    REQUIRE(status);
    CHECK(to_string(*status) == name);
  }
  CHECK_FALSE(parse_job_status("done"));
}

TEST_CASE("a healthy store answers ping and passes the integrity check", "[store]") {
  TempDirectory directory;
  auto store = Store::open(directory.file("store.db"));
  CHECK(store->ping());
  CHECK(store->integrity_check() == "ok");
}

// The child's work until it is killed: cache fits and run jobs through their whole life, in a
// tight loop. Tells the parent through `ready` once the first round of writes is committed.
[[noreturn]] void write_until_killed(const std::string& path, int round, int ready) {
  try {
    auto store = Store::open(path);
    const std::string body(4096, 'x');
    for (int i = 0;; ++i) {
      const std::string name = std::to_string(round) + "-" + std::to_string(i);
      store->insert_fit_if_absent(fit_key(name), body);
      store->create_job(new_job_id(), "{}");
      if (std::optional<Job> job = store->claim_next_queued()) {
        store->update_progress(job->id, JobPhase::kMarching, 0.5);
        store->finish_job(job->id, body, name);
      }
      if (i == 0 && write(ready, "1", 1) != 1) _exit(2);
    }
  } catch (...) {
    _exit(1);
  }
}

TEST_CASE("a store killed in the middle of writes reopens intact", "[store]") {
  TempDirectory directory;
  const std::string path = directory.file("store.db");
  Store::open(path);
  std::mt19937 generator(std::random_device{}());
  std::uniform_int_distribution<int> delay_us(1000, 30000);
  constexpr int kRounds = 6;
  for (int round = 0; round < kRounds; ++round) {
    int ready[2];
    REQUIRE(pipe(ready) == 0);
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      close(ready[0]);
      write_until_killed(path, round, ready[1]);
    }
    close(ready[1]);
    char byte = 0;
    const bool started = read(ready[0], &byte, 1) == 1;
    close(ready[0]);
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(generator)));
    kill(child, SIGKILL);
    int status = 0;
    REQUIRE(waitpid(child, &status, 0) == child);
    REQUIRE(started);
    REQUIRE(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == SIGKILL);
  }

  auto store = Store::open(path);
  CHECK(store->integrity_check() == "ok");
  CHECK(std::stoi(inspect(path, "SELECT COUNT(*) FROM fits")) >= kRounds);
  CHECK(store->count_jobs_with_status(JobStatus::kSucceeded) >= kRounds);
  CHECK(inspect(path,
                "SELECT COUNT(*) FROM jobs LEFT JOIN results ON results.job_id = jobs.id "
                "WHERE jobs.status = 'succeeded' AND results.job_id IS NULL") == "0");
  CHECK(inspect(path,
                "SELECT COUNT(*) FROM results LEFT JOIN jobs ON results.job_id = jobs.id "
                "WHERE jobs.status IS NOT 'succeeded'") == "0");
  CHECK(inspect(path, "SELECT COUNT(*) FROM fits WHERE body IS NULL OR body = ''") == "0");
  store->recover_after_restart(3);
  CHECK(store->count_jobs_with_status(JobStatus::kRunning) == 0);
}

}  // namespace
}  // namespace indicial::service
