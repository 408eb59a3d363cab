#include "cors.h"

#include <algorithm>
#include <cctype>

namespace indicial::service {
namespace {

constexpr std::string_view kAllowedHeaders = "Authorization, Content-Type, Accept, If-None-Match";
// Response headers a page may read besides the CORS-safelisted ones.
constexpr std::string_view kExposedHeaders =
    "ETag, Location, Retry-After, WWW-Authenticate, X-Cache, X-Request-Id";
constexpr std::string_view kPreflightMaxAgeS = "600";

}  // namespace

CorsPolicy::CorsPolicy(std::vector<std::string> origins) : origins_(std::move(origins)) {}

bool CorsPolicy::is_valid_origin(std::string_view origin, std::string* error) {
  const auto fail = [&](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  std::string_view rest = origin;
  for (const std::string_view scheme : {"http://", "https://"}) {
    if (rest.substr(0, scheme.size()) == scheme) rest.remove_prefix(scheme.size());
  }
  if (rest.size() == origin.size()) {
    return fail("CORS origin '" + std::string(origin) + "' must start with http:// or https://");
  }
  const std::size_t colon = rest.find(':');
  const std::string_view host = rest.substr(0, colon);
  const std::string_view port =
      colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
  const bool host_ok = !host.empty() && std::all_of(host.begin(), host.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '-' || c == '.';
  });
  const bool port_ok =
      colon == std::string_view::npos ||
      (!port.empty() && port.size() <= 5 &&
       std::all_of(port.begin(), port.end(), [](unsigned char c) { return std::isdigit(c); }));
  if (!host_ok || !port_ok) {
    return fail("CORS origin '" + std::string(origin) +
                "' must be scheme://host[:port] with no path");
  }
  return true;
}

std::optional<std::string> CorsPolicy::listed_origin(const HttpRequest& request) const {
  const std::optional<std::string> origin = request.header("Origin");
  if (!origin || std::find(origins_.begin(), origins_.end(), *origin) == origins_.end()) {
    return std::nullopt;
  }
  return origin;
}

bool CorsPolicy::is_preflight(const HttpRequest& request) const {
  return request.method == "OPTIONS" && request.header("Access-Control-Request-Method") &&
         listed_origin(request);
}

HttpResponse CorsPolicy::preflight(const std::string& allowed_methods) const {
  HttpResponse response;
  response.status = 204;
  response.headers.emplace("Access-Control-Allow-Methods", allowed_methods);
  response.headers.emplace("Access-Control-Allow-Headers", std::string(kAllowedHeaders));
  response.headers.emplace("Access-Control-Max-Age", std::string(kPreflightMaxAgeS));
  return response;
}

void CorsPolicy::allow_reading(const HttpRequest& request, HttpResponse& response) const {
  const std::optional<std::string> origin = listed_origin(request);
  if (!origin) return;
  response.headers.emplace("Access-Control-Allow-Origin", *origin);
  response.headers.emplace("Access-Control-Expose-Headers", std::string(kExposedHeaders));
  response.headers.emplace("Vary", "Origin");
}

}  // namespace indicial::service
