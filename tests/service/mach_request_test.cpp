// cascade.mach at the API: coefficients at M = 0.5, its range, damped-harmonic fits at M > 0,
// the refusal of fits missing their tolerance and the fit identity.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>

#include "app_fixture.h"
#include "coefficients_request.h"
#include "fit_request.h"
#include "indicial/coefficients.h"
#include "indicial/damping.h"
#include "job_request.h"

using namespace indicial;
using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

Json with_mach(Json request, double mach) {
  request["cascade"]["mach"] = mach;
  return request;
}

// The pointer of the RequestError `compute` throws ("none" when it does not).
template <class Compute>
std::string refused_at(Compute compute) {
  try {
    compute();
  } catch (const RequestError& error) {
    return error.errors().empty() ? "" : error.errors().front().pointer;
  }
  return "none";
}

}  // namespace

TEST_CASE("coefficients at mach 0.5 are answered and differ from mach 0", "[mach]") {
  const Limits limits;
  const Json compressible = coefficients_document(with_mach(coefficients_request(), 0.5), limits);
  const Json incompressible = coefficients_document(coefficients_request(), limits);
  CHECK(compressible["cascade"]["mach"] == 0.5);
  CHECK(incompressible["cascade"]["mach"] == 0.0);
  REQUIRE(compressible["rows"].size() == incompressible["rows"].size());
  const double lift = compressible["rows"][1]["C_Lh"]["re"];
  const double lift_zero = incompressible["rows"][1]["C_Lh"]["re"];
  CHECK(std::isfinite(lift));
  CHECK(lift != lift_zero);
}

TEST_CASE("mach outside 0 <= M < 1 is refused at /cascade/mach", "[mach]") {
  const Limits limits;
  for (double mach : {-0.1, 1.0, 1.5}) {
    CHECK(refused_at([&] {
            read_coefficients_request(with_mach(coefficients_request(), mach), limits);
          }) == "/cascade/mach");
  }
  // Inside [0, 1) but beyond the solver's envelope.
  CHECK(refused_at([&] {
          coefficients_document(with_mach(coefficients_request(), 0.97), limits);
        }) == "/cascade/mach");
}

TEST_CASE("fits at mach > 0 take damped-harmonic terms, at mach 0 they stay real-lag fits",
          "[mach]") {
  const Limits limits;
  const FitRequest compressible = read_fit_request(with_mach(fit_request(), 0.5), limits);
  CHECK(compressible.settings.rational.damped_harmonic);
  CHECK(fit_settings_json(compressible)["damped_tolerance"] == 0.02);
  const FitRequest incompressible = read_fit_request(fit_request(), limits);
  CHECK(!incompressible.settings.rational.damped_harmonic);
  CHECK(!fit_settings_json(incompressible).contains("damped_harmonic"));
}

TEST_CASE("a compressible rotor refuses a fit that misses its tolerance, naming it", "[mach]") {
  const Json document = {{"fit", {{"tolerance", 1e-3}, {"damped_tolerance", 0.02}}},
                         {"ibpas",
                          {{{"ibpa_deg", 90.0},
                            {"C_Lh", {{"meets_tolerance", true}, {"max_error", 0.01}}},
                            {"C_La", {{"meets_tolerance", true}, {"max_error", 0.01}}},
                            {"C_Mh", {{"meets_tolerance", true}, {"max_error", 0.01}}},
                            {"C_Ma", {{"meets_tolerance", false}, {"max_error", 0.05}}}}}}};
  try {
    require_fits_meet_tolerance(document, "/fit");
    FAIL("no refusal");
  } catch (const RequestError& error) {
    REQUIRE(!error.errors().empty());
    CHECK(error.errors().front().pointer == "/fit");
    CHECK(error.errors().front().message.find("C_Ma") != std::string::npos);
  }
}

TEST_CASE("the fit identity carries mach only when it is not 0", "[mach]") {
  const Limits limits;
  FitRequest request = read_fit_request(fit_request(), limits);
  const Json incompressible = fit_identity(request);
  CHECK(!incompressible["cascade"].contains("mach"));
  request.cascade.geometry.mach = 0.5;
  const Json compressible = fit_identity(request);
  CHECK(compressible["cascade"]["mach"] == 0.5);
  CHECK(compressible != incompressible);
}

TEST_CASE("a coefficient request at mach > 0 has its own, smaller row limit", "[mach]") {
  Limits limits;
  limits.max_compressible_coefficient_rows = 4;
  const Json request = coefficients_request();  // 4 blades x 3 frequencies = 12 rows
  CHECK(refused_at([&] { read_coefficients_request(request, limits); }) == "none");
  CHECK(refused_at([&] { read_coefficients_request(with_mach(request, 0.5), limits); }) ==
        "/reduced_frequencies");
  limits.max_compressible_coefficient_rows = 12;
  CHECK(refused_at([&] { read_coefficients_request(with_mach(request, 0.5), limits); }) == "none");
}

TEST_CASE("the shipped compressible examples are answered with finite coefficients", "[mach]") {
  for (const char* name : {"coefficients_mach05", "coefficients_mach07"}) {
    INFO(name);
    std::ifstream file(std::string(INDICIAL_SOURCE_DIR) + "/clients/examples/" + name + ".json");
    const Json request = Json::parse(file);
    const Json answer = coefficients_document(request, Limits{});
    CHECK(answer["cascade"]["mach"] == request["cascade"]["mach"]);
    REQUIRE(answer["rows"].size() == 4 * 21);
    for (const Json& row : answer["rows"]) {
      for (const char* c : {"C_Lh", "C_La", "C_Mh", "C_Ma"}) {
        CHECK(std::isfinite(row[c]["re"].get<double>()));
        CHECK(std::isfinite(row[c]["im"].get<double>()));
      }
    }
  }
}

TEST_CASE("a fit at mach > 0 is bounded by the compressible row limit", "[mach]") {
  Limits limits;
  limits.max_compressible_coefficient_rows = 10;  // below one phase angle's 101 samples
  CHECK(refused_at([&] { read_fit_request(with_mach(fit_request(), 0.5), limits); }) ==
        "/fit/samples");
  CHECK(refused_at([&] { read_fit_request(fit_request(), limits); }) == "none");
}

TEST_CASE("a job at mach > 0 reads its frequency-domain decay from the compressible coefficients",
          "[mach]") {
  // Two blades in antiphase, torsion alone, coupling off: the summary's first-order estimate
  // (theory.md (9.3)) is that of the compressible coefficients, which differ from the
  // incompressible ones by 14 % at M = 0.5.
  Json job = job_request();
  job["cascade"]["mach"] = 0.5;
  job["blades"] = 2;
  job["fit"] = {{"samples", 41}};
  job.erase("mistuning");
  job["initial"] = {{"alpha_deg", {2.0, -2.0}}};
  job["time"] = {{"end", 0.05}, {"steps", 850}};
  job["aero"]["coupling"] = false;
  const auto result = job_result_document(job, Limits{}, nullptr, nullptr);
  REQUIRE(result);
  const Json& blade = (*result)["summary"]["blades"][0];
  REQUIRE(blade["tau_alpha_frequency_domain"].is_number());
  const double reported = blade["tau_alpha_frequency_domain"];
  const BladeProperties properties{0.864, 0.000462, 0.0, 394600.0, 211.0};
  const FlowConditions flow{1.225, 75.0, 0.1};
  const auto estimate = [&](double mach) {
    const Cascade cascade{30.0 * kPi / 180.0, 1.0, 0.0, mach};
    return in_air_decay_time(
               SingleDof::torsion,
               [&](double k) { return cascade_coefficients(cascade, kPi, k).moment_alpha; },
               properties, flow)
        .decay_time.value();
  };
  CHECK(reported == Approx(estimate(0.5)).epsilon(1e-12));
  CHECK(std::abs(reported / estimate(0.0) - 1.0) > 0.05);
  // The march itself agrees with the eigenvalue.
  CHECK(blade["tau_alpha"].get<double>() ==
        Approx(blade["tau_alpha_eigen"].get<double>()).epsilon(1e-3));
}
