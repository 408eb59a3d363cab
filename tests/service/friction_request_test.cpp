// The "friction" object of a job: the shipped friction-damped example (a rotor that flutters with
// its root contacts stuck and with them free) settles into a bounded limit cycle, and the 422
// answers naming the field of bad friction input, also on the linear routes, which refuse it.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "app_fixture.h"
#include "job_request.h"
#include "schema_validator.h"

using indicial::service::SchemaValidator;
using indicial::service::testing::call;
using indicial::service::testing::forced_response_request;
using indicial::service::testing::Json;
using indicial::service::testing::RunningApp;
using indicial::service::testing::stability_request;

namespace {

Json example() {
  std::ifstream file(std::string(INDICIAL_SOURCE_DIR) +
                     "/clients/examples/friction_damped_rotor.json");
  return Json::parse(file);
}

// The largest |h| of blade 0 in quarter q (0..3) of the record.
double quarter_peak(const Json& result, int q) {
  const Json& h = result["blades"][0]["h"];
  const std::size_t quarter = h.size() / 4;
  double peak = 0.0;
  for (std::size_t i = q * quarter; i < (q + 1) * quarter; ++i) {
    peak = std::max(peak, std::abs(h[i].get<double>()));
  }
  return peak;
}

std::string rejected_pointer(const RunningApp& running, const std::string& route,
                             const Json& request) {
  const auto answer = call(running.app, "POST", route, request.dump());
  INFO(answer.body);
  CHECK(answer.status == 422);
  return Json::parse(answer.body)["errors"][0]["pointer"];
}

}  // namespace

TEST_CASE("the friction-damped example flutters without friction and settles with it",
          "[friction][app]") {
  const Json request = example();
  const indicial::service::Limits limits;
  const auto damped = indicial::service::job_result_document(request, limits, nullptr, nullptr);
  REQUIRE(damped);
  CHECK(SchemaValidator::published().validate("JobResult", *damped).empty());
  // A limit cycle: the last two quarters peak alike; the window's peak is at least the sampled one.
  const double last = quarter_peak(*damped, 3);
  CHECK(last == Approx(quarter_peak(*damped, 2)).epsilon(0.01));
  const Json& blade = (*damped)["friction"]["blades"][0];
  CHECK(blade["peak_h"].get<double>() >= last);
  CHECK(blade["peak_h"].get<double>() < 1.01 * last);
  CHECK(blade["dissipated_energy"].get<double>() > 0.0);
  CHECK((*damped)["blades"][0]["friction_lift"].size() == (*damped)["t"].size());
  CHECK(!damped->contains("stability"));  // no eigenvalue describes a nonlinear rotor
  // Without friction the same rotor flutters.
  Json free = request;
  free.erase("friction");
  const auto fluttering = indicial::service::job_result_document(free, limits, nullptr, nullptr);
  REQUIRE(fluttering);
  CHECK(quarter_peak(*fluttering, 3) > 100.0 * last);
  CHECK(!(*fluttering)["stability"]["stable"].get<bool>());
}

TEST_CASE("bad friction input gets 422 naming the field, and the linear routes refuse friction",
          "[friction][app]") {
  RunningApp running;
  Json request = example();
  request["friction"]["root"]["slip_force"] = -1.0;
  CHECK(rejected_pointer(running, "/v1/jobs", request) == "/friction/root/slip_force");
  request = example();
  request["friction"]["root"]["contact_stiffness"] = {1.0, 2.0, 3.0};
  CHECK(rejected_pointer(running, "/v1/jobs", request) == "/friction/root/contact_stiffness");
  request = example();
  request["friction"]["root"]["dof"] = "axial";
  CHECK(rejected_pointer(running, "/v1/jobs", request) == "/friction/root/dof");
  request = example();
  request["friction"] = Json::object();
  CHECK(rejected_pointer(running, "/v1/jobs", request) == "/friction");
  Json stability = stability_request();
  stability["friction"] = example()["friction"];
  CHECK(rejected_pointer(running, "/v1/stability", stability) == "/friction");
  Json forced = forced_response_request();
  forced["friction"] = example()["friction"];
  CHECK(rejected_pointer(running, "/v1/forced-response", forced) == "/friction");
}
