#include "schema_validator.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

using indicial::service::FieldError;
using indicial::service::RequestError;
using indicial::service::SchemaValidator;
using nlohmann::json;

namespace {

const std::filesystem::path kExamples =
    std::filesystem::path(INDICIAL_SOURCE_DIR) / "clients" / "examples";

json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  REQUIRE(in.good());
  return json::parse(in);
}

json example(const std::string& name) { return read_json(kExamples / name); }

// The request schema an example file is written against, by its name.
std::string request_schema_for(const std::string& file_name) {
  if (file_name.rfind("coefficients", 0) == 0) return "CoefficientsRequest";
  if (file_name.rfind("fit", 0) == 0) return "FitRequest";
  if (file_name.rfind("stability", 0) == 0) return "StabilityRequest";
  if (file_name.rfind("shroud_coupled", 0) == 0) return "StabilityRequest";
  if (file_name.rfind("forces", 0) == 0) return "ForcesRequest";
  if (file_name.rfind("flutter", 0) == 0) return "FlutterRequest";
  if (file_name.rfind("forced_response_sweep", 0) == 0) return "ForcedResponseRequest";
  return "JobRequest";
}

std::vector<FieldError> errors_of(const std::string& schema, const json& instance) {
  return SchemaValidator::published().validate(schema, instance);
}

std::string listing(const std::vector<FieldError>& errors) {
  std::string text;
  for (const FieldError& e : errors) text += "  " + e.pointer + ": " + e.message + "\n";
  return text;
}

// The request is rejected with exactly one error, at pointer, saying message.
void check_single_error(const std::string& schema, const json& instance, const std::string& pointer,
                        const std::string& message) {
  const std::vector<FieldError> errors = errors_of(schema, instance);
  INFO("errors:\n" << listing(errors));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].pointer == pointer);
  CHECK(errors[0].message == message);
}

json job() { return example("blade0_stagger30.json"); }
json coefficients() { return example("coefficients_reference.json"); }

}  // namespace

TEST_CASE("every shipped example request satisfies its schema", "[schema]") {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    if (entry.path().extension() != ".json") continue;
    const std::string name = entry.path().filename().string();
    INFO(name << " against " << request_schema_for(name));
    const std::vector<FieldError> errors = errors_of(request_schema_for(name), read_json(entry));
    INFO("errors:\n" << listing(errors));
    CHECK(errors.empty());
    ++checked;
  }
  CHECK(checked >= 14);
}

TEST_CASE("the reference example requests carry the reference rotor", "[schema]") {
  const json run = job();
  CHECK(run["cascade"] ==
        json({{"stagger_deg", 30.0}, {"pitch_chord_ratio", 1.0}, {"elastic_axis", 0.5}}));
  CHECK(run["structure"]["torsion_stiffness"] == 211.0);
  CHECK(run["time"] == json({{"end", 0.1}, {"steps", 4000}}));
  CHECK(example("blade0_torsion_x4.json")["structure"]["torsion_stiffness"] == 4 * 211.0);
  const json alternating = example("damping_torsion_ibpa180.json")["initial"]["alpha_deg"];
  CHECK(alternating == json({2.0, -2.0, 2.0, -2.0}));
  const json motion = example("forces_harmonic.json")["motion"];
  REQUIRE(motion["alpha_deg"].size() == 4);
  CHECK(motion["alpha_deg"][3].size() == 200);
}

TEST_CASE("a value of the wrong type is named by its pointer and expected type", "[schema]") {
  json request = coefficients();
  request["cascade"]["stagger_deg"] = "thirty";
  check_single_error("CoefficientsRequest", request, "/cascade/stagger_deg", "must be a number");

  json run = job();
  run["initial"]["h"][1] = "x";
  check_single_error("JobRequest", run, "/initial/h/1", "must be a number");

  run = job();
  run["aero"]["coupling"] = 1;
  check_single_error("JobRequest", run, "/aero/coupling", "must be a boolean");
}

TEST_CASE("an unknown field is rejected at its own pointer with a spelling hint", "[schema]") {
  json request = coefficients();
  request["cascade"]["stager_deg"] = 30;
  check_single_error("CoefficientsRequest", request, "/cascade/stager_deg",
                     "unknown field (did you mean 'stagger_deg'?)");

  json run = job();
  run["mistuning"] = json::array({{{"blade", 1}, {"torsion_stifness", 200.0}}});
  check_single_error("JobRequest", run, "/mistuning/0/torsion_stifness",
                     "unknown field (did you mean 'torsion_stiffness'?)");

  request = coefficients();
  request["zzz"] = 1;
  const std::vector<FieldError> errors = errors_of("CoefficientsRequest", request);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].pointer == "/zzz");
  CHECK(errors[0].message.find("allowed: ") != std::string::npos);
}

TEST_CASE("every unknown field is reported, with RFC 6901 escaping", "[schema]") {
  json request = coefficients();
  request["cascade"]["a/b"] = 1;
  request["cascade"]["c~d"] = 2;
  const std::vector<FieldError> errors = errors_of("CoefficientsRequest", request);
  INFO("errors:\n" << listing(errors));
  REQUIRE(errors.size() == 2);
  CHECK(errors[0].pointer == "/cascade/a~1b");
  CHECK(errors[1].pointer == "/cascade/c~0d");
}

TEST_CASE("a missing required field is reported at its parent, by name", "[schema]") {
  json request = coefficients();
  request["cascade"].erase("pitch_chord_ratio");
  check_single_error("CoefficientsRequest", request, "/cascade",
                     "missing required field 'pitch_chord_ratio'");

  json run = job();
  run.erase("flow");
  check_single_error("JobRequest", run, "", "missing required field 'flow'");

  run = job();
  run.erase("blades");
  check_single_error("JobRequest", run, "", "missing required field 'blades'");
}

TEST_CASE("values out of range are reported with the bound they break", "[schema]") {
  json request = coefficients();
  request["cascade"]["pitch_chord_ratio"] = 0;
  check_single_error("CoefficientsRequest", request, "/cascade/pitch_chord_ratio",
                     "must be >= 0.1");
  request["cascade"]["pitch_chord_ratio"] = 1e4;
  check_single_error("CoefficientsRequest", request, "/cascade/pitch_chord_ratio",
                     "must be <= 1000");

  request = coefficients();
  request["cascade"]["stagger_deg"] = 90;
  check_single_error("CoefficientsRequest", request, "/cascade/stagger_deg", "must be < 90");
  request["cascade"]["stagger_deg"] = -90.0;
  check_single_error("CoefficientsRequest", request, "/cascade/stagger_deg", "must be > -90");

  request = coefficients();
  request["options"] = {{"terms", 200}};
  check_single_error("CoefficientsRequest", request, "/options/terms", "must be <= 128");
  request["options"] = {{"terms", 3}};
  check_single_error("CoefficientsRequest", request, "/options/terms", "must be >= 4");

  json run = job();
  run["blades"] = 0;
  check_single_error("JobRequest", run, "/blades", "must be >= 1");

  run = job();
  run["aero"]["convolution"] = "fast";
  check_single_error("JobRequest", run, "/aero/convolution",
                     "must be one of \"recursive\", \"direct\"");

  run = job();
  run["aero"]["history_steps"] = 0;
  check_single_error("JobRequest", run, "/aero/history_steps", "must be >= 1");

  request = coefficients();
  request.erase("blades");
  request["ibpa_deg"] = std::vector<double>(1025, 0.0);
  check_single_error("CoefficientsRequest", request, "/ibpa_deg", "must have at most 1024 items");
}

TEST_CASE("exactly one of blades and ibpa_deg selects the rotor", "[schema]") {
  json request = coefficients();
  request["ibpa_deg"] = {0, 180};
  check_single_error("CoefficientsRequest", request, "",
                     "give exactly one of 'blades' or 'ibpa_deg', not both");

  request.erase("blades");
  CHECK(errors_of("CoefficientsRequest", request).empty());

  request.erase("ibpa_deg");
  check_single_error("CoefficientsRequest", request, "",
                     "exactly one of 'blades' or 'ibpa_deg' is required");
}

TEST_CASE("a job names its fit by settings or by id, not both", "[schema]") {
  json run = job();
  run["fit_id"] = "abc";
  check_single_error("JobRequest", run, "", "give at most one of 'fit' or 'fit_id'");
  run.erase("fit");
  CHECK(errors_of("JobRequest", run).empty());
  run.erase("fit_id");
  CHECK(errors_of("JobRequest", run).empty());
}

TEST_CASE("a value matching no alternative is explained by the closest one", "[schema]") {
  json request = coefficients();
  request["reduced_frequencies"] = {{"min", 0}, {"max", 1}};
  check_single_error("CoefficientsRequest", request, "/reduced_frequencies",
                     "missing required field 'count'");

  request["reduced_frequencies"] = {{"min", 0}, {"max", 1}, {"count", 0}};
  check_single_error("CoefficientsRequest", request, "/reduced_frequencies/count", "must be >= 1");

  request["reduced_frequencies"] = {{"min", 0}, {"max", 1}, {"count", 3}, {"step", 1}};
  check_single_error("CoefficientsRequest", request, "/reduced_frequencies/step",
                     "unknown field (allowed: count, max, min)");

  request["reduced_frequencies"] = json::array({0.5, "one"});
  check_single_error("CoefficientsRequest", request, "/reduced_frequencies/1", "must be a number");

  request["reduced_frequencies"] = json::array();
  check_single_error("CoefficientsRequest", request, "/reduced_frequencies",
                     "must have at least 1 item");

  request["reduced_frequencies"] = "wide";
  check_single_error("CoefficientsRequest", request, "/reduced_frequencies",
                     "must be an object or an array");

  json fit = example("fit_reference.json");
  fit["fit"]["poles"] = 7;
  check_single_error("FitRequest", fit, "/fit/poles", "must be <= 4");
  fit["fit"]["poles"] = "many";
  check_single_error("FitRequest", fit, "/fit/poles", "must be one of \"auto\"");
  fit["fit"]["poles"] = "auto";
  CHECK(errors_of("FitRequest", fit).empty());
}

TEST_CASE("integers may be written with a zero fraction, as JSON Schema allows", "[schema]") {
  json request = coefficients();
  request["blades"] = 4.0;
  CHECK(errors_of("CoefficientsRequest", request).empty());
  request["blades"] = 4.5;
  check_single_error("CoefficientsRequest", request, "/blades", "must be an integer");

  json fit = example("fit_reference.json");
  fit["fit"]["poles"] = 3.0;
  CHECK(errors_of("FitRequest", fit).empty());
}

TEST_CASE("every violation of a request is listed, ordered by pointer", "[schema]") {
  json run = job();
  run["time"]["steps"] = "many";
  run["flow"]["velocity"] = 0;
  run["cascade"]["pitch_chord_ratio"] = -1;
  run.erase("structure");
  const std::vector<FieldError> errors = errors_of("JobRequest", run);
  INFO("errors:\n" << listing(errors));
  REQUIRE(errors.size() == 4);
  CHECK(errors[0].pointer == "");
  CHECK(errors[1].pointer == "/cascade/pitch_chord_ratio");
  CHECK(errors[2].pointer == "/flow/velocity");
  CHECK(errors[3].pointer == "/time/steps");
}

TEST_CASE("a body that is not an object gets a single type error", "[schema]") {
  check_single_error("CoefficientsRequest", json::array(), "", "must be an object");
  check_single_error("JobRequest", nullptr, "", "must be an object");
  check_single_error("ForcesRequest", 42, "", "must be an object");
}

TEST_CASE("require_valid throws a 422 request error worded pointer: message", "[schema]") {
  json request = coefficients();
  request["cascade"]["pitch_chord_ratio"] = 0;
  try {
    SchemaValidator::published().require_valid("CoefficientsRequest", request);
    FAIL("no exception");
  } catch (const RequestError& e) {
    CHECK(e.status() == 422);
    CHECK(std::string(e.what()) == "/cascade/pitch_chord_ratio: must be >= 0.1");
  }
  CHECK_NOTHROW(SchemaValidator::published().require_valid("CoefficientsRequest", coefficients()));
}

TEST_CASE("response documents are checked against their schemas too", "[schema]") {
  json resource = {{"id", "j1"},
                   {"status", "queued"},
                   {"progress", 0.0},
                   {"phase", nullptr},
                   {"eta_seconds", nullptr},
                   {"created", "2024-05-01T12:00:00Z"},
                   {"started", nullptr},
                   {"finished", nullptr},
                   {"error", nullptr},
                   {"links",
                    {{"self", "/v1/jobs/j1"},
                     {"result", "/v1/jobs/j1/result"},
                     {"plot", "/v1/jobs/j1/plot.svg"}}}};
  CHECK(errors_of("Job", resource).empty());
  resource["started"] = "2024-05-01T12:00:01.250Z";
  resource["status"] = "running";
  resource["phase"] = "marching";
  resource["eta_seconds"] = 12.5;
  CHECK(errors_of("Job", resource).empty());
  resource["phase"] = "waiting";
  CHECK_FALSE(errors_of("Job", resource).empty());
  resource["phase"] = "marching";
  resource["created"] = "yesterday";
  check_single_error("Job", resource, "/created",
                     "must be an RFC 3339 date-time such as 2024-05-01T12:00:00Z");
  resource["created"] = "2024-05-01T12:00:00Z";
  resource["progress"] = 1.5;
  check_single_error("Job", resource, "/progress", "must be <= 1");

  const json mode = {{"frequency_hz", 107.6}, {"damping_ratio", 0.01},
                     {"decay_time", nullptr}, {"eigenvalue", {{"re", -1.0}, {"im", 676.0}}},
                     {"label", "bending"},    {"bending_share", 0.9}};
  json stability = {
      {"tuned", {{{"ibpa_deg", 0.0}, {"modes", {mode}}}}}, {"mistuned", nullptr}, {"stable", true}};
  CHECK(errors_of("StabilityResponse", stability).empty());
  stability["mistuned"] = {{"modes", {mode}}};
  CHECK_FALSE(errors_of("StabilityResponse", stability).empty());  // where the mode lives
  json rotor_mode = mode;
  rotor_mode["dominant_blade"] = 1;
  rotor_mode["dominant_ibpa_deg"] = 90.0;
  rotor_mode["participation"] = {0.1, 0.7, 0.1, 0.1};
  stability["mistuned"] = {{"modes", {rotor_mode}}};
  CHECK(errors_of("StabilityResponse", stability).empty());

  const json problem = {
      {"type", "about:blank"},
      {"title", "Invalid request"},
      {"status", 422},
      {"detail", "/cascade/pitch_chord_ratio: must be > 0"},
      {"errors", {{{"pointer", "/cascade/pitch_chord_ratio"}, {"message", "must be > 0"}}}}};
  CHECK(errors_of("Problem", problem).empty());
}

TEST_CASE("a validator can be built from an embedded document", "[schema]") {
  const json document = {
      {"openapi", "3.1.0"},
      {"components",
       {{"schemas",
         {{"Pair",
           {{"type", "object"},
            {"additionalProperties", false},
            {"required", {"left"}},
            {"properties", {{"left", {{"$ref", "#/components/schemas/Positive"}}}}}}},
          {"Positive", {{"type", "number"}, {"exclusiveMinimum", 0}}}}}}}};
  const SchemaValidator validator(document);
  CHECK(validator.has_schema("Pair"));
  CHECK_FALSE(validator.has_schema("Triple"));
  CHECK(validator.validate("Pair", {{"left", 1}}).empty());
  const std::vector<FieldError> errors = validator.validate("Pair", {{"left", -1}});
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].pointer == "/left");
  CHECK(errors[0].message == "must be > 0");
  CHECK_THROWS_AS(validator.validate("Triple", json::object()), std::invalid_argument);
  CHECK_THROWS_AS(SchemaValidator(json::object()), std::runtime_error);
}

TEST_CASE("one validator serves concurrent requests", "[schema]") {
  json broken = job();
  broken["flow"]["density"] = -1;
  const json valid = job();
  std::vector<std::thread> threads;
  std::vector<int> failures(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 50; ++i) {
        const auto bad = errors_of("JobRequest", broken);
        if (bad.size() != 1 || bad[0].pointer != "/flow/density") ++failures[t];
        if (!errors_of("JobRequest", valid).empty()) ++failures[t];
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  CHECK(failures == std::vector<int>(4, 0));
}
