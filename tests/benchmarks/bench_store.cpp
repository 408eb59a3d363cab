// Prints the store's latencies: a fits cache hit, a fit insertion, and a whole job lifecycle
// (create, claim, progress, finish with result, read result), on a file in the temp directory.
#include <sqlite3.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include "canonical_json.h"
#include "digests.h"
#include "ids.h"
#include "store.h"

namespace {

using indicial::service::FitKey;
using indicial::service::Store;

using Clock = std::chrono::steady_clock;

// Mean wall time of one call of `work(i)` over `count` calls, in microseconds.
double mean_us(int count, const std::function<void(int)>& work) {
  const auto start = Clock::now();
  for (int i = 0; i < count; ++i) work(i);
  const std::chrono::duration<double, std::micro> elapsed = Clock::now() - start;
  return elapsed.count() / count;
}

FitKey key_of(int i) {
  const std::string request = R"({"blades":4,"case":)" + std::to_string(i) + "}";
  return FitKey{indicial::service::short_id(request), indicial::service::sha256_hex(request),
                "bench", request};
}

}  // namespace

int main() {
  namespace fs = std::filesystem;
  const fs::path directory =
      fs::temp_directory_path() / ("indicial-bench-store-" + std::to_string(getpid()));
  fs::create_directories(directory);
  {
    auto store = Store::open((directory / "store.db").string());
    const std::string fit_body(20000, 'f');  // about the size of a 4-blade, 2-pole fit response
    constexpr int kFits = 1000;
    const double insert_us =
        mean_us(kFits, [&](int i) { store->insert_fit_if_absent(key_of(i), fit_body); });
    const std::string hit_key = key_of(kFits / 2).cache_key;
    constexpr int kLookups = 10000;
    const double hit_us = mean_us(kLookups, [&](int) {
      if (!store->find_fit_by_key(hit_key)) std::abort();
    });
    const double miss_us = mean_us(kLookups, [&](int) {
      if (store->find_fit_by_key("absent")) std::abort();
    });
    const double page_us = mean_us(1000, [&](int) { store->list_fits(std::nullopt, 50); });

    const std::string job_request(2000, 'r');
    const std::string result_body(200000, 'b');  // about 4 blades x 4 series x 1000 samples
    constexpr int kJobs = 500;
    constexpr int kProgressUpdates = 10;
    const double lifecycle_us = mean_us(kJobs, [&](int i) {
      const std::string id = indicial::service::new_job_id();
      store->create_job(id, job_request);
      const auto job = store->claim_next_queued();
      for (int p = 1; p <= kProgressUpdates; ++p) {
        store->update_progress(job->id, indicial::service::JobPhase::kMarching,
                               p / double(kProgressUpdates));
      }
      store->finish_job(job->id, result_body, std::to_string(i));
      if (!store->get_result(id)) std::abort();
    });
    const double create_us = mean_us(
        kJobs, [&](int) { store->create_job(indicial::service::new_job_id(), job_request); });

    std::printf("store benchmark (SQLite %s, WAL, synchronous=NORMAL)\n", sqlite3_libversion());
    std::printf("  fit cache hit (find_fit_by_key, 20 kB body, %d lookups): %8.2f us\n", kLookups,
                hit_us);
    std::printf("  fit cache miss (find_fit_by_key, absent key):            %8.2f us\n", miss_us);
    std::printf("  fit insert (insert_fit_if_absent, one transaction):      %8.2f us\n", insert_us);
    std::printf("  list_fits page of 50 of %d:                             %8.2f us\n", kFits,
                page_us);
    std::printf("  job create (one transaction):                            %8.2f us\n", create_us);
    std::printf(
        "  job lifecycle (create, claim, %d progress, finish with 200 kB result, "
        "read result): %8.2f us\n",
        kProgressUpdates, lifecycle_us);
  }
  fs::remove_all(directory);
  return 0;
}
