// CORS: off by default; a listed origin's requests may be read and its preflights are answered
// (without a token); an unlisted origin gets no CORS header.
#include "cors.h"

#include <catch2/catch.hpp>

#include "app_fixture.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

constexpr const char* kTool = "https://tools.example.com";

HttpHeaders preflight_from(const std::string& origin, const std::string& method = "POST") {
  return {{"Origin", origin},
          {"Access-Control-Request-Method", method},
          {"Access-Control-Request-Headers", "authorization, content-type"}};
}

bool has_cors_headers(const HttpResponse& response) {
  for (const auto& [name, value] : response.headers) {
    if (name.rfind("Access-Control-", 0) == 0) return true;
  }
  return false;
}

std::optional<std::string> header(const HttpResponse& response, const std::string& name) {
  return find_header(response.headers, name);
}

}  // namespace

TEST_CASE("origins must be scheme://host or scheme://host:port", "[cors]") {
  std::string error;
  CHECK(CorsPolicy::is_valid_origin("https://tools.example.com", &error));
  CHECK(CorsPolicy::is_valid_origin("http://localhost:5173", &error));
  for (const char* bad : {"tools.example.com", "https://tools.example.com/", "https://", "ftp://x",
                          "https://x:port", "https://x:123456", "*"}) {
    INFO(bad);
    CHECK_FALSE(CorsPolicy::is_valid_origin(bad, &error));
    CHECK(error.find(bad) != std::string::npos);
  }
  AppOptions options;
  options.server.cors_origins = {"https://x/"};
  CHECK_FALSE(options.server.is_valid(&error));
}

TEST_CASE("without origins configured no CORS header is sent", "[cors]") {
  RunningApp test;
  const HttpResponse preflight = call(test.app, "OPTIONS", "/v1/jobs", "", preflight_from(kTool));
  CHECK(preflight.status == 204);
  CHECK(header(preflight, "Allow") == std::optional<std::string>("GET, HEAD, POST, OPTIONS"));
  CHECK_FALSE(has_cors_headers(preflight));
  CHECK_FALSE(has_cors_headers(call(test.app, "GET", "/v1/health", "", {{"Origin", kTool}})));
}

TEST_CASE("a listed origin's preflight is answered without a token", "[cors]") {
  RunningApp test([](AppOptions& options) {
    options.server.cors_origins = {"http://localhost:5173", kTool};
    options.tokens = TokenTable::parse(sha256_hex("secret") + " alice submit\n");
  });
  const HttpResponse preflight = call(test.app, "OPTIONS", "/v1/jobs", "", preflight_from(kTool));
  CHECK(preflight.status == 204);
  CHECK(preflight.body.empty());
  CHECK(header(preflight, "Access-Control-Allow-Origin") == std::optional<std::string>(kTool));
  CHECK(preflight.headers.count("Access-Control-Allow-Origin") == 1);  // browsers refuse two
  CHECK(header(preflight, "Access-Control-Allow-Methods") ==
        std::optional<std::string>("GET, HEAD, POST, OPTIONS"));
  const std::string allowed = header(preflight, "Access-Control-Allow-Headers").value_or("");
  for (const char* name : {"Authorization", "Content-Type", "Accept", "If-None-Match"}) {
    CHECK(allowed.find(name) != std::string::npos);
  }
  CHECK(header(preflight, "Access-Control-Max-Age"));
  CHECK(header(preflight, "Vary") == std::optional<std::string>("Origin"));

  // The request that follows, and a refusal of it, can be read by the page.
  HttpHeaders headers = {{"Origin", kTool}, {"Authorization", "Bearer secret"}};
  const HttpResponse listed = call(test.app, "GET", "/v1/jobs", "", headers);
  CHECK(listed.status == 200);
  CHECK(header(listed, "Access-Control-Allow-Origin") == std::optional<std::string>(kTool));
  CHECK(listed.headers.count("Access-Control-Allow-Origin") == 1);
  const HttpResponse refused = call(test.app, "GET", "/v1/jobs", "", {{"Origin", kTool}});
  CHECK(refused.status == 401);
  CHECK(header(refused, "Access-Control-Allow-Origin") == std::optional<std::string>(kTool));
  CHECK(header(refused, "Access-Control-Expose-Headers").value_or("").find("WWW-Authenticate") !=
        std::string::npos);
}

TEST_CASE("an unlisted origin gets no CORS header and its preflight no permission", "[cors]") {
  RunningApp test([](AppOptions& options) { options.server.cors_origins = {kTool}; });
  for (const char* other :
       {"https://evil.example.com", "https://tools.example.com:444", "http://tools.example.com"}) {
    INFO(other);
    const HttpResponse preflight = call(test.app, "OPTIONS", "/v1/jobs", "", preflight_from(other));
    CHECK(preflight.status == 204);  // the plain OPTIONS answer, with Allow only
    CHECK_FALSE(has_cors_headers(preflight));
    CHECK_FALSE(has_cors_headers(call(test.app, "GET", "/v1/health", "", {{"Origin", other}})));
  }
  // No path, no preflight: an unknown resource stays 404 for a listed origin too.
  CHECK(call(test.app, "OPTIONS", "/v1/nothing", "", preflight_from(kTool)).status == 404);
}
