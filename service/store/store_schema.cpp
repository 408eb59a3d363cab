// The store's schema, as the ordered list of migrations that build it. Append new migrations;
// never edit one that has shipped.
#include "store_internal.h"

namespace indicial::service::detail {

const std::vector<std::string>& store_migrations() {
  static const std::vector<std::string> migrations = {
      // 1: fits cache, jobs and their results.
      R"sql(
CREATE TABLE fits (
  id TEXT PRIMARY KEY,
  cache_key TEXT UNIQUE NOT NULL,
  engine_version TEXT NOT NULL,
  request TEXT NOT NULL,
  body TEXT NOT NULL CHECK (length(body) > 0),
  created TEXT NOT NULL,
  seq INTEGER NOT NULL UNIQUE
);
CREATE TABLE jobs (
  id TEXT PRIMARY KEY,
  status TEXT NOT NULL
    CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
  progress REAL NOT NULL DEFAULT 0 CHECK (progress BETWEEN 0 AND 1),
  request TEXT NOT NULL,
  created TEXT NOT NULL,
  started TEXT,
  finished TEXT,
  error TEXT,
  attempts INTEGER NOT NULL DEFAULT 0 CHECK (attempts >= 0),
  seq INTEGER NOT NULL UNIQUE
);
CREATE INDEX jobs_by_status ON jobs (status, seq);
CREATE TABLE results (
  job_id TEXT PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
  body TEXT NOT NULL,
  etag TEXT NOT NULL
);
)sql",
      // 2: large results in parts, the rendered plot of a result, and the table the write
      // probe fills and empties.
      R"sql(
ALTER TABLE results ADD COLUMN plot TEXT;
ALTER TABLE results ADD COLUMN parts INTEGER NOT NULL DEFAULT 0 CHECK (parts >= 0);
CREATE TABLE result_parts (
  job_id TEXT NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
  part INTEGER NOT NULL CHECK (part >= 0),
  bytes TEXT NOT NULL,
  PRIMARY KEY (job_id, part)
);
CREATE TABLE write_probe (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  room BLOB NOT NULL
);
)sql",
      // 3: the fields a fit listing shows, as JSON text taken from the body once (listing
      // reads no body).
      R"sql(
ALTER TABLE fits ADD COLUMN listed_cascade TEXT;
ALTER TABLE fits ADD COLUMN listed_ibpa_deg TEXT;
ALTER TABLE fits ADD COLUMN listed_fit TEXT;
ALTER TABLE fits ADD COLUMN listed_blades TEXT;
UPDATE fits SET listed_cascade = body -> '$.cascade', listed_ibpa_deg = body -> '$.ibpa_deg',
  listed_fit = body -> '$.fit', listed_blades = body -> '$.blades' WHERE json_valid(body);
)sql",
      // 4: what a running job is doing, and when its march is expected to end.
      R"sql(
ALTER TABLE jobs ADD COLUMN phase TEXT
  CHECK (phase IN ('fitting', 'marching', 'checking', 'storing'));
ALTER TABLE jobs ADD COLUMN expected_finish REAL;
)sql",
      // 5: the owner of a job, the name of the API token that submitted it (NULL: none).
      R"sql(
ALTER TABLE jobs ADD COLUMN owner TEXT;
CREATE INDEX jobs_by_owner ON jobs (owner, seq);
)sql",
      // 6: the kind of a job, and the durable state of a sweep: its reference (tuned rotor and
      // warnings) and the records of the samples done.
      R"sql(
ALTER TABLE jobs ADD COLUMN kind TEXT NOT NULL DEFAULT 'march' CHECK (kind IN ('march', 'sweep'));
CREATE INDEX jobs_by_kind ON jobs (kind, seq);
CREATE TABLE sweep_references (
  job_id TEXT PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
  reference TEXT NOT NULL
);
CREATE TABLE sweep_samples (
  job_id TEXT NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
  sample_index INTEGER NOT NULL CHECK (sample_index >= 0),
  record TEXT NOT NULL,
  PRIMARY KEY (job_id, sample_index)
);
)sql",
  };
  return migrations;
}

}  // namespace indicial::service::detail
