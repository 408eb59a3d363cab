// The HTTP request and response as the service's handlers see them: plain values, independent
// of the HTTP library, so that every route can be called and tested without a socket.
#pragma once

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace indicial::service {

// Orders header names ignoring ASCII case (RFC 9110 section 5.1: field names are case-insensitive).
struct CaseInsensitiveLess {
  using is_transparent = void;
  bool operator()(std::string_view a, std::string_view b) const {
    return std::lexicographical_compare(
        a.begin(), a.end(), b.begin(), b.end(),
        [](unsigned char x, unsigned char y) { return std::tolower(x) < std::tolower(y); });
  }
};

inline bool equals_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && !CaseInsensitiveLess{}(a, b) && !CaseInsensitiveLess{}(b, a);
}

using HttpHeaders = std::multimap<std::string, std::string, CaseInsensitiveLess>;

// The first value of header `name`, if present.
inline std::optional<std::string> find_header(const HttpHeaders& headers, std::string_view name) {
  const auto it = headers.find(name);
  if (it == headers.end()) return std::nullopt;
  return it->second;
}

// Who made a request, as the server's gate (HttpServer::set_gate) established it.
struct Caller {
  std::string name;   // the name of the caller's token; "" when the service takes no tokens
  bool admin = true;  // may see and act on what every caller made; false: only its own
};

struct HttpRequest {
  std::string method;  // upper case, e.g. "GET"
  std::string path;    // percent-decoded, without the query, e.g. "/v1/jobs/42/result"
  std::string route;   // the matched route pattern, e.g. "/v1/jobs/{id}/result"
  std::map<std::string, std::string> path_params;        // {"id": "42"}
  std::multimap<std::string, std::string> query_params;  // decoded ?name=value pairs
  HttpHeaders headers;
  std::string body;
  std::string request_id;  // the X-Request-Id this request is answered with
  Caller caller;           // filled by the gate before the route's handler runs
  // True once the client has closed its connection: nobody will read the answer. Call it only
  // on the thread that answers the request; always false without a socket.
  std::function<bool()> client_gone = [] { return false; };

  std::optional<std::string> header(std::string_view name) const {
    return find_header(headers, name);
  }
  // The media type of the body, lower case and without parameters ("application/json"), or ""
  // when the request has no Content-Type.
  std::string content_type() const {
    std::string type = header("Content-Type").value_or("");
    type = type.substr(0, type.find(';'));
    const auto not_space = [](unsigned char c) { return !std::isspace(c); };
    type.erase(type.begin(), std::find_if(type.begin(), type.end(), not_space));
    type.erase(std::find_if(type.rbegin(), type.rend(), not_space).base(), type.end());
    std::transform(type.begin(), type.end(), type.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return type;
  }
  // The value of path segment `{name}`; "" when the route has no such segment.
  std::string path_param(const std::string& name) const {
    const auto it = path_params.find(name);
    return it == path_params.end() ? std::string() : it->second;
  }
  // The first value of query parameter `name`, if present.
  std::optional<std::string> query(const std::string& name) const {
    const auto it = query_params.find(name);
    if (it == query_params.end()) return std::nullopt;
    return it->second;
  }
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";  // sent as Content-Type when body is not empty
  HttpHeaders headers;                            // extra headers (Location, Retry-After, ...)
  std::string body;
};

// A JSON response; strings that are not valid UTF-8 are replaced by U+FFFD rather than thrown on.
inline HttpResponse json_response(int status, const nlohmann::json& document) {
  HttpResponse response;
  response.status = status;
  response.body = document.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return response;
}

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

}  // namespace indicial::service
