#include "sweep_tasks.h"

#include <string>

#include "canonical_json.h"
#include "digests.h"
#include "input_errors.h"
#include "json_reader.h"

namespace indicial::service {
namespace {

constexpr const char* kPlanFormat = "indicial-sweep-plan/1";

std::string task_list(const std::vector<int>& tasks) {
  std::string list;
  for (int t : tasks) list += (list.empty() ? "" : ", ") + std::to_string(t);
  return list;
}

}  // namespace

SampleRange task_samples(int samples, int tasks, int task) {
  const auto bound = [&](int t) {
    return static_cast<int>(static_cast<long long>(t) * samples / tasks);
  };
  return {bound(task), bound(task + 1)};
}

nlohmann::json sweep_plan_document(const nlohmann::json& body, int tasks, const Limits& limits) {
  const MistuningSweepRequest request = read_mistuning_sweep_request(body, limits);
  const int samples = request.sweep.sample_count();
  require(tasks >= 1 && tasks <= samples, "/tasks",
          "must lie in 1.." + std::to_string(samples) + " (the sweep's samples)");
  nlohmann::json ranges = nlohmann::json::array();
  for (int t = 0; t < tasks; ++t) {
    const SampleRange range = task_samples(samples, tasks, t);
    ranges.push_back({range.first, range.end});
  }
  nlohmann::json plan = {{"format", kPlanFormat},
                         {"request", body},
                         {"samples", samples},
                         {"tasks", tasks},
                         {"task_samples", std::move(ranges)}};
  plan["plan_id"] = short_id(canonical_json(plan));
  return plan;
}

nlohmann::json sweep_task_document(const nlohmann::json& plan, int task, const Limits& limits,
                                   Store* store) {
  const int tasks = plan.at("tasks").get<int>();
  require(task >= 0 && task < tasks, "/task",
          "must lie in 0.." + std::to_string(tasks - 1) + " (the plan's tasks)");
  return answering_input_errors([&] {
    const MistuningSweepRequest request = read_mistuning_sweep_request(plan.at("request"), limits);
    const RotorRequest rotor = resolve_rotor(request.rotor, store);
    const TunedReference tuned = tuned_reference(request.sweep, rotor.aerodynamics);
    const SampleRange range = task_samples(request.sweep.sample_count(), tasks, task);
    nlohmann::json records = nlohmann::json::array();
    for (int i = range.first; i < range.end; ++i)
      records.push_back(sample_json(run_sample(request.sweep, rotor.aerodynamics, tuned, i)));
    return nlohmann::json{{"task", task},
                          {"first", range.first},
                          {"end", range.end},
                          {"plan_id", plan.at("plan_id")},
                          {"tuned", tuned_json(tuned)},
                          {"warnings", rotor.warnings},
                          {"samples", std::move(records)}};
  });
}

MissingSweepTasks::MissingSweepTasks(std::vector<int> tasks)
    : std::runtime_error("tasks " + task_list(tasks) + " have no output"),
      tasks_(std::move(tasks)) {}

nlohmann::json merge_sweep_tasks(const nlohmann::json& plan,
                                 const std::vector<std::optional<nlohmann::json>>& tasks,
                                 const Limits& limits) {
  const int count = plan.at("tasks").get<int>();
  std::vector<int> missing;
  for (int t = 0; t < count; ++t) {
    if (t >= static_cast<int>(tasks.size()) || !tasks[t]) missing.push_back(t);
  }
  if (!missing.empty()) throw MissingSweepTasks(missing);
  const MistuningSweepRequest request = read_mistuning_sweep_request(plan.at("request"), limits);
  std::vector<SweepSample> samples;
  const nlohmann::json& first = *tasks.front();
  for (int t = 0; t < count; ++t) {
    const nlohmann::json& output = *tasks[t];
    const SampleRange range = task_samples(request.sweep.sample_count(), count, t);
    const std::string name = "task " + std::to_string(t) + "'s output";
    if (output.at("plan_id") != plan.at("plan_id") || output.at("task").get<int>() != t)
      throw std::invalid_argument(name + " is of another plan or task");
    if (output.at("tuned") != first.at("tuned") || output.at("warnings") != first.at("warnings"))
      throw std::invalid_argument(name + " disagrees with task 0's on the tuned rotor");
    const nlohmann::json& records = output.at("samples");
    if (static_cast<int>(records.size()) != range.end - range.first)
      throw std::invalid_argument(name + " does not hold its samples");
    for (const nlohmann::json& record : records) {
      samples.push_back(sample_from_json(record));
      const int index = samples.back().index;
      if (index < range.first || index >= range.end)
        throw std::invalid_argument(name + " holds sample " + std::to_string(index));
    }
  }
  const SweepStatistics statistics = sweep_statistics(std::move(samples), request.sweep.blades);
  return sweep_statistics_json(request.sweep, first.at("tuned"), statistics, first.at("warnings"));
}

}  // namespace indicial::service
