// load_client: drives a running indicial service over loopback for a bounded time and prints
// the figures of one phase as a JSON line. Exit code 0 when no request failed (documented 429s
// are counted, not failed), 1 otherwise, 2 for bad usage.
//
//   load_client coefficients --url URL --body FILE [--connections 64] [--seconds 30]
//   load_client jobs         --url URL --body FILE [--connections 16] [--seconds 30]
//                            [--batch 4] [--pause-ms 50]
//   load_client slowloris    --url URL --body FILE [--connections 4] [--seconds 20]
//                            [--pause-ms 50] [--slow 8] [--trickle-ms 1000]
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "load_phases.h"

namespace {

using indicial::load::PhaseOptions;

constexpr const char* kUsage =
    "usage: load_client coefficients|jobs|slowloris --url URL --body FILE [--connections N]\n"
    "       [--seconds S] [--batch N] [--pause-ms MS] [--slow N] [--trickle-ms MS]\n";

// The phase options from `--flag value` pairs; throws std::invalid_argument when malformed.
PhaseOptions parse_options(int argc, char** argv) {
  PhaseOptions options;
  const auto milliseconds = [](const std::string& text, double scale) {
    return std::chrono::milliseconds(static_cast<long long>(std::stod(text) * scale));
  };
  const std::map<std::string, std::function<void(const std::string&)>> setters = {
      {"--url", [&](const std::string& v) { options.url = v; }},
      {"--body",
       [&](const std::string& v) {
         std::ifstream file(v);
         if (!file) throw std::invalid_argument("cannot read " + v);
         std::ostringstream text;
         text << file.rdbuf();
         options.body = text.str();
       }},
      {"--connections", [&](const std::string& v) { options.connections = std::stoi(v); }},
      {"--seconds", [&](const std::string& v) { options.duration = milliseconds(v, 1e3); }},
      {"--batch", [&](const std::string& v) { options.batch = std::stoi(v); }},
      {"--pause-ms", [&](const std::string& v) { options.pause = milliseconds(v, 1.0); }},
      {"--slow", [&](const std::string& v) { options.slow_connections = std::stoi(v); }},
      {"--trickle-ms", [&](const std::string& v) { options.trickle = milliseconds(v, 1.0); }},
  };
  for (int i = 2; i < argc; i += 2) {
    const auto setter = setters.find(argv[i]);
    if (setter == setters.end() || i + 1 >= argc) {
      throw std::invalid_argument(std::string("unknown or incomplete option ") + argv[i]);
    }
    setter->second(argv[i + 1]);
  }
  if (options.body.empty()) throw std::invalid_argument("--body is required");
  if (options.connections < 1 || options.batch < 1 || options.slow_connections < 0) {
    throw std::invalid_argument("--connections and --batch must be positive");
  }
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  const std::map<std::string, std::function<nlohmann::json(const PhaseOptions&)>> phases = {
      {"coefficients", indicial::load::run_coefficient_phase},
      {"jobs", indicial::load::run_job_phase},
      {"slowloris", indicial::load::run_slowloris_phase},
  };
  const auto phase = argc > 1 ? phases.find(argv[1]) : phases.end();
  if (phase == phases.end()) {
    std::cerr << kUsage;
    return 2;
  }
  PhaseOptions options;
  try {
    options = parse_options(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "load_client: " << error.what() << "\n" << kUsage;
    return 2;
  }
  const nlohmann::json report = phase->second(options);
  std::cout << report.dump() << std::endl;
  return report.value("errors", 1) == 0 ? 0 : 1;
}
