// POST /v1/flutter and `indicial flutter`: the shipped example, its schema, the 422 answers to
// bad sweeps, and one document from both faces.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "app_fixture.h"
#include "flutter_request.h"
#include "run_binary.h"
#include "schema_validator.h"

using indicial::service::SchemaValidator;
using indicial::service::testing::call;
using indicial::service::testing::Json;
using indicial::service::testing::RunningApp;

namespace {

const std::string kExample =
    std::string(INDICIAL_SOURCE_DIR) + "/clients/examples/flutter_reference.json";

// The first place where `a` and `b` differ in structure, in a string or boolean, or in a number
// by more than 1e-6 of the larger magnitude plus 1e-9 (the refinement's damping tolerance);
// empty when there is none. Where `null_matches_number`, a null and a number agree: a curve's
// entry is null where its mode has become static, and a mode at that threshold may fall on
// either side of it with round-off. (The binary and the test program link the engine's complex
// kernels differently, so their round-off differs in the last digits.)
std::string first_difference(const Json& a, const Json& b, bool null_matches_number,
                             const std::string& at = "") {
  const auto differ = [&] { return at + ": " + a.dump() + " vs " + b.dump(); };
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= 1e-6 * std::max(std::abs(x), std::abs(y)) + 1e-9 ? "" : differ();
  }
  if (null_matches_number && (a.is_null() || b.is_null()) && (a.is_number() || b.is_number())) {
    return "";
  }
  if (a.type() != b.type() || a.size() != b.size()) return differ();
  if (a.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (!b.contains(key)) return at + "/" + key + ": missing";
      const std::string found = first_difference(
          value, b.at(key), null_matches_number || key == "curves", at + "/" + key);
      if (!found.empty()) return found;
    }
    return "";
  }
  if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string found =
          first_difference(a[i], b[i], null_matches_number, at + "/" + std::to_string(i));
      if (!found.empty()) return found;
    }
    return "";
  }
  return a == b ? "" : differ();
}

Json flutter_example() {
  std::ifstream file(kExample);
  return Json::parse(file);
}

// The first error's pointer of a 422 answer to `request`.
std::string rejected_pointer(const RunningApp& running, const Json& request) {
  const auto answer = call(running.app, "POST", "/v1/flutter", request.dump());
  INFO(answer.body);
  CHECK(answer.status == 422);
  CHECK(answer.content_type == "application/problem+json");
  return Json::parse(answer.body)["errors"][0]["pointer"];
}

}  // namespace

TEST_CASE("POST /v1/flutter answers the reference rotor with its flutter and divergence points",
          "[flutter][app]") {
  RunningApp running;
  const auto answer = call(running.app, "POST", "/v1/flutter", flutter_example().dump());
  INFO(answer.body.substr(0, 400));
  REQUIRE(answer.status == 200);
  const Json document = Json::parse(answer.body);
  CHECK(SchemaValidator::published().validate("FlutterResponse", document).empty());
  const Json& velocity = document["velocity"];
  REQUIRE(velocity.size() == flutter_example()["velocity"]["points"]);
  CHECK(document["curves"].size() == 8);  // 4 IBPAs x 2 modes
  for (const Json& curve : document["curves"]) {
    CHECK(curve["damping_ratio"].size() == velocity.size());
    CHECK(curve["frequency_hz"].size() == velocity.size());
  }
  const Json& flutter = document["flutter"];
  REQUIRE(flutter.is_object());
  CHECK(flutter["velocity"] > velocity.front());
  CHECK(flutter["velocity"] < velocity.back());
  CHECK(flutter["within_fit_range"] == true);
  CHECK(std::abs(flutter["damping_ratio"].get<double>()) < 1e-6);
  const Json& check = flutter["determinant_check"];
  REQUIRE(check.is_object());
  CHECK(check["relative_singular_value"] <= check["fit_error_bound"]);
  REQUIRE(document["divergence"].is_object());
  CHECK(document["divergence"]["ibpa_deg"] == 180.0);
}

TEST_CASE("POST /v1/flutter sweeps a mistuned rotor as one system", "[flutter][app]") {
  RunningApp running;
  std::ifstream file(std::string(INDICIAL_SOURCE_DIR) + "/clients/examples/flutter_mistuned.json");
  Json request = Json::parse(file);
  const auto answer = call(running.app, "POST", "/v1/flutter", request.dump());
  INFO(answer.body.substr(0, 400));
  REQUIRE(answer.status == 200);
  const Json document = Json::parse(answer.body);
  CHECK(SchemaValidator::published().validate("FlutterResponse", document).empty());
  CHECK(document["mistuned"] == true);
  CHECK(document["curves"].size() == 8);  // the rotor's 2 B modes
  REQUIRE(document["flutter"].is_object());
  CHECK(document["flutter"]["determinant_check"].is_null());  // no single IBPA to check
  CHECK(std::abs(document["flutter"]["damping_ratio"].get<double>()) < 1e-6);
  if (document["divergence"].is_object()) CHECK(document["divergence"]["ibpa_deg"].is_null());
  // The tuned sweep of the same request is another answer.
  request.erase("mistuning");
  const Json tuned = Json::parse(call(running.app, "POST", "/v1/flutter", request.dump()).body);
  CHECK(tuned["mistuned"] == false);
  CHECK(tuned["flutter"]["velocity"] != document["flutter"]["velocity"]);
  // A mistuned sweep of more blades than its limit is refused up front.
  request["blades"] = indicial::service::kMaxMistunedFlutterBlades + 1;
  request["mistuning"] = {{{"blade", 0}, {"torsion_stiffness", 221.55}}};
  CHECK(rejected_pointer(running, request) == "/blades");
}

TEST_CASE("a flutter sweep below the flutter velocity answers flutter null", "[flutter][app]") {
  RunningApp running;
  Json request = flutter_example();
  request["velocity"] = {20.0, 40.0, 60.0, 80.0};
  const auto answer = call(running.app, "POST", "/v1/flutter", request.dump());
  REQUIRE(answer.status == 200);
  const Json document = Json::parse(answer.body);
  CHECK(document["flutter"].is_null());
  CHECK(document["divergence"].is_null());
  CHECK(document["eigen_solves"] == 16);
}

TEST_CASE("bad velocity sweeps get 422 naming the field", "[flutter][app]") {
  RunningApp running;
  Json request = flutter_example();
  request["velocity"] = {{"from", 100.0}, {"to", 50.0}, {"points", 10}};
  CHECK(rejected_pointer(running, request) == "/velocity/to");
  request["velocity"] = {{"from", 10.0}, {"to", 50.0}, {"points", 1001}};
  CHECK(rejected_pointer(running, request) == "/velocity/points");
  request["velocity"] = {{"from", 0.0}, {"to", 50.0}, {"points", 10}};
  CHECK(rejected_pointer(running, request) == "/velocity/from");
  request["velocity"] = {10.0, 30.0, 20.0};
  CHECK(rejected_pointer(running, request) == "/velocity/2");
  request["velocity"] = Json::array();
  CHECK(rejected_pointer(running, request) == "/velocity");
  // A sweep whose slow end puts the structure outside the nondimensional envelope.
  request["velocity"] = {{"from", 1e-9}, {"to", 50.0}, {"points", 3}};
  CHECK(rejected_pointer(running, request) == "/velocity");
  // The flow's velocity is the sweep's: a velocity inside "flow" is an unknown field.
  request = flutter_example();
  request["flow"]["velocity"] = 75.0;
  CHECK(rejected_pointer(running, request) == "/flow/velocity");
  request = flutter_example();
  request.erase("velocity");
  const auto missing = call(running.app, "POST", "/v1/flutter", request.dump());
  CHECK(missing.status == 422);
  CHECK(missing.body.find("missing required field 'velocity'") != std::string::npos);
}

TEST_CASE("indicial flutter prints the document POST /v1/flutter answers", "[flutter][cli]") {
  const auto printed = indicial::testing::run_indicial("flutter --input " + kExample, "");
  REQUIRE(printed.exit_code == 0);
  RunningApp running;
  const auto answer = call(running.app, "POST", "/v1/flutter", flutter_example().dump());
  REQUIRE(answer.status == 200);
  const std::string difference =
      first_difference(Json::parse(printed.out), Json::parse(answer.body), false);
  INFO(difference);
  CHECK(difference.empty());
}
