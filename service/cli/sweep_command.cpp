#include "sweep_command.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>

#include "command_flags.h"
#include "json_reader.h"
#include "json_text.h"
#include "mistuning_sweep_request.h"
#include "service_limits.h"
#include "store.h"
#include "sweep_tasks.h"

namespace indicial::service {
namespace {

namespace fs = std::filesystem;

constexpr int kExitMissingTasks = 3;

std::optional<std::string> flag_of(const Flags& flags, const char* name) {
  const auto found = flags.find(name);
  if (found == flags.end()) return std::nullopt;
  return found->second;
}

std::string read_text(std::istream& in) {
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The JSON document of a file (stdin when no path is given).
nlohmann::json read_document(const std::optional<std::string>& path) {
  if (!path) return parse_request_body(read_text(std::cin));
  std::ifstream file(*path, std::ios::binary);
  if (!file) throw RequestError(400, "Unreadable input", {{"", "cannot open " + *path}});
  return parse_request_body(read_text(file));
}

// Writes `text` to `path` through a temporary file beside it, renamed over it when complete: a
// reader sees the old file or the whole new one, never a part.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path temporary =
      path.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file << text;
    file.flush();
    if (!file) throw std::runtime_error("cannot write " + temporary.string());
  }
  fs::rename(temporary, path);
}

void emit(const nlohmann::json& document, const std::optional<std::string>& out) {
  const std::string text = json_text(document) + "\n";
  if (out) {
    write_atomically(*out, text);
  } else {
    std::cout << text;
  }
}

fs::path task_path(const fs::path& plan, int task) {
  return plan / ("task-" + std::to_string(task) + ".json");
}

// --task, else JOB_COMPLETION_INDEX (Kubernetes Indexed Job), else SLURM_ARRAY_TASK_ID.
std::optional<int> task_index(const Flags& flags) {
  std::string text = flag_of(flags, "--task")
                         .value_or(environment_or("JOB_COMPLETION_INDEX",
                                                  environment_or("SLURM_ARRAY_TASK_ID", "")));
  if (text.empty()) return std::nullopt;
  std::size_t used = 0;
  int index = -1;
  try {
    index = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || index < 0) return std::nullopt;
  return index;
}

int in_process(const Flags& flags) {
  const std::optional<std::string> db = flag_of(flags, "--db");
  std::unique_ptr<Store> store = db ? Store::open(*db) : nullptr;
  emit(mistuning_sweep_document(read_document(flag_of(flags, "--input")),
                                Limits::from_environment(), store.get()),
       flag_of(flags, "--out"));
  return 0;
}

int plan(const Flags& flags) {
  const std::optional<std::string> out = flag_of(flags, "--out");
  const std::optional<std::string> tasks = flag_of(flags, "--tasks");
  if (!out || !tasks) {
    std::cerr << "indicial sweep plan: needs --tasks N and --out DIR\n";
    return 2;
  }
  int count = 0;
  try {
    count = std::stoi(*tasks);
  } catch (const std::exception&) {
    throw RequestError("/tasks", "must be a whole number");
  }
  const nlohmann::json document = sweep_plan_document(read_document(flag_of(flags, "--input")),
                                                      count, Limits::from_environment());
  fs::create_directories(*out);
  write_atomically(fs::path(*out) / "plan.json", document.dump() + "\n");
  std::cerr << "indicial sweep plan: " << document.at("samples") << " samples in " << count
            << " tasks, plan " << document.at("plan_id") << " in " << *out << "\n";
  return 0;
}

nlohmann::json read_plan(const fs::path& directory) {
  std::ifstream file(directory / "plan.json", std::ios::binary);
  if (!file) throw std::runtime_error("no plan.json in " + directory.string());
  return nlohmann::json::parse(read_text(file));
}

int run(const Flags& flags) {
  const std::optional<std::string> directory = flag_of(flags, "--plan");
  const std::optional<int> task = task_index(flags);
  if (!directory || !task) {
    std::cerr << "indicial sweep run: needs --plan DIR and a task index >= 0 (--task I, "
                 "JOB_COMPLETION_INDEX or SLURM_ARRAY_TASK_ID)\n";
    return 2;
  }
  const std::optional<std::string> db = flag_of(flags, "--db");
  std::unique_ptr<Store> store = db ? Store::open(*db) : nullptr;
  const nlohmann::json output =
      sweep_task_document(read_plan(*directory), *task, Limits::from_environment(), store.get());
  write_atomically(task_path(*directory, *task), output.dump() + "\n");
  return 0;
}

int merge(const Flags& flags) {
  const std::optional<std::string> directory = flag_of(flags, "--plan");
  if (!directory) {
    std::cerr << "indicial sweep merge: needs --plan DIR\n";
    return 2;
  }
  const nlohmann::json plan = read_plan(*directory);
  std::vector<std::optional<nlohmann::json>> outputs;
  for (int t = 0; t < plan.at("tasks").get<int>(); ++t) {
    std::ifstream file(task_path(*directory, t), std::ios::binary);
    outputs.push_back(file ? std::optional(nlohmann::json::parse(read_text(file))) : std::nullopt);
  }
  try {
    emit(merge_sweep_tasks(plan, outputs, Limits::from_environment()), flag_of(flags, "--out"));
  } catch (const MissingSweepTasks& missing) {
    std::cerr << "indicial sweep merge: " << missing.what() << " in " << *directory << ":";
    for (int t : missing.tasks()) std::cerr << " " << task_path(*directory, t).filename().string();
    std::cerr << "; run them (indicial sweep run --plan " << *directory
              << " --task I) and merge again\n";
    return kExitMissingTasks;
  }
  return 0;
}

}  // namespace

int run_sweep_command(const std::vector<std::string>& args) {
  if (args.size() == 1 && args.front() == "--help") {
    std::cout << "usage: indicial sweep [--input FILE] [--db PATH] [--out FILE]\n"
                 "       indicial sweep plan [--input FILE] --tasks N --out DIR\n"
                 "       indicial sweep run --plan DIR [--task I] [--db PATH]\n"
                 "       indicial sweep merge --plan DIR [--out FILE]\n"
                 "exit codes: 0 success, 2 bad usage or request, 3 merge refused (tasks without "
                 "output), 1 other failure\n";
    return 0;
  }
  const std::string step = args.empty() ? "" : args.front();
  const bool stepped = step == "plan" || step == "run" || step == "merge";
  const std::vector<std::string> rest(args.begin() + (stepped ? 1 : 0), args.end());
  const std::string command = stepped ? "sweep " + step : "sweep";
  const auto flags = step == "plan"    ? parse_flags(command, rest, {"--input", "--tasks", "--out"})
                     : step == "run"   ? parse_flags(command, rest, {"--plan", "--task", "--db"})
                     : step == "merge" ? parse_flags(command, rest, {"--plan", "--out"})
                                       : parse_flags(command, rest, {"--input", "--db", "--out"});
  if (!flags) return 2;
  try {
    if (step == "plan") return plan(*flags);
    if (step == "run") return run(*flags);
    if (step == "merge") return merge(*flags);
    return in_process(*flags);
  } catch (const RequestError& error) {
    for (const FieldError& field : error.errors()) {
      std::cerr << "indicial " << command << ": "
                << (field.pointer.empty() ? "(body)" : field.pointer) << ": " << field.message
                << "\n";
    }
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "indicial " << command << ": " << error.what() << "\n";
    return 1;
  }
}

}  // namespace indicial::service
