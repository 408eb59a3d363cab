// The job queue: jobs move queued -> running -> succeeded | failed | cancelled, each move a
// compare-and-set (UPDATE ... WHERE id = ? AND status IN (...)) inside one write transaction.

#include <array>
#include <cmath>
#include <stdexcept>

#include "hex.h"
#include "sqlite_connection.h"
#include "store.h"
#include "store_internal.h"

namespace indicial::service {
namespace {

using detail::in_write_transaction;

constexpr char kJobList = 'j';

constexpr std::array<std::string_view, 5> kStatusNames = {"queued", "running", "succeeded",
                                                          "failed", "cancelled"};
constexpr std::array<std::string_view, 2> kKindNames = {"march", "sweep"};
constexpr std::array<std::string_view, 4> kPhaseNames = {"fitting", "marching", "checking",
                                                         "storing"};

const std::string kJobColumns =
    "id, status, progress, request, created, started, finished, error, attempts, seq, owner, "
    "phase, expected_finish, kind";
const std::string kReturningJob = " RETURNING " + kJobColumns;
constexpr int kSeqColumn = 9;

std::optional<JobPhase> stored_phase(const std::optional<std::string>& name) {
  if (!name) return std::nullopt;
  return parse_job_phase(*name);
}

Job read_job(const sqlite::Query& query) {
  const std::optional<JobStatus> status = parse_job_status(query.text(1));
  if (!status) throw std::runtime_error("job " + query.text(0) + " has an unknown status");
  return Job{query.text(0),
             *status,
             query.real(2),
             query.text(3),
             query.text(4),
             query.optional_text(5),
             query.optional_text(6),
             query.optional_text(7),
             static_cast<int>(query.integer(8)),
             query.optional_text(10),
             stored_phase(query.optional_text(11)),
             query.optional_real(12),
             query.text(13) == kKindNames[1] ? JobKind::kSweep : JobKind::kMarch};
}

std::optional<Job> first_job(sqlite::Query& query) {
  if (!query.step()) return std::nullopt;
  return read_job(query);
}

std::optional<Job> select_job(sqlite::Connection& connection, const std::string& id) {
  static const std::string sql = "SELECT " + kJobColumns + " FROM jobs WHERE id = ?1";
  return first_job(connection.query(sql).bind_text(1, id));
}

// The outcome of a compare-and-set UPDATE ... RETURNING on the job `id`.
JobTransition compare_and_set(sqlite::Connection& connection, const std::string& id,
                              sqlite::Query& update) {
  if (std::optional<Job> moved = first_job(update)) return JobTransition{true, std::move(moved)};
  return JobTransition{false, select_job(connection, id)};
}

}  // namespace

std::string_view to_string(JobStatus status) {
  return kStatusNames[static_cast<std::size_t>(status)];
}

std::optional<JobStatus> parse_job_status(std::string_view text) {
  for (std::size_t i = 0; i < kStatusNames.size(); ++i) {
    if (kStatusNames[i] == text) return static_cast<JobStatus>(i);
  }
  return std::nullopt;
}

std::string_view to_string(JobKind kind) { return kKindNames[static_cast<std::size_t>(kind)]; }

std::string_view to_string(JobPhase phase) { return kPhaseNames[static_cast<std::size_t>(phase)]; }

std::optional<JobPhase> parse_job_phase(std::string_view text) {
  for (std::size_t i = 0; i < kPhaseNames.size(); ++i) {
    if (kPhaseNames[i] == text) return static_cast<JobPhase>(i);
  }
  return std::nullopt;
}

Job Store::create_job(const std::string& id, const std::string& request,
                      const std::optional<std::string>& owner, JobKind kind) {
  static const std::string sql =
      "INSERT INTO jobs (id, status, progress, request, created, attempts, seq, owner, kind) "
      "VALUES (?1, 'queued', 0, ?2, ?3, 0, (SELECT COALESCE(MAX(seq), 0) + 1 FROM jobs), ?4, "
      "?5)" +
      kReturningJob;
  return in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
    sqlite::Query insert = connection.query(sql);
    insert.bind_text(1, id).bind_text(2, request).bind_text(3, utc_now());
    insert.bind_text(5, to_string(kind));
    if (owner) insert.bind_text(4, *owner);
    return *first_job(insert);
  });
}

std::optional<Job> Store::get_job(const std::string& id) const {
  sqlite::ConnectionPool::Lease connection = pool_->acquire();
  return select_job(*connection, id);
}

Page<Job> Store::list_jobs(const std::optional<std::string>& cursor, int limit,
                           const std::optional<std::string>& owner, JobKind kind) const {
  static const std::string sql =
      "SELECT " + kJobColumns +
      " FROM jobs WHERE seq < ?1 AND (?3 IS NULL OR owner = ?3) AND kind = ?4 "
      "ORDER BY seq DESC LIMIT ?2";
  detail::require_positive_limit(limit);
  const std::int64_t before = detail::decode_cursor(kJobList, cursor);
  sqlite::ConnectionPool::Lease connection = pool_->acquire();
  sqlite::Query query = connection->query(sql);
  query.bind_integer(1, before).bind_integer(2, limit + 1).bind_text(4, to_string(kind));
  if (owner) query.bind_text(3, *owner);
  return detail::read_page<Job>(query, limit, kSeqColumn, kJobList, read_job);
}

std::int64_t Store::count_jobs_with_status(JobStatus status,
                                           const std::optional<std::string>& owner) const {
  sqlite::ConnectionPool::Lease connection = pool_->acquire();
  sqlite::Query query = connection->query(
      "SELECT COUNT(*) FROM jobs WHERE status = ?1 AND (?2 IS NULL OR owner = ?2)");
  query.bind_text(1, to_string(status));
  if (owner) query.bind_text(2, *owner);
  query.step();
  return query.integer(0);
}

std::optional<Job> Store::claim_next_queued() {
  static const std::string sql =
      "UPDATE jobs SET status = 'running', phase = 'fitting', expected_finish = NULL, "
      "started = ?1, finished = NULL, error = NULL, progress = 0, attempts = attempts + 1 "
      "WHERE id = (SELECT id FROM jobs WHERE status = 'queued' ORDER BY seq LIMIT 1) "
      "AND status = 'queued'" +
      kReturningJob;
  return in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
    return first_job(connection.query(sql).bind_text(1, utc_now()));
  });
}

bool Store::update_progress(const std::string& id, JobPhase phase, double progress,
                            std::optional<double> expected_finish) {
  if (!(progress >= 0.0 && progress <= 1.0)) {
    throw std::invalid_argument("job progress must lie in [0, 1]");
  }
  return in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
    sqlite::Query update = connection.query(
        "UPDATE jobs SET progress = ?2, phase = ?3, expected_finish = ?4 "
        "WHERE id = ?1 AND status = 'running'");
    update.bind_text(1, id).bind_real(2, progress).bind_text(3, to_string(phase));
    if (expected_finish) update.bind_real(4, *expected_finish);
    update.run();
    return connection.changes() == 1;
  });
}

JobTransition Store::finish_job(const std::string& id, const std::string& result_body,
                                const std::string& etag) {
  static const std::string sql =
      "UPDATE jobs SET status = 'succeeded', phase = NULL, expected_finish = NULL, "
      "progress = 1, finished = ?2 "
      "WHERE id = ?1 AND status = 'running'" +
      kReturningJob;
  // A large body is written part by part, each part in a transaction of its own, so that no
  // transaction holds the write lock for long; the job then succeeds in one short transaction.
  const std::size_t parts =
      result_body.size() > kResultPartBytes ? stage_result_parts(id, result_body) : 0;
  return in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
    JobTransition transition = compare_and_set(
        connection, id, connection.query(sql).bind_text(1, id).bind_text(2, utc_now()));
    if (transition.changed) {
      connection.query("INSERT INTO results (job_id, body, etag, parts) VALUES (?1, ?2, ?3, ?4)")
          .bind_text(1, id)
          .bind_text(2, parts > 0 ? std::string_view("") : std::string_view(result_body))
          .bind_text(3, etag)
          .bind_integer(4, static_cast<std::int64_t>(parts))
          .run();
    } else {
      connection.query("DELETE FROM result_parts WHERE job_id = ?1").bind_text(1, id).run();
    }
    return transition;
  });
}

std::size_t Store::stage_result_parts(const std::string& id, const std::string& body) {
  const std::size_t parts = (body.size() + kResultPartBytes - 1) / kResultPartBytes;
  for (std::size_t part = 0; part < parts; ++part) {
    const std::string_view bytes =
        std::string_view(body).substr(part * kResultPartBytes, kResultPartBytes);
    in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
      connection
          .query("INSERT OR REPLACE INTO result_parts (job_id, part, bytes) VALUES (?1, ?2, ?3)")
          .bind_text(1, id)
          .bind_integer(2, static_cast<std::int64_t>(part))
          .bind_text(3, bytes)
          .run();
      return true;
    });
  }
  return parts;
}

JobTransition Store::fail_job(const std::string& id, const std::string& reason) {
  static const std::string sql =
      "UPDATE jobs SET status = 'failed', phase = NULL, expected_finish = NULL, "
      "error = ?2, finished = ?3 "
      "WHERE id = ?1 AND status IN ('queued', 'running')" +
      kReturningJob;
  return in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
    return compare_and_set(
        connection, id,
        connection.query(sql).bind_text(1, id).bind_text(2, reason).bind_text(3, utc_now()));
  });
}

JobTransition Store::cancel_job(const std::string& id) {
  static const std::string sql =
      "UPDATE jobs SET status = 'cancelled', phase = NULL, expected_finish = NULL, finished = ?2 "
      "WHERE id = ?1 AND status IN ('queued', 'running')" +
      kReturningJob;
  return in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
    return compare_and_set(connection, id,
                           connection.query(sql).bind_text(1, id).bind_text(2, utc_now()));
  });
}

std::optional<JobResult> Store::get_result(const std::string& job_id) const {
  sqlite::ConnectionPool::Lease connection = pool_->acquire();
  sqlite::Query query =
      connection->query("SELECT body, etag, plot, parts FROM results WHERE job_id = ?1");
  query.bind_text(1, job_id);
  if (!query.step()) return std::nullopt;
  JobResult result{query.text(0), query.text(1), query.optional_text(2)};
  if (query.integer(3) > 0) {
    sqlite::Query parts =
        connection->query("SELECT bytes FROM result_parts WHERE job_id = ?1 ORDER BY part");
    parts.bind_text(1, job_id);
    while (parts.step()) result.body += parts.text(0);
  }
  return result;
}

bool Store::store_plot(const std::string& job_id, const std::string& svg) {
  return in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
    connection.query("UPDATE results SET plot = ?2 WHERE job_id = ?1")
        .bind_text(1, job_id)
        .bind_text(2, svg)
        .run();
    return connection.changes() == 1;
  });
}

RecoveryCounts Store::recover_after_restart(int max_attempts) {
  if (max_attempts < 1) throw std::invalid_argument("max_attempts must be at least 1");
  return in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
    RecoveryCounts counts;
    connection
        .query(
            "UPDATE jobs SET status = 'failed', phase = NULL, expected_finish = NULL, "
            "finished = ?2, error = 'interrupted ' || attempts || ' times by a service restart' "
            "WHERE status = 'running' AND attempts >= ?1")
        .bind_integer(1, max_attempts)
        .bind_text(2, utc_now())
        .run();
    counts.failed = connection.changes();
    connection
        .query(
            "UPDATE jobs SET status = 'queued', phase = NULL, expected_finish = NULL, "
            "started = NULL, progress = 0 "
            "WHERE status = 'running'")
        .run();
    counts.requeued = connection.changes();
    // Parts staged by a process that died before its job succeeded.
    connection
        .query(
            "DELETE FROM result_parts WHERE job_id NOT IN (SELECT job_id FROM results WHERE "
            "parts > 0)")
        .run();
    return counts;
  });
}

}  // namespace indicial::service
