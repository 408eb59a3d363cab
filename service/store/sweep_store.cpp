// The durable state of sweep jobs: the reference every sample is compared with and the records of
// the samples done. Each write is guarded by the job's status inside the write transaction: the
// reference is written only while the job runs; sample records also once it is cancelled, so that
// the batch a sweep was holding when it noticed its cancellation is kept with the others.

#include "sqlite_connection.h"
#include "store.h"
#include "store_internal.h"

namespace indicial::service {
namespace {

using detail::in_write_transaction;

bool has_status(sqlite::Connection& connection, const std::string& job_id,
                std::string_view statuses) {
  return connection.query("SELECT 1 FROM jobs WHERE id = ?1 AND instr(?2, status) > 0")
      .bind_text(1, job_id)
      .bind_text(2, statuses)
      .step();
}

}  // namespace

bool Store::store_sweep_reference(const std::string& job_id, const std::string& reference) {
  return in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
    if (!has_status(connection, job_id, "running")) return false;
    connection.query("INSERT OR REPLACE INTO sweep_references (job_id, reference) VALUES (?1, ?2)")
        .bind_text(1, job_id)
        .bind_text(2, reference)
        .run();
    return true;
  });
}

std::optional<std::string> Store::sweep_reference(const std::string& job_id) const {
  sqlite::ConnectionPool::Lease connection = pool_->acquire();
  sqlite::Query query =
      connection->query("SELECT reference FROM sweep_references WHERE job_id = ?1");
  query.bind_text(1, job_id);
  if (!query.step()) return std::nullopt;
  return query.text(0);
}

bool Store::store_sweep_samples(const std::string& job_id,
                                const std::vector<std::pair<int, std::string>>& records) {
  return in_write_transaction(*pool_, writable_, [&](sqlite::Connection& connection) {
    if (!has_status(connection, job_id, "running cancelled")) return false;
    for (const auto& [index, record] : records) {
      connection
          .query(
              "INSERT OR IGNORE INTO sweep_samples (job_id, sample_index, record) "
              "VALUES (?1, ?2, ?3)")
          .bind_text(1, job_id)
          .bind_integer(2, index)
          .bind_text(3, record)
          .run();
    }
    return true;
  });
}

std::vector<std::pair<int, std::string>> Store::sweep_samples(const std::string& job_id) const {
  sqlite::ConnectionPool::Lease connection = pool_->acquire();
  sqlite::Query query = connection->query(
      "SELECT sample_index, record FROM sweep_samples WHERE job_id = ?1 ORDER BY sample_index");
  query.bind_text(1, job_id);
  std::vector<std::pair<int, std::string>> records;
  while (query.step()) records.emplace_back(static_cast<int>(query.integer(0)), query.text(1));
  return records;
}

std::int64_t Store::count_sweep_samples(const std::string& job_id) const {
  sqlite::ConnectionPool::Lease connection = pool_->acquire();
  sqlite::Query query = connection->query("SELECT COUNT(*) FROM sweep_samples WHERE job_id = ?1");
  query.bind_text(1, job_id);
  query.step();
  return query.integer(0);
}

}  // namespace indicial::service
