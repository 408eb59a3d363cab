// The labels of POST /v1/stability's modes: bending and torsion against exact motions and the
// closed-form eigenvector of the typical section, where a mistuned rotor's modes live, and the
// HTML page's columns.
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "app_fixture.h"
#include "schema_validator.h"

using indicial::service::SchemaValidator;
using indicial::service::testing::call;
using indicial::service::testing::Json;
using indicial::service::testing::RunningApp;
using indicial::service::testing::stability_request;

namespace {

Json stability(const RunningApp& running, const Json& request) {
  const auto answer = call(running.app, "POST", "/v1/stability", request.dump());
  INFO(answer.body.substr(0, 400));
  REQUIRE(answer.status == 200);
  Json document = Json::parse(answer.body);
  CHECK(SchemaValidator::published().validate("StabilityResponse", document).empty());
  return document;
}

// The lower in-vacuum mode of the typical section, M = [m, m d; m d, I_G + m d^2],
// K = diag(K_h, K_a): w^2 the smaller root of det(K - w^2 M) = 0, eigenvector alpha = 1,
// h = w^2 m d / (K_h - w^2 m); its share K_h h^2 / (K_h h^2 + K_a).
double lower_in_vacuum_bending_share(const Json& structure) {
  const double m = structure["mass"], d = structure["cg_offset"],
               k_h = structure["bending_stiffness"], k_a = structure["torsion_stiffness"];
  const double i_ea = structure["inertia"].get<double>() + m * d * d;
  const double a = m * i_ea - m * m * d * d, sum = k_h * i_ea + k_a * m, product = k_h * k_a;
  const double w2 = (sum - std::sqrt(sum * sum - 4.0 * a * product)) / (2.0 * a);
  const double h = w2 * m * d / (k_h - w2 * m);
  return k_h * h * h / (k_h * h * h + k_a);
}

}  // namespace

TEST_CASE("stability modes are labelled bending and torsion", "[stability][labels][app]") {
  RunningApp running;
  SECTION("uncoupled aerodynamics and a stiffer torsion: exact bending, then exact torsion") {
    Json request = stability_request();
    request["structure"]["torsion_stiffness"] = 4.0 * 211.0;
    request["aero"] = {{"coupling", false}};
    const Json document = stability(running, request);
    for (const Json& wave : document["tuned"]) {
      REQUIRE(wave["modes"].size() == 2);
      CHECK(wave["modes"][0]["label"] == "bending");
      CHECK(wave["modes"][0]["bending_share"].get<double>() == Approx(1.0).margin(1e-12));
      CHECK(wave["modes"][1]["label"] == "torsion");
      CHECK(wave["modes"][1]["bending_share"].get<double>() == Approx(0.0).margin(1e-12));
    }
  }
  SECTION("the reference rotor's lower mode at IBPA 180 is what the typical section says") {
    Json request = stability_request();
    request["structure"]["cg_offset"] = 0.02;
    const double share = lower_in_vacuum_bending_share(request["structure"]);
    const Json document = stability(running, request);
    const Json& antiphase = document["tuned"][2];
    REQUIRE(antiphase["ibpa_deg"].get<double>() == Approx(180.0));
    const Json& lower = antiphase["modes"][0];
    INFO("closed form " << share << ", with the aerodynamics " << lower["bending_share"]);
    CHECK(lower["label"] == (share >= 0.5 ? "bending" : "torsion"));
    CHECK(antiphase["modes"][1]["label"] == (share >= 0.5 ? "torsion" : "bending"));
  }
}

TEST_CASE("a mistuned rotor's modes tell where they live", "[stability][labels][app]") {
  RunningApp running;
  SECTION("one much stiffer blade carries a mode of its own") {
    Json request = stability_request();
    request["mistuning"] = {
        {{"blade", 1}, {"bending_stiffness", 2.0 * 394600.0}, {"torsion_stiffness", 2.0 * 211.0}}};
    const Json document = stability(running, request);
    const Json& modes = document["mistuned"]["modes"];
    REQUIRE(modes.size() == 8);
    double localised = 0.0;
    for (const Json& mode : modes) {
      const std::vector<double> participation = mode["participation"];
      REQUIRE(participation.size() == 4);
      CHECK(std::accumulate(participation.begin(), participation.end(), 0.0) ==
            Approx(1.0).margin(1e-12));
      const int dominant = mode["dominant_blade"];
      for (double share : participation) CHECK(share <= participation[dominant]);
      if (dominant == 1) localised = std::max(localised, participation[1]);
      const double ibpa = mode["dominant_ibpa_deg"];
      CHECK(std::abs(std::remainder(ibpa, 90.0)) < 1e-9);  // one of 360 l / B
    }
    CHECK(localised > 0.9);
    // The page shows each mode's label and dominant blade.
    const auto page = call(running.app, "POST", "/v1/stability", request.dump(),
                           {{"Content-Type", "application/json"}, {"Accept", "text/html"}});
    REQUIRE(page.status == 200);
    CHECK(page.body.find("<th>dominant blade</th>") != std::string::npos);
    CHECK(page.body.find("<th>label</th>") != std::string::npos);
  }
  SECTION("a rotor mistuned by 1e-9 moves every blade alike") {
    Json request = stability_request();
    request["mistuning"] = {{{"blade", 3}, {"bending_stiffness", 394600.0 * (1.0 + 1e-9)}}};
    const Json document = stability(running, request);
    for (const Json& mode : document["mistuned"]["modes"]) {
      for (const Json& share : mode["participation"]) {
        CHECK(share.get<double>() == Approx(0.25).margin(1e-5));
      }
    }
  }
}
