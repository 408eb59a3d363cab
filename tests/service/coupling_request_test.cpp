// The "coupling" object of the rotor requests: the shipped shroud-coupled example through
// POST /v1/stability and `indicial stability`, a coupled forced response and march, and the 422
// answers naming the field of bad coupling input.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "app_fixture.h"
#include "job_request.h"
#include "run_binary.h"
#include "schema_validator.h"

using indicial::service::SchemaValidator;
using indicial::service::testing::call;
using indicial::service::testing::forced_response_request;
using indicial::service::testing::job_request;
using indicial::service::testing::Json;
using indicial::service::testing::RunningApp;
using indicial::service::testing::stability_request;
using indicial::testing::run_indicial;

namespace {

const std::string kExample =
    std::string(INDICIAL_SOURCE_DIR) + "/clients/examples/shroud_coupled_rotor.json";

Json example() {
  std::ifstream file(kExample);
  return Json::parse(file);
}

Json answered(const RunningApp& running, const std::string& route, const Json& request,
              const char* schema) {
  const auto answer = call(running.app, "POST", route, request.dump());
  INFO(answer.body.substr(0, 400));
  REQUIRE(answer.status == 200);
  Json document = Json::parse(answer.body);
  CHECK(SchemaValidator::published().validate(schema, document).empty());
  return document;
}

std::string rejected_pointer(const RunningApp& running, const std::string& route,
                             const Json& request) {
  const auto answer = call(running.app, "POST", route, request.dump());
  INFO(answer.body);
  CHECK(answer.status == 422);
  CHECK(answer.content_type == "application/problem+json");
  return Json::parse(answer.body)["errors"][0]["pointer"];
}

}  // namespace

TEST_CASE(
    "the shroud-coupled example's antiphase wave is the uncoupled rotor stiffened by 4 k on that "
    "wave",
    "[coupling][app]") {
  RunningApp running;
  const Json request = example();
  const int blades = request["blades"];
  const double k_h = request["coupling"]["bending_stiffness"];
  const double k_a = request["coupling"]["torsion_stiffness"];
  const Json coupled = answered(running, "/v1/stability", request, "StabilityResponse");
  CHECK(coupled["mistuned"].is_null());  // uniform coupling: the waves stay independent
  // The same rotor without coupling, its blades stiffened by 2 k (1 - cos 180 deg) = 4 k.
  Json stiffened = request;
  stiffened.erase("coupling");
  stiffened["structure"]["bending_stiffness"] =
      stiffened["structure"]["bending_stiffness"].get<double>() + 4.0 * k_h;
  stiffened["structure"]["torsion_stiffness"] =
      stiffened["structure"]["torsion_stiffness"].get<double>() + 4.0 * k_a;
  const Json reference = answered(running, "/v1/stability", stiffened, "StabilityResponse");
  Json free = request;
  free.erase("coupling");
  const Json uncoupled = answered(running, "/v1/stability", free, "StabilityResponse");
  const int antiphase = blades / 2;
  REQUIRE(coupled["tuned"][antiphase]["ibpa_deg"] == 180.0);
  for (int m = 0; m < 2; ++m) {
    const double f = coupled["tuned"][antiphase]["modes"][m]["frequency_hz"];
    const double zeta = coupled["tuned"][antiphase]["modes"][m]["damping_ratio"];
    CHECK(f == Approx(reference["tuned"][antiphase]["modes"][m]["frequency_hz"].get<double>())
                   .epsilon(1e-9));
    CHECK(zeta == Approx(reference["tuned"][antiphase]["modes"][m]["damping_ratio"].get<double>())
                      .epsilon(1e-8));
    // In phase the shroud does not deform: the uncoupled modes.
    CHECK(coupled["tuned"][0]["modes"][m]["frequency_hz"].get<double>() ==
          Approx(uncoupled["tuned"][0]["modes"][m]["frequency_hz"].get<double>()).epsilon(1e-12));
    CHECK(f > 1.05 * uncoupled["tuned"][antiphase]["modes"][m]["frequency_hz"].get<double>());
  }
  // The command line reads the same object.
  const auto cli = run_indicial("stability --input " + kExample, "");
  REQUIRE(cli.exit_code == 0);
  const Json printed = Json::parse(cli.out);
  CHECK(
      printed["tuned"][antiphase]["modes"][0]["frequency_hz"].get<double>() ==
      Approx(coupled["tuned"][antiphase]["modes"][0]["frequency_hz"].get<double>()).epsilon(1e-12));
}

TEST_CASE("mistuned coupling solves the whole rotor in the stability and forced response",
          "[coupling][app]") {
  RunningApp running;
  Json request = stability_request();
  request["coupling"] = {{"bending_stiffness", {3e4, 5e4, 4e4, 2e4}}, {"bending_damping", 2.0}};
  const Json stability = answered(running, "/v1/stability", request, "StabilityResponse");
  REQUIRE(stability["mistuned"].is_object());
  CHECK(stability["mistuned"]["modes"].size() == 8);
  Json forced = forced_response_request();
  forced["coupling"] = request["coupling"];
  const Json response = answered(running, "/v1/forced-response", forced, "ForcedResponseResponse");
  // Every blade answers, and the coupling's differences between interfaces tell them apart.
  REQUIRE(response["blades"].size() == 4);
  CHECK(response["blades"][0]["peak"]["h"]["amplitude"] !=
        response["blades"][2]["peak"]["h"]["amplitude"]);
}

TEST_CASE("bad coupling input gets 422 naming the field", "[coupling][app]") {
  RunningApp running;
  Json request = stability_request();
  request["coupling"] = {{"bending_stiffness", {1.0, 2.0, 3.0}}};
  CHECK(rejected_pointer(running, "/v1/stability", request) == "/coupling/bending_stiffness");
  request["coupling"] = {{"torsion_damping", {1.0, 2.0, 3.0, -4.0}}};
  CHECK(rejected_pointer(running, "/v1/stability", request).rfind("/coupling/torsion_damping", 0) ==
        0);
  Json matrix = Json::array();
  for (int r = 0; r < 8; ++r) {
    Json row = Json::array();
    for (int c = 0; c < 8; ++c) row.push_back(r == c ? 1.0 : (r == 0 && c == 1 ? 0.5 : 0.0));
    matrix.push_back(row);
  }
  request["coupling"] = {{"stiffness_matrix", matrix}};
  CHECK(rejected_pointer(running, "/v1/stability", request) == "/coupling/stiffness_matrix");
  matrix.erase(7);
  request["coupling"] = {{"stiffness_matrix", matrix}};
  CHECK(rejected_pointer(running, "/v1/stability", request) == "/coupling/stiffness_matrix");
  Json forced = forced_response_request();
  forced["coupling"] = {{"torsion_stiffness", {1.0, 2.0}}};
  CHECK(rejected_pointer(running, "/v1/forced-response", forced) == "/coupling/torsion_stiffness");
  forced["coupling"] = {{"spring", 1.0}};
  CHECK(rejected_pointer(running, "/v1/forced-response", forced).rfind("/coupling", 0) == 0);
}

TEST_CASE("a job with mistuned coupling marches the whole rotor and says so", "[coupling][app]") {
  Json request = job_request();
  request["time"] = {{"end", 0.02}, {"steps", 200}};
  request["coupling"] = {{"bending_stiffness", {3e4, 5e4, 4e4, 2e4}}, {"torsion_damping", 1e-3}};
  const auto result = indicial::service::job_result_document(request, indicial::service::Limits{},
                                                             nullptr, nullptr);
  REQUIRE(result);
  CHECK(SchemaValidator::published().validate("JobResult", *result).empty());
  CHECK((*result)["stability"]["method"] == "rotor_shift_invert");
  // Blade 0 starts displaced; the springs carry its motion to its neighbours' bending.
  Json free = request;
  free.erase("coupling");
  const auto uncoupled =
      indicial::service::job_result_document(free, indicial::service::Limits{}, nullptr, nullptr);
  REQUIRE(uncoupled);
  const auto largest = [](const Json& h) {
    double peak = 0.0;
    for (const Json& value : h) peak = std::max(peak, std::abs(value.get<double>()));
    return peak;
  };
  CHECK(largest((*result)["blades"][1]["h"]) > 2.0 * largest((*uncoupled)["blades"][1]["h"]));
}
