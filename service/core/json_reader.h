// Typed reading of request documents: every failure names the field by its JSON pointer.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "request_error.h"

namespace indicial::service {

// Parses a request body; malformed JSON (including invalid UTF-8) is a 400 RequestError.
nlohmann::json parse_request_body(const std::string& body);

// A view of one JSON object of a request at `pointer`. Which keys an object may have is the
// published schema's rule (every object schema forbids additional properties, and every request
// is validated against it before a reader sees it): a reader reads the keys it knows and ignores
// no rule of its own about the others.
class ObjectReader {
 public:
  // Requires `value` to be an object.
  ObjectReader(const nlohmann::json& value, std::string pointer);

  bool has(const char* key) const;
  std::string pointer_to(const char* key) const { return pointer_ + "/" + key; }
  const nlohmann::json& at(const char* key) const;

  // A finite number; `required` fields throw when absent, optional ones return `fallback`.
  double number(const char* key) const;
  double number_or(const char* key, double fallback) const;
  int integer(const char* key, int minimum, int maximum) const;
  int integer_or(const char* key, int fallback, int minimum, int maximum) const;
  bool boolean_or(const char* key, bool fallback) const;
  std::string string(const char* key) const;
  std::vector<double> numbers(const char* key) const;  // an array of finite numbers
  ObjectReader object(const char* key) const;

 private:
  const nlohmann::json& value_;
  std::string pointer_;
};

// A finite number at `pointer` (rejects strings, booleans, NaN and overflowed literals).
double finite_number(const nlohmann::json& value, const std::string& pointer);

// Throws a 422 RequestError for `pointer` unless `condition` holds.
void require(bool condition, const std::string& pointer, const std::string& message);

}  // namespace indicial::service
