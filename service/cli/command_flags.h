// The flags and environment variables of the commands that take options.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace indicial::service {

// The variable's value, or `fallback` when it is unset or empty.
std::string environment_or(const char* variable, const std::string& fallback);

using Flags = std::multimap<std::string, std::string>;

// `--flag value` pairs, each flag one of `known`, and value-less `switches` (kept with the value
// ""); a flag may be repeated. nullopt (with a message naming `command`) otherwise.
std::optional<Flags> parse_flags(const std::string& command, const std::vector<std::string>& args,
                                 const std::vector<std::string>& known,
                                 const std::vector<std::string>& switches = {});

}  // namespace indicial::service
