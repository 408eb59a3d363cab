// POST /v1/forced-response and `indicial forced-response`: the shipped example, the tuned rotor's
// answer, warnings, the 422 answers to bad input, and one document from both faces.
#include <catch2/catch.hpp>
#include <fstream>

#include "app_fixture.h"
#include "run_binary.h"
#include "schema_validator.h"

using indicial::service::SchemaValidator;
using indicial::service::testing::call;
using indicial::service::testing::forced_response_request;
using indicial::service::testing::Json;
using indicial::service::testing::RunningApp;

namespace {

const std::string kExample =
    std::string(INDICIAL_SOURCE_DIR) + "/clients/examples/forced_response_sweep.json";

Json example() {
  std::ifstream file(kExample);
  return Json::parse(file);
}

Json answered(const RunningApp& running, const Json& request) {
  const auto answer = call(running.app, "POST", "/v1/forced-response", request.dump());
  INFO(answer.body.substr(0, 400));
  REQUIRE(answer.status == 200);
  Json document = Json::parse(answer.body);
  CHECK(SchemaValidator::published().validate("ForcedResponseResponse", document).empty());
  return document;
}

// The first error's pointer of a 422 answer to `request`.
std::string rejected_pointer(const RunningApp& running, const Json& request) {
  const auto answer = call(running.app, "POST", "/v1/forced-response", request.dump());
  INFO(answer.body);
  CHECK(answer.status == 422);
  CHECK(answer.content_type == "application/problem+json");
  return Json::parse(answer.body)["errors"][0]["pointer"];
}

// The same document, numbers equal to 1e-6 relative.
void expect_close(const Json& a, const Json& b, const std::string& where) {
  INFO(where);
  REQUIRE(a.type() == b.type());
  if (a.is_number_float()) {
    CHECK(a.get<double>() == Approx(b.get<double>()).epsilon(1e-6).margin(1e-12));
  } else if (a.is_array()) {
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      expect_close(a[i], b[i], where + "/" + std::to_string(i));
  } else if (a.is_object()) {
    REQUIRE(a.size() == b.size());
    for (const auto& [key, value] : a.items()) expect_close(value, b.at(key), where + "/" + key);
  } else {
    CHECK(a == b);
  }
}

double largest(const Json& values) {
  double most = 0.0;
  for (const Json& v : values) most = std::max(most, v.get<double>());
  return most;
}

}  // namespace

TEST_CASE("POST /v1/forced-response answers the mistuned example with peaks and magnification",
          "[forced][app]") {
  RunningApp running;
  const Json document = answered(running, example());
  const int points = example()["frequency"]["points"];
  REQUIRE(document["frequency_hz"].size() == static_cast<std::size_t>(points));
  CHECK(document["mistuned"] == true);
  CHECK(document["forced_ibpa_deg"] == 270.0);
  REQUIRE(document["blades"].size() == 4);
  double peak_h = 0.0;
  for (const Json& blade : document["blades"]) {
    CHECK(blade["h"]["amplitude"].size() == static_cast<std::size_t>(points));
    CHECK(blade["alpha_deg"]["phase_deg"].size() == static_cast<std::size_t>(points));
    // The refined peak is at least the largest swept value, inside the sweep.
    CHECK(blade["peak"]["h"]["amplitude"] >= largest(blade["h"]["amplitude"]));
    CHECK(blade["peak"]["h"]["at_sweep_end"] == false);
    peak_h = std::max(peak_h, blade["peak"]["h"]["amplitude"].get<double>());
  }
  const Json& magnification = document["magnification"];
  REQUIRE(magnification.is_object());
  CHECK(magnification["h"].get<double>() ==
        Approx(peak_h / document["tuned_peak"]["h"]["amplitude"].get<double>()).epsilon(1e-12));
  CHECK(document["solves"] > points);
}

TEST_CASE("a tuned rotor's forced response has no magnification and equal blade amplitudes",
          "[forced][app]") {
  RunningApp running;
  const Json document = answered(running, forced_response_request());
  CHECK(document["mistuned"] == false);
  CHECK(document["magnification"].is_null());
  const Json& blades = document["blades"];
  for (const Json& blade : blades) {
    CHECK(blade["peak"] == document["tuned_peak"]);
    for (std::size_t i = 0; i < document["frequency_hz"].size(); ++i) {
      CHECK(blade["h"]["amplitude"][i].get<double>() ==
            Approx(blades[0]["h"]["amplitude"][i].get<double>()).epsilon(1e-12));
    }
  }
  // Blade 1 lags blade 0 by 2 pi EO / B = 90 degrees.
  const double lag =
      blades[0]["h"]["phase_deg"][3].get<double>() - blades[1]["h"]["phase_deg"][3].get<double>();
  CHECK(std::remainder(lag - 90.0, 360.0) == Approx(0.0).margin(1e-9));
}

TEST_CASE("forced-response warnings name extrapolated frequencies and peaks at the sweep's ends",
          "[forced][app]") {
  RunningApp running;
  Json request = forced_response_request();
  request["frequency"] = {300.0, 1500.0};  // k = 2 pi f c / U = 12.6 > k_max = 10 at 1500 Hz
  const Json document = answered(running, request);
  const std::string warnings = document["sweep_warnings"].dump();
  CHECK(warnings.find("1 of the 2 frequencies") != std::string::npos);
  CHECK(warnings.find("lies at an end of the sweep") != std::string::npos);
  CHECK(document["blades"][0]["peak"]["h"]["at_sweep_end"] == true);
}

TEST_CASE("bad forced-response requests get 422 naming the field", "[forced][app]") {
  RunningApp running;
  Json request = forced_response_request();
  request["frequency"] = {{"from", 100.0}, {"to", 50.0}, {"points", 10}};
  CHECK(rejected_pointer(running, request) == "/frequency/to");
  request["frequency"] = {{"from", 10.0}, {"to", 50.0}, {"points", 2001}};
  CHECK(rejected_pointer(running, request) == "/frequency/points");
  request["frequency"] = {10.0, 30.0, 20.0};
  CHECK(rejected_pointer(running, request) == "/frequency/2");
  request = forced_response_request();
  request["forcing"] = {{"engine_order", 1}};
  CHECK(rejected_pointer(running, request) == "/forcing");
  request["forcing"] = {{"engine_order", 1}, {"frequency_hz", 100.0}, {"lift_amplitude", 1.0}};
  CHECK(rejected_pointer(running, request) == "/forcing/frequency_hz");
  request = forced_response_request();
  request["blades"] = 65;
  request["mistuning"] = {{{"blade", 3}, {"torsion_stiffness", 220.0}}};
  CHECK(rejected_pointer(running, request) == "/blades");
  request = forced_response_request();
  request.erase("frequency");
  const auto missing = call(running.app, "POST", "/v1/forced-response", request.dump());
  CHECK(missing.status == 422);
  CHECK(missing.body.find("missing required field 'frequency'") != std::string::npos);
}

TEST_CASE("indicial forced-response prints the document POST /v1/forced-response answers",
          "[forced][cli]") {
  const auto printed = indicial::testing::run_indicial("forced-response --input " + kExample, "");
  REQUIRE(printed.exit_code == 0);
  RunningApp running;
  // The CLI fits afresh, the service through its store: the same numbers to round-off, which
  // the resonance (damping ratio 1e-3) amplifies.
  expect_close(Json::parse(printed.out), answered(running, example()), "");
}
