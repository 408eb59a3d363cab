// Runs the indicial binary as a user would, capturing exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace indicial::testing {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// `indicial <arguments>` with `input` on stdin.
inline ProcessResult run_indicial(const std::string& arguments, const std::string& input) {
  const std::string base =
      "/tmp/indicial_test_" + std::to_string(::getpid()) + "_" + std::to_string(std::rand());
  { std::ofstream(base + ".in") << input; }
  const std::string command = std::string(INDICIAL_BINARY) + " " + arguments + " < " + base +
                              ".in > " + base + ".out 2> " + base + ".err";
  const int status = std::system(command.c_str());
  ProcessResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = slurp(base + ".out");
  result.err = slurp(base + ".err");
  for (const char* suffix : {".in", ".out", ".err"}) std::remove((base + suffix).c_str());
  return result;
}

}  // namespace indicial::testing
