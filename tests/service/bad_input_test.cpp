// Bad input over HTTP: every malformed, mistyped, unknown or out-of-range request gets a 4xx
// problem document naming the field, and the service keeps serving.
#include <catch2/catch.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app_fixture.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

struct BadRequest {
  std::string name;
  std::string route;
  std::string body;
  int status;
  std::string pointer;  // expected among the errors; "-" when none is meaningful
  std::string content_type = "application/json";
};

// `document` with the value at `pointer` replaced (or removed when `value` is discarded).
Json with(Json document, const std::string& pointer, const Json& value) {
  const Json::json_pointer at(pointer);
  if (value.is_discarded()) {
    document[at.parent_pointer()].erase(at.back());
  } else {
    document[at] = value;
  }
  return document;
}

// `text` with the first `from` replaced by `to`.
std::string spliced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string nested(int depth, const std::string& open, const std::string& close) {
  std::string text;
  for (int i = 0; i < depth; ++i) text += open;
  for (int i = 0; i < depth; ++i) text += close;
  return text;
}

// Out-of-range and mistyped values of every numeric field: (pointer, value) for `route`.
void add_value_cases(std::vector<BadRequest>& cases, const std::string& route, const Json& good,
                     const std::vector<std::pair<std::string, Json>>& values) {
  for (const auto& [pointer, value] : values) {
    cases.push_back({route + " " + pointer + " = " + value.dump(), route,
                     with(good, pointer, value).dump(), 422, pointer});
  }
}

std::vector<BadRequest> bad_requests(std::int64_t max_body_bytes) {
  const std::string coefficients = coefficients_request().dump();
  std::vector<BadRequest> cases = {
      {"empty body", "/v1/coefficients", "", 400, ""},
      {"not JSON", "/v1/coefficients", "cascade=1", 400, "-"},
      {"truncated object", "/v1/coefficients", coefficients.substr(0, coefficients.size() / 2), 400,
       "-"},
      {"truncated string", "/v1/fits", "{\"cascade\": {\"stagger", 400, "-"},
      {"trailing garbage", "/v1/coefficients", coefficients + " {}", 400, "-"},
      {"single quotes", "/v1/coefficients", "{'blades': 4}", 400, "-"},
      {"trailing comma", "/v1/coefficients", spliced(coefficients, "}", ",}"), 400, "-"},
      {"NaN literal", "/v1/coefficients", spliced(coefficients, "30.0", "NaN"), 400, "-"},
      {"Infinity literal", "/v1/coefficients", spliced(coefficients, "30.0", "Infinity"), 400, "-"},
      {"-Infinity literal", "/v1/jobs", spliced(job_request().dump(), "75.0", "-Infinity"), 400,
       "-"},
      {"1e999 overflows a double", "/v1/coefficients", spliced(coefficients, "30.0", "1e999"), 422,
       "/cascade/stagger_deg"},
      {"-1e999 in a job", "/v1/jobs", spliced(job_request().dump(), "0.864", "-1e999"), 422,
       "/structure/mass"},
      {"invalid UTF-8 in a string", "/v1/jobs",
       spliced(job_request().dump(), "\"recursive\"", "\"rec\xff\xfe\""), 400, "-"},
      {"invalid UTF-8 in a key", "/v1/coefficients",
       spliced(coefficients, "\"blades\"", "\"\xc3\""), 400, "-"},
      {"overlong UTF-8", "/v1/coefficients", spliced(coefficients, "\"blades\"", "\"\xc0\xaf\""),
       400, "-"},
      {"lone surrogate escape", "/v1/fits", "{\"cascade\": \"\\ud800\"}", 400, "-"},
      {"NUL byte", "/v1/coefficients", spliced(coefficients, "{", std::string("{\0", 2)), 400, "-"},
      {"10000 nested arrays", "/v1/coefficients", nested(10000, "[", "]"), 400, ""},
      {"100000 nested arrays", "/v1/jobs", nested(100000, "[", "]"), 400, ""},
      {"10000 nested objects", "/v1/fits", nested(10000, "{\"a\":", "}"), 400, ""},
      {"deep nesting inside a field", "/v1/coefficients",
       spliced(coefficients, "30.0", nested(5000, "[", "]")), 400, ""},
      {"array body", "/v1/coefficients", "[]", 422, ""},
      {"null body", "/v1/fits", "null", 422, ""},
      {"number body", "/v1/jobs", "42", 422, ""},
      {"string body", "/v1/stability", "\"cascade\"", 422, ""},
      {"unknown top-level field", "/v1/coefficients",
       with(coefficients_request(), "/blade", 4).dump(), 422, "/blade"},
      {"unknown nested field", "/v1/coefficients",
       with(coefficients_request(), "/cascade/stager_deg", 30).dump(), 422, "/cascade/stager_deg"},
      {"unknown fit field", "/v1/fits", with(fit_request(), "/fit/pole", 2).dump(), 422,
       "/fit/pole"},
      {"unknown job field", "/v1/jobs", with(job_request(), "/time/stop", 1).dump(), 422,
       "/time/stop"},
      {"missing cascade", "/v1/coefficients",
       with(coefficients_request(), "/cascade", Json(Json::value_t::discarded)).dump(), 422, ""},
      {"missing flow", "/v1/jobs",
       with(job_request(), "/flow", Json(Json::value_t::discarded)).dump(), 422, ""},
      {"blades and ibpa_deg both", "/v1/coefficients",
       with(coefficients_request(), "/ibpa_deg", {0, 90}).dump(), 422, "-"},
      {"fit and fit_id both", "/v1/jobs", with(job_request(), "/fit_id", "0123456789abcdef").dump(),
       422, "-"},
      {"unknown fit_id", "/v1/jobs",
       with(with(job_request(), "/fit", Json(Json::value_t::discarded)), "/fit_id",
            "0123456789abcdef")
           .dump(),
       404, "/fit_id"},
      {"blades over max_blades", "/v1/coefficients",
       with(coefficients_request(), "/blades", 1000).dump(), 422, "/blades"},
      {"steps over max_steps", "/v1/jobs", with(job_request(), "/time/steps", 2000000).dump(), 422,
       "/time/steps"},
      {"text/plain body", "/v1/coefficients", coefficients, 415, "", "text/plain"},
      {"form body", "/v1/jobs", "blades=4", 415, "", "application/x-www-form-urlencoded"},
      {"JSON-ish media type", "/v1/fits", fit_request().dump(), 415, "", "application/jsonx"},
      {"body over the limit", "/v1/coefficients",
       std::string(static_cast<std::size_t>(max_body_bytes) + 1, ' '), 413, "-"},
  };
  const Json wrong_types[] = {"30", true, nullptr, Json::array(), Json::object()};
  for (const Json& value : wrong_types) {
    cases.push_back({"stagger_deg = " + value.dump(), "/v1/coefficients",
                     with(coefficients_request(), "/cascade/stagger_deg", value).dump(), 422,
                     "/cascade/stagger_deg"});
  }
  add_value_cases(cases, "/v1/coefficients", coefficients_request(),
                  {{"/cascade/stagger_deg", 90},
                   {"/cascade/stagger_deg", -90},
                   {"/cascade/stagger_deg", 1e300},
                   {"/cascade/pitch_chord_ratio", 0},
                   {"/cascade/pitch_chord_ratio", -1},
                   {"/cascade/elastic_axis", "0.5"},
                   {"/blades", 0},
                   {"/blades", -4},
                   {"/blades", 4.5},
                   {"/blades", "4"},
                   {"/reduced_frequencies/min", "low"},
                   {"/reduced_frequencies/count", 0},
                   {"/reduced_frequencies/count", 2.5},
                   {"/options/terms", 3},
                   {"/options/terms", 129},
                   {"/options/terms", 24.5},
                   {"/cascade/pitch_chord_ratio", 1e-300},
                   {"/cascade/pitch_chord_ratio", 1e-4},
                   {"/cascade/pitch_chord_ratio", 0.0999},
                   {"/cascade/pitch_chord_ratio", 1000.5},
                   {"/reduced_frequencies/max", 100.5}});
  add_value_cases(cases, "/v1/fits", fit_request(),
                  {{"/cascade/stagger_deg", 90.0},
                   {"/cascade/pitch_chord_ratio", 0.0},
                   {"/blades", 0},
                   {"/fit/poles", 0},
                   {"/fit/poles", 5},
                   {"/fit/poles", "two"},
                   {"/fit/tolerance", 0},
                   {"/fit/tolerance", -1e-3},
                   {"/fit/k_max", 0},
                   {"/fit/k_max", -10},
                   {"/fit/samples", 4},
                   {"/fit/samples", 101.5},
                   {"/fit/k_max", 1e-300},
                   {"/fit/k_max", 50.5},
                   {"/cascade/pitch_chord_ratio", 1e-300}});
  // (The engine's refusals inside the schema's ranges, e.g. a stagger of 89.99999999999 deg or
  // 4 poles from 5 samples, are tested through the real operations in fit_warnings_test.cpp.)
  add_value_cases(cases, "/v1/stability", stability_request(),
                  {{"/cascade/pitch_chord_ratio", 1e-300}});
  add_value_cases(cases, "/v1/flutter", flutter_request(),
                  {{"/velocity/from", 0},
                   {"/velocity/to", 40},
                   {"/velocity/points", 1},
                   {"/velocity/points", 1001},
                   {"/flow/density", 0},
                   {"/flow/velocity", 75},
                   {"/structure/mass", -1},
                   {"/blades", 0}});
  cases.push_back({"flutter velocities not ascending", "/v1/flutter",
                   with(flutter_request(), "/velocity", {100.0, 50.0}).dump(), 422, "/velocity/1"});
  add_value_cases(cases, "/v1/forced-response", forced_response_request(),
                  {{"/frequency/from", 0},
                   {"/frequency/to", 40},
                   {"/frequency/points", 1},
                   {"/frequency/points", 2001},
                   {"/forcing/engine_order", 1.5},
                   {"/forcing/lift_amplitude", "50"},
                   {"/flow/velocity", 0},
                   {"/structure/mass", -1},
                   {"/blades", 0}});
  cases.push_back({"forced-response frequencies not ascending", "/v1/forced-response",
                   with(forced_response_request(), "/frequency", {100.0, 50.0}).dump(), 422,
                   "/frequency/1"});
  add_value_cases(cases, "/v1/jobs", job_request(),
                  {{"/cascade/stagger_deg", -95},
                   {"/cascade/pitch_chord_ratio", -0.5},
                   {"/blades", 0},
                   {"/fit/poles", 9},
                   {"/flow/density", 0},
                   {"/flow/velocity", -75},
                   {"/flow/chord", 0},
                   {"/structure/mass", 0},
                   {"/structure/inertia", -1},
                   {"/structure/cg_offset", "aft"},
                   {"/structure/bending_stiffness", 0},
                   {"/structure/torsion_stiffness", 0},
                   {"/mistuning/0/blade", -1},
                   {"/mistuning/0/blade", 1.5},
                   {"/mistuning/0/torsion_stiffness", 0},
                   {"/initial/h/1", "0"},
                   {"/time/end", 0},
                   {"/time/end", -0.1},
                   {"/time/steps", 0},
                   {"/time/steps", 10.5},
                   {"/aero/coupling", "yes"},
                   {"/aero/convolution", "fast"},
                   {"/aero/history_steps", 0},
                   {"/output/every", 0}});
  return cases;
}

}  // namespace

TEST_CASE("every bad request gets a 4xx problem naming the field, and the service keeps serving",
          "[badinput]") {
  RunningApp running([](AppOptions& options) {
    options.limits.max_blades = 256;
    options.limits.max_steps = 1000000;
    options.limits.max_body_bytes = 1 << 20;
  });
  httplib::Client client = running.client();
  const SchemaValidator& schemas = SchemaValidator::published();
  for (const BadRequest& bad : bad_requests(running.options.limits.max_body_bytes)) {
    INFO(bad.name);
    const httplib::Result result =
        client.Post(bad.route.c_str(), bad.body, bad.content_type.c_str());
    REQUIRE(result);
    CHECK(result->status == bad.status);
    CHECK(result->get_header_value("Content-Type") == "application/problem+json");
    const Json problem = Json::parse(result->body, nullptr, false);
    REQUIRE_FALSE(problem.is_discarded());
    CHECK(schemas.validate("Problem", problem).empty());
    CHECK(problem["status"] == bad.status);
    if (bad.pointer != "-") {
      bool named = false;
      for (const Json& error : problem["errors"]) named = named || error["pointer"] == bad.pointer;
      INFO(problem.dump());
      CHECK(named);
    }
  }
  CHECK(running.march->started == 0);
  CHECK(running.app.store().count_jobs_with_status(JobStatus::kQueued) == 0);

  const httplib::Result health = client.Get("/v1/health");
  REQUIRE(health);
  CHECK(health->status == 200);
  const httplib::Result good =
      client.Post("/v1/coefficients", coefficients_request().dump(), "application/json");
  REQUIRE(good);
  CHECK(good->status == 200);
}

TEST_CASE("bad paths and query parameters get 4xx problems too", "[badinput]") {
  RunningApp running;
  httplib::Client client = running.client();
  const std::pair<const char*, int> targets[] = {
      {"/v1/jobs/%ff%fe", 404},
      {"/v1/fits/..%2f..%2fetc", 404},
      {"/v1/fits?limit=99999999999999999999", 422},
      {"/v1/fits?limit=1e1", 422},
      {"/v1/jobs?cursor=%00", 400},
      {"/v1/jobs?cursor=6a30", 400},
      {"/v1/nowhere", 404},
  };
  for (const auto& [target, status] : targets) {
    INFO(target);
    const httplib::Result result = client.Get(target);
    REQUIRE(result);
    CHECK(result->status == status);
    CHECK(result->get_header_value("Content-Type") == "application/problem+json");
  }
  const httplib::Result health = client.Get("/v1/health");
  REQUIRE(health);
  CHECK(health->status == 200);
}
