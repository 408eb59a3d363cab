// One owner per database: the lock a serving process holds, and the SQLite application_id that
// tells this service's databases from other programs' files.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "app_fixture.h"
#include "database_lock.h"
#include "run_binary.h"
#include "sqlite_test_tools.h"
#include "store.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

// "INDC" in ASCII, as four bytes of a big-endian integer.
constexpr std::int64_t kIndc = ('I' << 24) | ('N' << 16) | ('D' << 8) | 'C';

// The first schema of this service, as databases made before the application id hold it.
const char* kFirstSchema = R"sql(
CREATE TABLE fits (id TEXT PRIMARY KEY, cache_key TEXT UNIQUE NOT NULL,
  engine_version TEXT NOT NULL, request TEXT NOT NULL, body TEXT NOT NULL CHECK (length(body) > 0),
  created TEXT NOT NULL, seq INTEGER NOT NULL UNIQUE);
CREATE TABLE jobs (id TEXT PRIMARY KEY, status TEXT NOT NULL, progress REAL NOT NULL DEFAULT 0,
  request TEXT NOT NULL, created TEXT NOT NULL, started TEXT, finished TEXT, error TEXT,
  attempts INTEGER NOT NULL DEFAULT 0, seq INTEGER NOT NULL UNIQUE);
CREATE TABLE results (job_id TEXT PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
  body TEXT NOT NULL, etag TEXT NOT NULL);
CREATE TABLE schema_version (version INTEGER NOT NULL);
INSERT INTO schema_version VALUES (1);
INSERT INTO jobs VALUES ('old', 'succeeded', 1, '{}', '2025-01-01T00:00:00.000Z', NULL, NULL,
  NULL, 1, 1);
INSERT INTO results VALUES ('old', '{"t":[]}', '"e"');
)sql";

}  // namespace

TEST_CASE("a new database carries the service's SQLite application_id", "[ownership]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "new.db").string();
  Store::open(path);
  CHECK(query_integer(path, "PRAGMA application_id") == kIndc);
  Store::open(path);  // and opens again
}

TEST_CASE("a database of this service made before the application_id is kept and marked",
          "[ownership]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "old.db").string();
  execute_sql(path, kFirstSchema);
  REQUIRE(query_integer(path, "PRAGMA application_id") == 0);
  auto store = Store::open(path);
  CHECK(query_integer(path, "PRAGMA application_id") == kIndc);
  CHECK(store->schema_version() > 1);
  const std::optional<JobResult> result = store->get_result("old");
  REQUIRE(result);
  CHECK(result->body == R"({"t":[]})");
  CHECK_FALSE(result->plot);
}

TEST_CASE("a fit stored before the listed columns existed is listed with its body's fields",
          "[ownership][store]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "old.db").string();
  execute_sql(path, std::string(kFirstSchema) +
                        "INSERT INTO fits VALUES ('f1', 'key', 'v', '{}', "
                        "'{\"id\":\"f1\",\"cascade\":{\"pitch\":1.5},\"ibpa_deg\":[0,90],"
                        "\"fit\":{\"poles\":2},\"terms\":[1,2,3]}', "
                        "'2025-01-01T00:00:00.000Z', 1);");
  auto store = Store::open(path);
  const auto fits = store->list_fits(std::nullopt, 5).items;
  REQUIRE(fits.size() == 1);
  CHECK(fits[0].id == "f1");
  CHECK(fits[0].cascade == std::optional<std::string>(R"({"pitch":1.5})"));
  CHECK(fits[0].ibpa_deg == std::optional<std::string>("[0,90]"));
  CHECK(fits[0].fit == std::optional<std::string>(R"({"poles":2})"));
  CHECK_FALSE(fits[0].blades);
}

TEST_CASE("a SQLite file of another program is refused and left byte for byte untouched",
          "[ownership]") {
  TemporaryFolder folder;
  const std::filesystem::path path = folder.path() / "other.db";
  SECTION("another program's tables") {
    execute_sql(path.string(),
                "CREATE TABLE invoices (id INTEGER PRIMARY KEY, total REAL);"
                "INSERT INTO invoices VALUES (1, 9.5);");
  }
  SECTION("this service's tables under another application_id") {
    execute_sql(path.string(), std::string(kFirstSchema) + "PRAGMA application_id = 7;");
  }
  const std::string before = file_bytes(path);
  CHECK_THROWS_AS(Store::open(path.string()), ForeignDatabase);
  CHECK(file_bytes(path) == before);
  CHECK_FALSE(std::filesystem::exists(path.string() + "-wal"));  // not switched to WAL
}

TEST_CASE("a database lock is exclusive, names its holder and is released with it", "[ownership]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "owned.db").string();
  {
    const DatabaseLock owner(path);
    try {
      const DatabaseLock second(path);
      FAIL("a second lock was granted");
    } catch (const DatabaseInUse& error) {
      CHECK(std::string(error.what()).find("pid " + std::to_string(::getpid())) !=
            std::string::npos);
    }
  }
  const DatabaseLock next(path);  // released: the next owner gets it
}

TEST_CASE("a second serve on a live database exits 1 naming the holder and leaves its jobs",
          "[ownership]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "live.db").string();
  std::string running_id;
  {
    auto store = Store::open(path);
    running_id = store->create_job(new_job_id(), "{}").id;
    REQUIRE(store->claim_next_queued());  // the first server is marching it
  }
  const DatabaseLock first_server(path);
  const indicial::testing::ProcessResult second =
      indicial::testing::run_indicial("serve --port 0 --db " + path, "");
  CHECK(second.exit_code == 1);
  CHECK(second.err.find("pid " + std::to_string(::getpid())) != std::string::npos);
  // No recovery ran: the first server's job is still running, claimed once.
  const std::optional<Job> job = Store::open(path)->get_job(running_id);
  REQUIRE(job);
  CHECK(job->status == JobStatus::kRunning);
  CHECK(job->attempts == 1);
}

TEST_CASE("jobs stored before owners existed migrate owned by nobody", "[ownership][store]") {
  TemporaryFolder folder;
  const std::string path = (folder.path() / "old.db").string();
  execute_sql(path, kFirstSchema);
  auto store = Store::open(path);
  const std::optional<Job> old = store->get_job("old");
  REQUIRE(old);
  CHECK_FALSE(old->owner);
  const Job mine = store->create_job(new_job_id(), "{}", std::string("alice"));
  CHECK(mine.owner == std::optional<std::string>("alice"));
  CHECK(store->list_jobs(std::nullopt, 10).items.size() == 2);
  const auto owned = store->list_jobs(std::nullopt, 10, std::string("alice")).items;
  REQUIRE(owned.size() == 1);
  CHECK(owned[0].id == mine.id);
  CHECK(store->list_jobs(std::nullopt, 10, std::string("bob")).items.empty());
}
