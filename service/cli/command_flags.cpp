#include "command_flags.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>

namespace indicial::service {

std::string environment_or(const char* variable, const std::string& fallback) {
  const char* value = std::getenv(variable);
  return value != nullptr && *value != '\0' ? std::string(value) : fallback;
}

std::optional<Flags> parse_flags(const std::string& command, const std::vector<std::string>& args,
                                 const std::vector<std::string>& known,
                                 const std::vector<std::string>& switches) {
  Flags flags;
  const auto listed = [](const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (listed(switches, args[i])) {
      flags.emplace(args[i], "");
      continue;
    }
    if (!listed(known, args[i]) || i + 1 >= args.size()) {
      std::cerr << "indicial " << command << ": unknown or incomplete option '" << args[i] << "'\n";
      return std::nullopt;
    }
    flags.emplace(args[i], args[i + 1]);
    ++i;
  }
  return flags;
}

}  // namespace indicial::service
