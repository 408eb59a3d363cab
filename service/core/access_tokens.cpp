#include "access_tokens.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <sstream>

#include "digests.h"

namespace indicial::service {
namespace {

constexpr std::size_t kDigestLength = 64;
constexpr std::size_t kMaxNameLength = 64;
constexpr std::array<std::pair<std::string_view, Role>, 3> kRoles = {
    {{"read", Role::kRead}, {"submit", Role::kSubmit}, {"admin", Role::kAdmin}}};

std::vector<std::string> fields_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> fields;
  for (std::string field; in >> field;) fields.push_back(field);
  return fields;
}

bool is_hex_digest(const std::string& text) {
  return text.size() == kDigestLength && std::all_of(text.begin(), text.end(), [](unsigned char c) {
           return std::isxdigit(c) != 0;
         });
}

bool is_token_name(const std::string& text) {
  return !text.empty() && text.size() <= kMaxNameLength &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) {
           return std::isalnum(c) != 0 || c == '-' || c == '_' || c == '.' || c == '@';
         });
}

std::string lower_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// Byte-wise comparison of two equally long strings that reads every byte whatever differs.
bool equal_in_constant_time(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char difference = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    difference |= static_cast<unsigned char>(a[i] ^ b[i]);
  }
  return difference == 0;
}

}  // namespace

std::string_view to_string(Role role) {
  for (const auto& [name, value] : kRoles) {
    if (value == role) return name;
  }
  return "unknown";
}

TokensFileError::TokensFileError(std::size_t line, const std::string& problem)
    : std::runtime_error("line " + std::to_string(line) + ": " + problem), line_(line) {}

TokenTable TokenTable::parse(std::string_view text) {
  TokenTable table;
  std::istringstream in{std::string(text)};
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::vector<std::string> fields = fields_of(line);
    if (fields.empty() || fields.front().front() == '#') continue;
    if (fields.size() != 3) {
      throw TokensFileError(number, "expected '<sha256 hex> <name> <role>', found " +
                                        std::to_string(fields.size()) + " fields");
    }
    if (!is_hex_digest(fields[0])) {
      throw TokensFileError(number, "the hash must be 64 hex digits (the SHA-256 of the token)");
    }
    if (!is_token_name(fields[1])) {
      throw TokensFileError(number, "the name must be 1 to 64 characters of A-Z a-z 0-9 . _ - @");
    }
    const auto role = std::find_if(kRoles.begin(), kRoles.end(),
                                   [&](const auto& known) { return known.first == fields[2]; });
    if (role == kRoles.end()) {
      throw TokensFileError(number,
                            "the role must be read, submit or admin, not '" + fields[2] + "'");
    }
    Entry entry{lower_case(fields[0]), {fields[1], role->second}};
    for (const Entry& known : table.entries_) {
      if (known.digest == entry.digest) throw TokensFileError(number, "the hash is listed twice");
      if (known.holder.name == entry.holder.name) {
        throw TokensFileError(number, "the name '" + entry.holder.name + "' is listed twice");
      }
    }
    table.entries_.push_back(std::move(entry));
  }
  if (table.entries_.empty()) throw TokensFileError(number, "the file names no token");
  return table;
}

TokenTable TokenTable::read_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot read the tokens file " + path);
  std::ostringstream text;
  text << file.rdbuf();
  return parse(text.str());
}

std::optional<TokenHolder> TokenTable::identify(std::string_view token) const {
  const std::string digest = sha256_hex(std::string(token));
  std::optional<TokenHolder> holder;
  for (const Entry& entry : entries_) {
    if (equal_in_constant_time(entry.digest, digest)) holder = entry.holder;
  }
  return holder;
}

}  // namespace indicial::service
