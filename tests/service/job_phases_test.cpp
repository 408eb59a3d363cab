// A job's march tells its phases in order: fitting, marching (its fraction rising to 1), then
// checking; a progress that says stop ends it in whichever phase it is.
#include <catch2/catch.hpp>
#include <vector>

#include "app_fixture.h"
#include "job_request.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

struct Report {
  JobPhase phase;
  double progress;
};

Json short_job() {
  Json job = job_request();
  job["time"] = {{"end", 0.01}, {"steps", 400}};
  return job;
}

}  // namespace

TEST_CASE("a job's march reports fitting, then marching up to 1, then checking", "[jobs]") {
  std::vector<Report> reports;
  const auto result =
      job_result_document(short_job(), Limits{}, nullptr, [&](JobPhase phase, double progress) {
        reports.push_back({phase, progress});
        return true;
      });
  REQUIRE(result);
  REQUIRE(reports.size() >= 4);
  CHECK(reports.front().phase == JobPhase::kFitting);
  CHECK(reports.back().phase == JobPhase::kChecking);
  for (std::size_t i = 1; i < reports.size(); ++i) {
    CHECK(reports[i].phase >= reports[i - 1].phase);  // phases never go back
    if (reports[i].phase == reports[i - 1].phase) {
      CHECK(reports[i].progress >= reports[i - 1].progress);
    }
  }
  const Report& marched = reports[reports.size() - 2];
  CHECK(marched.phase == JobPhase::kMarching);
  CHECK(marched.progress == 1.0);
}

TEST_CASE("a job told to stop while checking gives no result", "[jobs]") {
  const auto result =
      job_result_document(short_job(), Limits{}, nullptr,
                          [](JobPhase phase, double) { return phase != JobPhase::kChecking; });
  CHECK_FALSE(result);
}
