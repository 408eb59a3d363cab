// The API tokens a service accepts: each known by the SHA-256 of its text (the token itself is
// never stored), a name that the logs and job ownership use, and a role.
//
// A tokens file has one token a line, `<sha256 hex> <name> <role>`, fields separated by blanks;
// blank lines and lines starting with '#' are skipped. Roles rank read < submit < admin.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace indicial::service {

enum class Role { kRead, kSubmit, kAdmin };

std::string_view to_string(Role role);  // "read", "submit", "admin"

// The holder of a token the table knows.
struct TokenHolder {
  std::string name;
  Role role;
};

// A tokens file that cannot be read as one; what() names the line.
class TokensFileError : public std::runtime_error {
 public:
  TokensFileError(std::size_t line, const std::string& problem);
  std::size_t line() const { return line_; }

 private:
  std::size_t line_;
};

class TokenTable {
 public:
  // Reads the text of a tokens file; throws TokensFileError for a malformed line, a repeated
  // hash or name, or a text that names no token.
  static TokenTable parse(std::string_view text);
  // Reads the file at `path`; throws std::runtime_error when it cannot be read.
  static TokenTable read_file(const std::string& path);

  // The holder of `token`: its SHA-256 is compared with every entry in time independent of
  // where the digests differ, so that no answer reveals how close a guess came.
  std::optional<TokenHolder> identify(std::string_view token) const;

  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::string digest;  // 64 lowercase hex digits
    TokenHolder holder;
  };
  std::vector<Entry> entries_;
};

}  // namespace indicial::service
