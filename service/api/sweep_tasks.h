// A mistuning sweep split into independent tasks that a batch system runs with the same binary,
// sharing nothing but files: a plan (the request and which samples each task runs), one output
// per task (its samples' records), and a merge that reduces the records of every task in sample
// order, so its statistics are those of the sweep run in one process, bit for bit.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

#include "mistuning_sweep_request.h"

namespace indicial::service {

// The samples [first, end) of task t of n: [t S / n, (t + 1) S / n), every task 0 or more.
struct SampleRange {
  int first = 0;
  int end = 0;
};
SampleRange task_samples(int samples, int tasks, int task);

// The plan of `body` in `tasks` tasks (1..samples): {"format", "request", "samples", "tasks",
// "task_samples": [[first, end], ...], "plan_id"}. The request is read and checked (422 as for
// the in-process sweep); nothing is computed.
nlohmann::json sweep_plan_document(const nlohmann::json& body, int tasks, const Limits& limits);

// Runs task `task` of the plan: {"task", "first", "end", "plan_id", "tuned", "warnings",
// "samples": [records]}. 422 at "/task" for a task outside the plan.
nlohmann::json sweep_task_document(const nlohmann::json& plan, int task, const Limits& limits,
                                   Store* store);

// The tasks without an output (tasks[t] empty) when merging.
class MissingSweepTasks : public std::runtime_error {
 public:
  explicit MissingSweepTasks(std::vector<int> tasks);
  const std::vector<int>& tasks() const { return tasks_; }

 private:
  std::vector<int> tasks_;
};

// The statistics document of the plan from every task's output (tasks[t] for task t), the same as
// mistuning_sweep_document's. Throws MissingSweepTasks naming the tasks without an output, and
// std::invalid_argument for an output of another plan or of other samples, or tasks that disagree
// on the tuned rotor.
nlohmann::json merge_sweep_tasks(const nlohmann::json& plan,
                                 const std::vector<std::optional<nlohmann::json>>& tasks,
                                 const Limits& limits);

}  // namespace indicial::service
