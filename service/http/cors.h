// Cross-origin resource sharing (the Fetch standard's CORS protocol) for browser-based tools:
// requests from a listed origin get the headers that let the page read the answer, preflight
// requests of a listed origin are answered, and any other origin gets no CORS header at all.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "http_types.h"

namespace indicial::service {

class CorsPolicy {
 public:
  // `origins` are serialized origins such as "https://tools.example.com:8443"; none: CORS off.
  explicit CorsPolicy(std::vector<std::string> origins = {});

  // True if `origin` is "http://" or "https://" and a host, with an optional port and nothing
  // after it; otherwise says in `error` what is wrong.
  static bool is_valid_origin(std::string_view origin, std::string* error);

  // True for an OPTIONS request of a listed origin asking with Access-Control-Request-Method.
  bool is_preflight(const HttpRequest& request) const;
  // The 204 answer to a preflight of a resource that takes `allowed_methods` ("GET, POST"),
  // before allow_reading adds the origin as to every answer.
  HttpResponse preflight(const std::string& allowed_methods) const;
  // Adds Access-Control-Allow-Origin and Vary: Origin to the answer of a listed origin.
  void allow_reading(const HttpRequest& request, HttpResponse& response) const;

 private:
  std::optional<std::string> listed_origin(const HttpRequest& request) const;

  std::vector<std::string> origins_;
};

}  // namespace indicial::service
