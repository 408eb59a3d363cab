// The service's persistent store, one SQLite file shared by the HTTP service and the command
// line: the fits cache, the job queue and the job results.
//
// One Store is shared by all threads of a process. Each call borrows a connection of its own from
// a pool, so no SQLite connection is used by two threads at once; several processes may open the
// same file. Every write is one BEGIN IMMEDIATE transaction and every job state change is a
// compare-and-set that reports whether it happened. Failures of SQLite surface as
// sqlite::Error (a std::runtime_error).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "job_phase.h"

namespace indicial::service {

namespace sqlite {
class ConnectionPool;
}

struct StoreOptions {
  int busy_timeout_ms = 5000;  // how long a call waits for another writer's lock before failing
  // false: synchronous=NORMAL. In WAL mode a commit then survives any crash of the process
  // (SIGKILL, abort); an OS crash or power loss may roll back the last commits, never corrupt.
  // true: synchronous=FULL, which also survives power loss at the cost of an fsync per commit.
  bool sync_every_commit = false;
  // A quota on the database file in pages of 4 kB (SQLite's max_page_count); 0: none. A write
  // that would grow the file beyond it fails as on a full disk.
  int max_pages = 0;
};

// A write the database cannot take now, for a reason outside the request: the disk (or the
// quota) is full, the file or its folder became read-only or failed to write, or another writer
// held the lock past the busy timeout. The same write may succeed later; nothing was changed.
class StoreUnavailable : public std::runtime_error {
 public:
  enum class Reason { kFull, kReadOnly, kIo, kBusy };
  StoreUnavailable(Reason reason, const std::string& message)
      : std::runtime_error(message), reason_(reason) {}
  Reason reason() const { return reason_; }

 private:
  Reason reason_;
};

// One page of a newest-first list.
template <class Item>
struct Page {
  std::vector<Item> items;
  std::string next_cursor;  // opaque; pass it back for the next page; empty on the last page
};

// A list cursor that was not handed out by the same list.
class InvalidCursor : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Store::open was given a SQLite file of another program; nothing was written to it.
class ForeignDatabase : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What identifies a fit before it is computed.
struct FitKey {
  std::string id;              // public resource id, e.g. short_id(canonical request)
  std::string cache_key;       // e.g. sha256_hex of the canonical request and engine version
  std::string engine_version;  // version of the engine that computes the fit
  std::string request;         // canonical JSON of the request
};

struct StoredFit {
  std::string id;
  std::string cache_key;
  std::string engine_version;
  std::string request;  // canonical JSON
  std::string body;     // the response JSON without its "cache" field
  std::string created;  // ISO-8601 UTC, e.g. 2026-01-31T12:00:00.000Z
};

// A fit as listed: everything but the body, and the fields of a JSON body that a listing shows
// as JSON text (absent when the body lacks them or is not JSON).
struct FitSummary {
  std::string id;
  std::string cache_key;
  std::string engine_version;
  std::string request;
  std::string created;
  std::optional<std::string> cascade;   // the body's "cascade"
  std::optional<std::string> ibpa_deg;  // its "ibpa_deg"
  std::optional<std::string> fit;       // its "fit" (the settings)
  std::optional<std::string> blades;    // its "blades"
};

struct FitInsertion {
  StoredFit fit;  // the row that is stored, whether or not this call inserted it
  bool inserted;
};

struct FitLookup {
  StoredFit fit;
  bool hit;  // true when this call did not run the computation
};

enum class JobStatus { kQueued, kRunning, kSucceeded, kFailed, kCancelled };

// What a job computes: a march of a rotor (POST /v1/jobs) or a mistuning sweep (POST
// /v1/sweeps). Both kinds share the queue, its limits, the runner and recovery.
enum class JobKind { kMarch, kSweep };

std::string_view to_string(JobKind kind);  // "march", "sweep"

std::string_view to_string(JobStatus status);  // "queued", "running", ...
std::optional<JobStatus> parse_job_status(std::string_view text);

struct Job {
  std::string id;
  JobStatus status;
  double progress;                        // 0..1
  std::string request;                    // JSON as submitted
  std::string created;                    // ISO-8601 UTC
  std::optional<std::string> started;     // when last claimed by a runner
  std::optional<std::string> finished;    // when it reached succeeded, failed or cancelled
  std::optional<std::string> error;       // why it failed
  int attempts;                           // how many times a runner has claimed it
  std::optional<std::string> owner = {};  // the name of the token that submitted it, if any
  std::optional<JobPhase> phase = {};     // while running: what it is doing
  // While marching: when the march is expected to end, in seconds since the Unix epoch.
  std::optional<double> expected_finish = {};
  JobKind kind = JobKind::kMarch;
};

struct JobResult {
  std::string body;
  std::string etag;
  std::optional<std::string> plot;  // the plot.svg of the result, once rendered
};

// The outcome of a compare-and-set on a job.
struct JobTransition {
  bool changed;            // the job was in an allowed state and has moved
  std::optional<Job> job;  // the job as it now stands; nullopt when no job has the id
};

struct RecoveryCounts {
  int requeued = 0;
  int failed = 0;
};

// The largest result stored in one piece (1 MiB); larger ones are stored in parts of this size.
inline constexpr std::size_t kResultPartBytes = 1 << 20;

class Store {
 public:
  // Opens the database file, creating it if absent, switches it to WAL and applies pending
  // schema migrations in one transaction. A new database is marked with this service's SQLite
  // application_id; one of this service's made before that mark (its four tables) gets it on
  // opening. Throws ForeignDatabase, writing nothing, for a non-empty file without the mark and
  // those tables, and std::runtime_error when the file's schema is newer than this program's.
  static std::unique_ptr<Store> open(const std::string& path, StoreOptions options = {});
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  // Fits cache.
  std::optional<StoredFit> find_fit(const std::string& id) const;
  std::optional<StoredFit> find_fit_by_key(const std::string& cache_key) const;
  // Stores the fit unless its cache key is present. Throws std::invalid_argument for an empty
  // body, std::runtime_error when the id already names a fit of another cache key.
  FitInsertion insert_fit_if_absent(const FitKey& key, const std::string& body);
  // The stored fit for the key, running `compute` (which returns the body) on a miss. No lock is
  // held while computing; concurrent callers of this Store wait for one computation, callers in
  // other processes may compute too, and exactly one row is stored and returned to all. An
  // exception from `compute` stores nothing and reaches every caller waiting on that computation.
  FitLookup get_or_compute_fit(const FitKey& key, const std::function<std::string()>& compute);
  Page<FitSummary> list_fits(const std::optional<std::string>& cursor, int limit) const;

  // Jobs. Lists are newest first; `limit` must be positive.
  // A queued job of `kind`, owned by `owner` when given.
  Job create_job(const std::string& id, const std::string& request,
                 const std::optional<std::string>& owner = std::nullopt,
                 JobKind kind = JobKind::kMarch);
  std::optional<Job> get_job(const std::string& id) const;
  // Every job of `kind`, or when `owner` is given only the ones it owns.
  Page<Job> list_jobs(const std::optional<std::string>& cursor, int limit,
                      const std::optional<std::string>& owner = std::nullopt,
                      JobKind kind = JobKind::kMarch) const;
  // Jobs in `status`, of every owner or only of `owner` when given.
  std::int64_t count_jobs_with_status(JobStatus status,
                                      const std::optional<std::string>& owner = std::nullopt) const;
  // queued -> running for the oldest queued job: sets started, adds one to attempts.
  std::optional<Job> claim_next_queued();
  // Only while running; false otherwise, which tells a runner its job was cancelled.
  // `expected_finish` is in seconds since the Unix epoch.
  bool update_progress(const std::string& id, JobPhase phase, double progress,
                       std::optional<double> expected_finish = std::nullopt);
  // running -> succeeded, storing the result in the same transaction; a result over
  // kResultPartBytes is first written in parts of that size, one transaction each.
  JobTransition finish_job(const std::string& id, const std::string& result_body,
                           const std::string& etag);
  JobTransition fail_job(const std::string& id, const std::string& reason);  // queued|running
  JobTransition cancel_job(const std::string& id);                           // queued|running
  std::optional<JobResult> get_result(const std::string& job_id) const;
  // Keeps the rendered plot.svg of a stored result; false when the job has no result.
  bool store_plot(const std::string& job_id, const std::string& svg);
  // For startup, while no runner is active on the file: jobs left running by a dead process go
  // back to queued when attempts < max_attempts, else fail as "interrupted N times by a service
  // restart".
  RecoveryCounts recover_after_restart(int max_attempts);

  // The samples of a sweep job (sweep_store.cpp), kept across restarts and cancellation.
  // The sweep's reference (the tuned rotor and the warnings, JSON text), written once per claim,
  // only while the job is running; false otherwise.
  bool store_sweep_reference(const std::string& job_id, const std::string& reference);
  std::optional<std::string> sweep_reference(const std::string& job_id) const;
  // Sample records (index, JSON text) in one transaction, while the job is running or once it is
  // cancelled; false otherwise. A record already stored is kept.
  bool store_sweep_samples(const std::string& job_id,
                           const std::vector<std::pair<int, std::string>>& records);
  // The stored records of a sweep job by index, ascending.
  std::vector<std::pair<int, std::string>> sweep_samples(const std::string& job_id) const;
  std::int64_t count_sweep_samples(const std::string& job_id) const;

  // Health.
  bool ping() const;  // SELECT 1 succeeds
  // False since a write failed as unavailable for want of room, a read-only file or an I/O
  // error, until a write probe (check_writable) succeeds.
  bool writable() const { return writable_; }
  // When writable() is false, tries a write probe (8 kB written and deleted in one commit);
  // returns writable().
  bool check_writable();
  std::string integrity_check() const;  // "ok", or SQLite's list of problems, one per line
  int schema_version() const;

 private:
  explicit Store(std::unique_ptr<sqlite::ConnectionPool> pool);
  // Writes `body` as parts of job `id`; returns how many.
  std::size_t stage_result_parts(const std::string& id, const std::string& body);

  std::unique_ptr<sqlite::ConnectionPool> pool_;
  std::atomic<bool> writable_{true};
  // Computations of fits in progress in this process, by cache key.
  std::mutex computing_mutex_;
  std::unordered_map<std::string, std::shared_future<StoredFit>> computing_;
};

}  // namespace indicial::service
