// The adapter between cpp-httplib 0.11 and the service's plain handlers. The library's defaults
// are hardened here: every body is bounded (chunked and compressed ones are counted as read),
// error bodies written by handlers are kept, exception text never reaches the client, the
// worker pool and keep-alive are bounded, and start()/stop() are race-free. Connections (slow
// clients, deadlines, caps, pipelining, Range) are managed in http_connections.cpp.
#include "http_server.h"

#include <httplib.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <vector>

#include "access_log.h"
#include "http_connections.h"
#include "ids.h"
#include "problem.h"

namespace indicial::service {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::string_view kUnmatchedRoute = "unmatched";
constexpr std::string_view kRequestIdHeader = "X-Request-Id";
// Methods in the order an Allow header lists them; the first six can be routed.
constexpr std::string_view kMethods[] = {"GET",   "HEAD",   "POST",   "PUT",
                                         "PATCH", "DELETE", "OPTIONS"};

bool is_routable_method(std::string_view method) {
  return method != "HEAD" &&
         std::find(std::begin(kMethods), std::end(kMethods), method) != std::end(kMethods);
}

// "/v1/jobs/42" -> {"v1", "jobs", "42"}; "/" -> {""}.
std::vector<std::string> split_segments(std::string_view path) {
  std::vector<std::string> segments;
  if (path.empty() || path.front() != '/') return segments;
  std::size_t begin = 1;
  while (true) {
    const std::size_t end = path.find('/', begin);
    segments.emplace_back(path.substr(begin, end - begin));
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  return segments;
}

bool is_parameter(std::string_view segment) {
  return segment.size() > 2 && segment.front() == '{' && segment.back() == '}';
}

// A client-supplied request id is kept if it is 1..128 characters of [A-Za-z0-9._:-].
bool is_sane_request_id(std::string_view id) {
  if (id.empty() || id.size() > 128) return false;
  return std::all_of(id.begin(), id.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == ':';
  });
}

std::string describe(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

// The request being answered on this worker thread: the library calls the pre-routing
// handler, the route handler, the error handler and the logger of one request on one thread.
struct Exchange {
  bool active = false;
  Clock::time_point start;
  std::chrono::system_clock::time_point arrived;
  std::string request_id;
  std::string route;
  std::string caller;  // the name the gate gave the caller, for the access log
};
thread_local Exchange exchange;

// Headers the library adds to a request itself.
bool is_library_header(std::string_view name) {
  constexpr std::string_view kNames[] = {"REMOTE_ADDR", "REMOTE_PORT", "LOCAL_ADDR", "LOCAL_PORT"};
  return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

HttpRequest to_http_request(const httplib::Request& req) {
  HttpRequest request;
  request.method = req.method;
  request.path = req.path;
  request.query_params.insert(req.params.begin(), req.params.end());
  for (const auto& [name, value] : req.headers) {
    if (!is_library_header(name)) request.headers.emplace(name, value);
  }
  request.body = req.body;
  request.request_id = exchange.request_id;
  request.client_gone = current_client_disconnected;
  return request;
}

// Headers the server sets itself, whatever a handler puts in HttpResponse::headers.
bool is_managed_header(std::string_view name) {
  const auto same = [&](std::string_view other) { return equals_ignoring_case(name, other); };
  return same(kRequestIdHeader) || same("Content-Type") || same("Content-Length") ||
         same("Connection") || same("Accept-Ranges");
}

void copy_response(const HttpResponse& response, httplib::Response& res) {
  res.status = response.status;
  for (const auto& [name, value] : response.headers) {
    if (!is_managed_header(name)) res.set_header(name, value);
  }
  // Range is ignored (http_connections.h); the library would otherwise offer bytes on HEAD.
  res.set_header("Accept-Ranges", "none");
  if (!response.body.empty()) res.set_content(response.body, response.content_type);
}

// Sends `response` and then closes the connection, leaving the request body unread: the body
// is written by a content provider that reports failure once done, which makes the library
// drop the connection instead of parsing the unread body as the next request.
void reject_and_close(const HttpResponse& response, const httplib::Request& req,
                      httplib::Response& res) {
  copy_response(HttpResponse{response.status, "", response.headers, ""}, res);
  if (req.get_header_value("Connection") != "close") res.set_header("Connection", "close");
  auto body = std::make_shared<const std::string>(response.body);
  res.set_content_provider(body->size(), response.content_type,
                           [body](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             sink.write(body->data() + offset, length);
                             return false;
                           });
}

bool is_body_method(std::string_view method) {
  return method == "POST" || method == "PUT" || method == "PATCH";
}

// What is wrong with how a request frames its body, if anything. Bodies come with one
// Content-Length or as chunks, and only on POST, PUT and PATCH: the library does not read
// bodies of other methods, so they would be parsed as the next request of the connection.
std::optional<HttpResponse> framing_problem(const httplib::Request& req) {
  const std::size_t lengths = req.get_header_value_count("Content-Length");
  const std::string length = req.get_header_value("Content-Length");
  bool well_formed = lengths == 0 || (!length.empty() && length.size() <= 18 &&
                                      std::all_of(length.begin(), length.end(),
                                                  [](char c) { return c >= '0' && c <= '9'; }));
  for (std::size_t i = 1; i < lengths; ++i) {
    well_formed = well_formed && req.get_header_value("Content-Length", i) == length;
  }
  if (!well_formed) {
    return problem_response(400, "The Content-Length header is not one non-negative integer.");
  }
  const bool chunked = req.has_header("Transfer-Encoding");
  if (chunked && (lengths > 0 || req.get_header_value_count("Transfer-Encoding") > 1 ||
                  !equals_ignoring_case(req.get_header_value("Transfer-Encoding"), "chunked"))) {
    return problem_response(
        400, "Transfer-Encoding must be 'chunked' alone, without a Content-Length header.");
  }
  const bool carries_body = chunked || (lengths > 0 && std::stoull(length) > 0);
  if (carries_body && !is_body_method(req.method)) {
    return problem_response(400, "A " + req.method + " request carries no body.");
  }
  if (carries_body && req.is_multipart_form_data()) {
    return problem_response(415, "multipart/form-data bodies are not accepted.");
  }
  return std::nullopt;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

bool ServerOptions::is_valid(std::string* error) const {
  const auto fail = [&](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (host.empty()) return fail("host is empty");
  if (port < 0 || port > 65535) return fail("port must be in 0..65535");
  if (threads < 1) return fail("threads must be at least 1");
  if (max_body_bytes < 1) return fail("max_body_bytes must be at least 1");
  if (read_timeout_s < 1 || write_timeout_s < 1) return fail("timeouts must be at least 1 s");
  if (keep_alive_max_count < 1) return fail("keep_alive_max_count must be at least 1");
  if (keep_alive_timeout_s < 1) return fail("keep_alive_timeout_s must be at least 1 s");
  if (request_deadline_s < 1) return fail("request_deadline_s must be at least 1 s");
  if (max_connections < 1 || max_connections_per_client < 1) {
    return fail("max_connections and max_connections_per_client must be at least 1");
  }
  if (tls_certificate_file.empty() != tls_key_file.empty()) {
    return fail("TLS needs both a certificate file and a key file");
  }
  for (const std::string& origin : cors_origins) {
    if (!CorsPolicy::is_valid_origin(origin, error)) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------

struct HttpServer::RouteTable {
  struct Route {
    std::string method;
    std::string pattern;
    std::vector<std::string> segments;
    std::size_t literal_segments;
    HttpHandler handler;
  };
  struct Resolution {
    const Route* route = nullptr;      // the route answering the method, if any
    std::string pattern;               // the best pattern the path matches, "" if none
    std::vector<std::string> allowed;  // the methods the path answers, in kMethods order
  };

  std::vector<Route> routes;

  static bool matches(const Route& route, const std::vector<std::string>& segments,
                      std::map<std::string, std::string>* params) {
    if (route.segments.size() != segments.size()) return false;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const std::string& expected = route.segments[i];
      if (is_parameter(expected) ? segments[i].empty() : expected != segments[i]) return false;
    }
    if (params != nullptr) {
      params->clear();
      for (std::size_t i = 0; i < segments.size(); ++i) {
        if (is_parameter(route.segments[i])) {
          (*params)[route.segments[i].substr(1, route.segments[i].size() - 2)] = segments[i];
        }
      }
    }
    return true;
  }

  // The route for `method` and `path` (GET routes answer HEAD); the most literal one wins.
  Resolution resolve(std::string_view method, std::string_view path,
                     std::map<std::string, std::string>* params) const {
    const std::vector<std::string> segments = split_segments(path);
    Resolution resolution;
    const Route* best_for_path = nullptr;
    bool allows[std::size(kMethods)] = {};
    for (const Route& route : routes) {
      if (!matches(route, segments, nullptr)) continue;
      for (std::size_t m = 0; m < std::size(kMethods); ++m) {
        allows[m] = allows[m] || kMethods[m] == route.method ||
                    (kMethods[m] == "HEAD" && route.method == "GET") || kMethods[m] == "OPTIONS";
      }
      if (best_for_path == nullptr || route.literal_segments > best_for_path->literal_segments) {
        best_for_path = &route;
      }
      const bool answers = route.method == method || (method == "HEAD" && route.method == "GET");
      if (answers && (resolution.route == nullptr ||
                      route.literal_segments > resolution.route->literal_segments)) {
        resolution.route = &route;
      }
    }
    for (std::size_t m = 0; m < std::size(kMethods); ++m) {
      if (allows[m]) resolution.allowed.emplace_back(kMethods[m]);
    }
    const Route* named = resolution.route != nullptr ? resolution.route : best_for_path;
    if (named != nullptr) resolution.pattern = named->pattern;
    if (resolution.route != nullptr && params != nullptr) {
      matches(*resolution.route, segments, params);
    }
    return resolution;
  }
};

// ---------------------------------------------------------------------------------------------

class HttpServer::Listener {
 public:
  Listener(const ServerOptions& options, const HttpServer& owner, Metrics& metrics,
           std::shared_ptr<const TlsContext> tls)
      : options_(options),
        owner_(owner),
        metrics_(metrics),
        access_log_(options.access_log),
        server_(
            connection_limits(options),
            [this](int status, std::string_view detail, std::string_view method) {
              return early_answer(status, detail, method);
            },
            std::move(tls)) {
    configure();
  }

  int start() {
    port_ = options_.port == 0
                ? server_.bind_to_any_port(options_.host)
                : (server_.bind_to_port(options_.host, options_.port) ? options_.port : -1);
    if (port_ < 0) {
      port_ = 0;
      throw std::runtime_error("cannot listen on " + options_.host + ":" +
                               std::to_string(options_.port));
    }
    // The library listens with a backlog of 5, so that bursts of connections see refused or
    // retried SYNs; listening again on the bound socket widens the backlog.
    ::listen(listening_socket_, SOMAXCONN);
    thread_ = std::thread([this] {
      server_.listen_after_bind();
      finished_ = true;
    });
    // The library ignores stop() until its listener reports running, so wait for that here.
    wait_until_running();
    return port_;
  }

  void wait_until_running() const {
    while (!server_.is_running() && !finished_) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }

  // The library closes the listening socket, its pool finishes the queued and in-flight
  // connections, and the listener thread returns.
  void stop() {
    if (!thread_.joinable()) return;
    server_.close_waiting_connections();
    server_.stop();
    thread_.join();
  }

  bool is_running() const { return server_.is_running(); }
  int port() const { return port_; }

 private:
  using Outcome = httplib::Server::HandlerResponse;

  static ConnectionLimits connection_limits(const ServerOptions& options) {
    ConnectionLimits limits;
    limits.threads = options.threads;
    limits.max_connections = options.max_connections;
    limits.max_connections_per_client = options.max_connections_per_client;
    limits.request_deadline = std::chrono::seconds(options.request_deadline_s);
    limits.first_request_timeout = std::chrono::seconds(options.read_timeout_s);
    limits.idle_timeout = std::chrono::seconds(options.keep_alive_timeout_s);
    limits.read_timeout = std::chrono::seconds(options.read_timeout_s);
    limits.write_timeout = std::chrono::seconds(options.write_timeout_s);
    limits.keep_alive_max_count = options.keep_alive_max_count;
    return limits;
  }

  // A response sent before the library parsed the request (431, 501, 408, 503 for too many
  // connections), logged and counted like the others; the connection closes after it.
  std::string early_answer(int status, std::string_view detail, std::string_view method) {
    const std::string request_id = new_request_id();
    const HttpResponse problem = problem_response(status, detail);
    std::string text = "HTTP/1.1 " + std::to_string(status) + " " +
                       std::string(reason_phrase(status)) +
                       "\r\nContent-Type: " + problem.content_type +
                       "\r\nContent-Length: " + std::to_string(problem.body.size()) + "\r\n" +
                       std::string(kRequestIdHeader) + ": " + request_id + "\r\n";
    if (status == 503) text += "Retry-After: 1\r\n";
    text += "Connection: close\r\n\r\n" + problem.body;
    metrics_.observe_request(kUnmatchedRoute, method, status, 0.0);
    AccessRecord record;
    record.time = std::chrono::system_clock::now();
    record.request_id = request_id;
    record.method = method.empty() ? "UNKNOWN" : std::string(method);
    record.route = kUnmatchedRoute;
    record.status = status;
    record.bytes = problem.body.size();
    access_log_.write(record);
    return text;
  }

  void configure() {
    server_.set_payload_max_length(options_.max_body_bytes);
    // Only for the Keep-Alive response header; http_connections.cpp enforces both.
    server_.set_keep_alive_max_count(options_.keep_alive_max_count);
    server_.set_keep_alive_timeout(options_.keep_alive_timeout_s);
    // SO_REUSEADDR only: the library's default SO_REUSEPORT would let a second service bind the
    // same port and share its connections (and, on one database, re-queue its running jobs).
    server_.set_socket_options([this](socket_t sock) {
      int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
      listening_socket_ = sock;
    });

    server_.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      begin_exchange(req, res);
      if (std::optional<HttpResponse> problem = rejection(req)) {
        reject_and_close(*problem, req, res);
        return Outcome::Handled;
      }
      return Outcome::Unhandled;
    });
    const httplib::Server::Handler dispatch = [this](const httplib::Request& req,
                                                     httplib::Response& res) {
      copy_response(owner_.handle(to_http_request(req)), res);
    };
    const httplib::Server::HandlerWithContentReader dispatch_with_body =
        [this](const httplib::Request& req, httplib::Response& res,
               const httplib::ContentReader& content_reader) {
          HttpRequest request = to_http_request(req);
          if (read_body(req, content_reader, res, request.body)) {
            copy_response(owner_.handle(std::move(request)), res);
          }
        };
    server_.Get(".*", dispatch);
    server_.Options(".*", dispatch);
    server_.Delete(".*", dispatch);
    server_.Post(".*", dispatch_with_body);
    server_.Put(".*", dispatch_with_body);
    server_.Patch(".*", dispatch_with_body);
    server_.set_error_handler(httplib::Server::HandlerWithResponse(
        [this](const httplib::Request& req, httplib::Response& res) {
          return fill_error_body(req, res);
        }));
    server_.set_exception_handler(
        [this](const httplib::Request& req, httplib::Response& res, std::exception_ptr error) {
          answer_failure(req, res, error);
        });
    server_.set_logger([this](const httplib::Request& req, const httplib::Response& res) {
      finish_exchange(req, res);
    });
  }

  // Starts the clock, names the route and answers with the client's request id or a new one.
  void begin_exchange(const httplib::Request& req, httplib::Response& res) {
    exchange.active = true;
    exchange.start = Clock::now();
    exchange.arrived = std::chrono::system_clock::now();
    const std::string incoming = req.get_header_value(std::string(kRequestIdHeader).c_str());
    exchange.request_id = is_sane_request_id(incoming) ? incoming : new_request_id();
    const std::string pattern = owner_.routes_->resolve(req.method, req.path, nullptr).pattern;
    exchange.route = pattern.empty() ? std::string(kUnmatchedRoute) : pattern;
    res.set_header(std::string(kRequestIdHeader), exchange.request_id);
  }

  // A request turned away before its body is read: bad framing, or a method no route can have.
  std::optional<HttpResponse> rejection(const httplib::Request& req) const {
    if (std::optional<HttpResponse> problem = framing_problem(req)) return problem;
    if (req.method != "HEAD" && !is_routable_method(req.method)) {
      return owner_.handle(to_http_request(req));  // 405 with Allow, or 404
    }
    return std::nullopt;
  }

  // Reads the body into `body`, counting its bytes (also of chunked and decompressed bodies,
  // which the library does not limit), or answers in `res` and returns false. A request with
  // neither Content-Length nor Transfer-Encoding has no body (RFC 9112 section 6.3).
  bool read_body(const httplib::Request& req, const httplib::ContentReader& content_reader,
                 httplib::Response& res, std::string& body) const {
    if (!req.has_header("Content-Length") && !req.has_header("Transfer-Encoding")) return true;
    bool too_large = false;
    const bool complete = content_reader([&](const char* data, std::size_t length) {
      too_large = body.size() + length > options_.max_body_bytes;
      if (!too_large) body.append(data, length);
      return !too_large;
    });
    if (complete) return true;
    const HttpResponse problem =
        too_large || res.status == 413 ? problem_response(413, body_limit_detail())
        : current_request_deadline_passed()
            ? problem_response(408, "The request body did not arrive within " +
                                        std::to_string(options_.request_deadline_s) +
                                        " s of the request's first byte.")
            : problem_response(res.status >= 400 ? res.status : 400,
                               "The request body could not be read.");
    if (!too_large && res.status == 413) {
      copy_response(problem, res);  // the library skipped the declared body: the stream is intact
    } else {
      reject_and_close(problem, req, res);  // the rest of the body is unread
    }
    return false;
  }

  std::string body_limit_detail() const {
    return "The request body exceeds the limit of " + std::to_string(options_.max_body_bytes) +
           " bytes.";
  }

  // The library calls this for every status >= 400, also for responses a handler wrote: only
  // an empty body is replaced, by the problem document of the status.
  Outcome fill_error_body(const httplib::Request& req, httplib::Response& res) {
    const bool unparsed = !exchange.active;  // the request line or headers were rejected
    if (unparsed) begin_exchange(req, res);
    if (!res.body.empty() || res.content_provider_) return Outcome::Unhandled;
    std::string detail(reason_phrase(res.status));
    if (res.status == 413) {
      detail = body_limit_detail();
    } else if (res.status == 400) {
      detail = "The request is not well-formed HTTP/1.1.";
    }
    const HttpResponse problem = problem_response(res.status, detail);
    if (unparsed) {
      reject_and_close(problem, req, res);  // what follows on the connection is not a request
    } else {
      res.set_content(problem.body, problem.content_type);
    }
    return Outcome::Handled;
  }

  // A handler threw: the client gets a generic 500 problem, the error log gets the message.
  void answer_failure(const httplib::Request& req, httplib::Response& res,
                      const std::exception_ptr& error) {
    log_failure(req, describe(error));
    res.headers.clear();
    res.body.clear();
    res.set_header(std::string(kRequestIdHeader), exchange.request_id);
    copy_response(problem_response(500,
                                   "The request could not be answered; the failure is logged "
                                   "under request id " +
                                       exchange.request_id + "."),
                  res);
  }

  void log_failure(const httplib::Request& req, const std::string& message) {
    if (options_.error_log == nullptr) return;
    const nlohmann::json line = {{"time", rfc3339_utc(std::chrono::system_clock::now())},
                                 {"level", "error"},
                                 {"request_id", exchange.request_id},
                                 {"method", req.method},
                                 {"path", req.path},
                                 {"message", "unhandled exception: " + message}};
    const std::string text =
        line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    std::lock_guard lock(error_log_mutex_);
    options_.error_log->write(text.data(), static_cast<std::streamsize>(text.size()));
    options_.error_log->flush();
  }

  // Called by the library once the response is written: metrics and the access log line.
  void finish_exchange(const httplib::Request& req, const httplib::Response& res) {
    const Clock::time_point end = Clock::now();
    if (!exchange.active) {
      exchange.start = end;
      exchange.arrived = std::chrono::system_clock::now();
      exchange.route = kUnmatchedRoute;
    }
    const double seconds = std::chrono::duration<double>(end - exchange.start).count();
    const std::string method = req.method.empty() ? "UNKNOWN" : req.method;
    metrics_.observe_request(exchange.route, method, res.status, seconds);
    AccessRecord record;
    record.time = exchange.arrived;
    record.request_id = exchange.request_id;
    record.method = method;
    record.path = req.path;
    record.route = exchange.route;
    record.status = res.status;
    record.duration_ms = seconds * 1e3;
    record.bytes = req.method == "HEAD" ? 0 : std::max(res.body.size(), res.content_length_);
    record.caller = exchange.caller;
    access_log_.write(record);
    exchange = Exchange{};
  }

  const ServerOptions& options_;
  const HttpServer& owner_;
  Metrics& metrics_;
  AccessLog access_log_;
  std::mutex error_log_mutex_;
  ConnectionServer server_;
  std::thread thread_;
  std::atomic<bool> finished_{false};
  socket_t listening_socket_ = INVALID_SOCKET;
  int port_ = 0;
};

// ---------------------------------------------------------------------------------------------

HttpServer::HttpServer(ServerOptions options)
    : options_(std::move(options)),
      cors_(options_.cors_origins),
      routes_(std::make_unique<RouteTable>()) {
  std::string error;
  if (!options_.is_valid(&error)) throw std::invalid_argument("server options: " + error);
  if (!options_.tls_certificate_file.empty()) {
    tls_ = std::make_shared<const TlsContext>(options_.tls_certificate_file, options_.tls_key_file);
  }
}

HttpServer::~HttpServer() { stop(); }

void HttpServer::add_route(const std::string& method, const std::string& pattern,
                           HttpHandler handler) {
  if (listener_ != nullptr) throw std::logic_error("routes must be added before start()");
  if (!is_routable_method(method)) throw std::invalid_argument("cannot route method " + method);
  std::vector<std::string> segments = split_segments(pattern);
  if (segments.empty())
    throw std::invalid_argument("route pattern must start with '/': " + pattern);
  std::size_t literal_segments = 0;
  for (const std::string& segment : segments) {
    const bool has_brace = segment.find_first_of("{}") != std::string::npos;
    if (is_parameter(segment) ? segment.find_first_of("{}", 1) != segment.size() - 1 : has_brace) {
      throw std::invalid_argument("malformed route segment '" + segment + "' in " + pattern);
    }
    if (!is_parameter(segment)) ++literal_segments;
  }
  routes_->routes.push_back(
      {method, pattern, std::move(segments), literal_segments, std::move(handler)});
}

void HttpServer::set_gate(Gate gate) {
  if (listener_ != nullptr) throw std::logic_error("the gate must be set before start()");
  gate_ = std::move(gate);
}

HttpResponse HttpServer::handle(HttpRequest request) const {
  HttpResponse response = answer(request);
  cors_.allow_reading(request, response);
  return response;
}

HttpResponse HttpServer::answer(HttpRequest& request) const {
  const RouteTable::Resolution resolution =
      routes_->resolve(request.method, request.path, &request.path_params);
  std::string allow;
  for (const std::string& method : resolution.allowed) {
    allow += (allow.empty() ? "" : ", ") + method;
  }
  if (!resolution.allowed.empty() && cors_.is_preflight(request)) {
    return cors_.preflight(allow);
  }
  if (resolution.route != nullptr) {
    request.route = resolution.route->pattern;
    std::optional<HttpResponse> refusal = gate_ ? gate_(request) : std::nullopt;
    if (exchange.active) exchange.caller = request.caller.name;
    if (refusal) return std::move(*refusal);
    return resolution.route->handler(request);
  }
  if (resolution.allowed.empty()) {
    return problem_response(404, "There is no resource at " + request.path + ".");
  }
  HttpResponse response;
  if (request.method == "OPTIONS") {
    response.status = 204;
  } else {
    response = problem_response(
        405, request.method + " is not allowed on " + request.path + "; allowed: " + allow + ".");
  }
  response.headers.emplace("Allow", allow);
  return response;
}

int HttpServer::start() {
  if (listener_ != nullptr) throw std::logic_error("the server is already running");
  auto listener = std::make_unique<Listener>(options_, *this, metrics_, tls_);
  listener->start();
  listener_ = std::move(listener);
  return listener_->port();
}

void HttpServer::wait_until_running() const {
  if (listener_ != nullptr) listener_->wait_until_running();
}

void HttpServer::stop() {
  if (listener_ == nullptr) return;
  listener_->stop();
  listener_.reset();
}

bool HttpServer::is_running() const { return listener_ != nullptr && listener_->is_running(); }

int HttpServer::port() const { return listener_ != nullptr ? listener_->port() : 0; }

// ---------------------------------------------------------------------------------------------

std::optional<int> http_get_status(const std::string& url, std::chrono::milliseconds timeout) {
  const bool https = url.rfind("https://", 0) == 0;
  if (!https && url.rfind("http://", 0) != 0) return std::nullopt;
  const std::size_t scheme_end = url.find("://") + 3;
  const std::size_t path_start = url.find('/', scheme_end);
  const std::string path = path_start == std::string::npos ? "/" : url.substr(path_start);
  httplib::Client client(url.substr(0, path_start));
  if (!client.is_valid()) return std::nullopt;
  // A probe of liveness, typically of 127.0.0.1, which the certificate does not name.
  if (https) client.enable_server_certificate_verification(false);
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(timeout);
  const auto microseconds =
      std::chrono::duration_cast<std::chrono::microseconds>(timeout - seconds);
  client.set_connection_timeout(seconds.count(), microseconds.count());
  client.set_read_timeout(seconds.count(), microseconds.count());
  client.set_write_timeout(seconds.count(), microseconds.count());
  const httplib::Result response = client.Get(path.c_str());
  if (!response) return std::nullopt;
  return response->status;
}

}  // namespace indicial::service
