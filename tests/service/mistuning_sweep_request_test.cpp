// The mistuning sweep's request, its task files and their merge, without computing a rotor: the
// shipped example reads; bad input is refused at the field's pointer; the plan covers every
// sample once; merge names the tasks without output, refuses outputs of another plan, and reduces
// the records of any task files to the document of the same records reduced in one process.
#include "mistuning_sweep_request.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "run_binary.h"
#include "sweep_tasks.h"

using namespace indicial;
using namespace indicial::service;
using Json = nlohmann::json;

namespace {

Json example() {
  std::ifstream file(std::string(INDICIAL_SOURCE_DIR) +
                     "/clients/examples/sweeps/mistuning_sweep.json");
  return Json::parse(file);
}

// The pointer of the first violation of `body`, or "(accepted)".
std::string rejected_pointer(const Json& body) {
  try {
    read_mistuning_sweep_request(body, Limits{});
  } catch (const RequestError& error) {
    return error.errors().front().pointer;
  }
  return "(accepted)";
}

// Records that need every digit to round-trip.
std::vector<SweepSample> awkward_samples(int count) {
  std::vector<SweepSample> samples;
  for (int i = 0; i < count; ++i) {
    SweepSample s;
    s.index = i;
    s.seed = sample_seed(2026, i);
    s.least_damping_ratio = 0.1 * std::sin(1.7 * i) + 1e-17 * i;
    s.least_damped_frequency_hz = 100.0 + std::sqrt(2.0) * i;
    s.flutter = s.least_damping_ratio <= 0.0;
    s.magnification = AmplitudeMagnification{1.0 + 1.0 / (3.0 + i), 1.0 + std::exp(-i), i % 4, 3};
    samples.push_back(s);
  }
  return samples;
}

}  // namespace

TEST_CASE("the shipped mistuning sweep example reads as a seeded frequency distribution",
          "[mistuning][sweep]") {
  const MistuningSweepRequest request = read_mistuning_sweep_request(example(), Limits{});
  CHECK(request.sweep.blades == 4);
  CHECK(request.sweep.sample_count() == 40);
  CHECK(request.sweep.distribution.frequency_deviation == 0.02);
  CHECK(request.sweep.forced);
  CHECK(request.sweep.pattern(7) == sample_pattern(request.sweep.distribution, 4, 7));
}

TEST_CASE("a bad mistuning sweep is refused at the field's pointer", "[mistuning][sweep]") {
  Json body = example();
  body["distribution"]["standard_deviation"]["frequency"] = 0.3;
  CHECK(rejected_pointer(body) == "/distribution/standard_deviation/frequency");
  body = example();
  body["distribution"]["samples"] = 0;
  CHECK(rejected_pointer(body) == "/distribution/samples");
  body = example();
  body["mistuning"] = Json::array();
  CHECK(rejected_pointer(body) == "/mistuning");
  body = example();
  body.erase("frequency");
  CHECK(rejected_pointer(body) == "/frequency");
  body = example();
  body["distribution"] = {{"patterns", {{{"mass", {0.0, 0.1, 0.2}}}}}};
  CHECK(rejected_pointer(body) == "/distribution/patterns/0/mass");
  // Listed patterns take no seed (the schema's rule).
  body["distribution"] = {{"patterns", {{{"mass", {0.0, 0.1, 0.2, 0.0}}}}}, {"seed", 1}};
  CHECK(rejected_pointer(body) == "/distribution/seed");
  body = example();
  body["distribution"]["standard_deviation"]["frequncy"] = 0.01;
  CHECK(rejected_pointer(body) == "/distribution/standard_deviation/frequncy");
  body["distribution"] = {{"patterns", {{{"mass", {0.0, 0.1, 0.2, 0.0}}}}}};
  CHECK(rejected_pointer(body) == "(accepted)");
}

TEST_CASE("a sweep's plan gives every sample to exactly one task", "[mistuning][sweep]") {
  const Json plan = sweep_plan_document(example(), 7, Limits{});
  CHECK(plan.at("tasks") == 7);
  int next = 0;
  for (const Json& range : plan.at("task_samples")) {
    CHECK(range[0] == next);
    CHECK(range[1].get<int>() >= next);
    next = range[1];
  }
  CHECK(next == 40);
  try {
    sweep_plan_document(example(), 41, Limits{});
    FAIL("41 tasks of 40 samples were planned");
  } catch (const RequestError& error) {
    CHECK(error.errors().front().pointer == "/tasks");
  }
}

TEST_CASE("a sample's record round-trips exactly", "[mistuning][sweep]") {
  for (const SweepSample& sample : awkward_samples(6)) {
    const Json text = Json::parse(sample_json(sample).dump());
    CHECK(sample_from_json(text) == sample);
  }
}

TEST_CASE("merge names the tasks without output and reduces the others' records in sample order",
          "[mistuning][sweep]") {
  const Json plan = sweep_plan_document(example(), 4, Limits{});
  const std::vector<SweepSample> samples = awkward_samples(40);
  const Json tuned = {
      {"least_damping_ratio", 0.01}, {"least_damped_frequency_hz", 107.0}, {"flutter", false}};
  std::vector<std::optional<Json>> outputs(4);
  for (int t : {3, 0, 2}) {  // task 1 has not run
    const SampleRange range = task_samples(40, 4, t);
    Json records = Json::array();
    for (int i = range.end - 1; i >= range.first; --i) records.push_back(sample_json(samples[i]));
    outputs[t] = Json{{"task", t},         {"first", range.first},
                      {"end", range.end},  {"plan_id", plan.at("plan_id")},
                      {"tuned", tuned},    {"warnings", Json::array()},
                      {"samples", records}};
  }
  try {
    merge_sweep_tasks(plan, outputs, Limits{});
    FAIL("merged without task 1");
  } catch (const MissingSweepTasks& missing) {
    CHECK(missing.tasks() == std::vector<int>{1});
  }
  outputs[1] = outputs[0];
  CHECK_THROWS_AS(merge_sweep_tasks(plan, outputs, Limits{}), std::invalid_argument);
  const SampleRange range = task_samples(40, 4, 1);
  (*outputs[1])["task"] = 1;
  (*outputs[1])["samples"] = Json::array();
  for (int i = range.first; i < range.end; ++i)
    (*outputs[1])["samples"].push_back(sample_json(samples[i]));
  const MistuningSweepRequest request = read_mistuning_sweep_request(example(), Limits{});
  const Json in_one_process =
      sweep_statistics_json(request.sweep, tuned, sweep_statistics(samples, 4), Json::array());
  CHECK(merge_sweep_tasks(plan, outputs, Limits{}).dump() == in_one_process.dump());
  (*outputs[2])["plan_id"] = "another";
  CHECK_THROWS_AS(merge_sweep_tasks(plan, outputs, Limits{}), std::invalid_argument);
}

TEST_CASE("indicial sweep refuses a bad request with exit code 2 naming the field",
          "[mistuning][sweep][cli]") {
  Json body = example();
  body["distribution"]["standard_deviation"]["mass"] = -0.1;
  const auto result = indicial::testing::run_indicial("sweep", body.dump());
  CHECK(result.exit_code == 2);
  CHECK(result.out.empty());
  CHECK(result.err.find("/distribution/standard_deviation/mass") != std::string::npos);
}
