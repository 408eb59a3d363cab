// The HTTP server: routes of plain handlers (http_types.h) behind a hardened cpp-httplib
// listener, with request ids, limits, problem+json errors, metrics and an access log.
// http_server.cpp is the only file that knows the HTTP library.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cors.h"
#include "http_types.h"
#include "metrics.h"

namespace indicial::service {
class TlsContext;
}

namespace indicial::service {

struct ServerOptions {
  std::string host = "127.0.0.1";  // interface to listen on; "0.0.0.0" for every interface
  int port = 0;                    // TCP port; 0 picks a free one (HttpServer::start returns it)
  // Worker threads: requests answered at once. A connection is given a worker only once a
  // request head has arrived complete (http_connections.h), and gives it back between requests.
  std::size_t threads = 16;
  std::size_t max_body_bytes = 1 << 20;    // larger request bodies are answered 413
  int read_timeout_s = 10;                 // s a read of the request may stall before giving up
  int write_timeout_s = 10;                // s a write of the response may stall
  std::size_t keep_alive_max_count = 100;  // requests served on one connection before closing
  int keep_alive_timeout_s = 2;            // s a kept-alive connection waits for its next request
  // s from a request's first byte until its head and body are read; then 408 and closed.
  int request_deadline_s = 30;
  std::size_t max_connections = 512;             // open connections; more are answered 503
  std::size_t max_connections_per_client = 256;  // open connections from one client address
  // Where the JSON access log lines go (nullptr: nowhere); must outlive the server.
  std::ostream* access_log = &std::cerr;
  // Where unexpected handler failures are described (nullptr: nowhere); must outlive the server.
  std::ostream* error_log = &std::cerr;
  // Origins whose pages may read the answers (cors.h), e.g. "https://tools.example.com";
  // none: no CORS headers are sent.
  std::vector<std::string> cors_origins;
  // PEM files of the certificate (chain) and private key to serve HTTPS with; both empty:
  // plain HTTP. Read when the server is made, which throws std::runtime_error if they are
  // unusable.
  std::string tls_certificate_file;
  std::string tls_key_file;

  // True if the options can be used; otherwise says in `error` what is wrong.
  bool is_valid(std::string* error) const;
};

class HttpServer {
 public:
  // Throws std::invalid_argument if `options` are not valid.
  explicit HttpServer(ServerOptions options = {});
  ~HttpServer();  // stops the server
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Routes `method` ("GET", "POST", "PUT", "PATCH", "DELETE" or "OPTIONS") requests whose path
  // matches `pattern` to `handler`. A pattern is "/"-separated segments, each literal or a
  // `{name}` that matches one non-empty segment and is passed in HttpRequest::path_params, e.g.
  // "/v1/jobs/{id}/result". A literal segment wins over `{name}`. GET routes also answer HEAD;
  // OPTIONS is answered with the Allow header unless routed. Call before start(); throws
  // std::invalid_argument for a malformed pattern or unknown method, std::logic_error if running.
  void add_route(const std::string& method, const std::string& pattern, HttpHandler handler);

  // Decides, for every request that matched a route and before its handler runs, who made it
  // (HttpRequest::caller, named in the access log) and whether it may go on: an answer is sent
  // in the handler's place. CORS preflight requests of listed origins are answered without it.
  // Without a gate every request goes on, made by the default Caller. Call before start().
  using Gate = std::function<std::optional<HttpResponse>(HttpRequest&)>;
  void set_gate(Gate gate);

  // Answers `request` as the listener would, without a socket: routing (404 and 405 problems
  // with Allow), then the handler. Fills request.route and request.path_params on the way.
  HttpResponse handle(HttpRequest request) const;

  // Binds host:port and serves on a thread of its own; returns once the server accepts
  // connections, with the bound port. Throws std::runtime_error if the address cannot be bound,
  // std::logic_error if already running. The server can be started again after stop().
  int start();
  // Blocks until the listener started by start() accepts connections (or has ended).
  void wait_until_running() const;
  // Stops accepting, closes the connections waiting for a request, lets in-flight requests
  // finish (their responses say Connection: close), and joins every thread. No-op if not running.
  void stop();

  bool is_running() const;
  int port() const;  // the bound port, 0 when not running

  // HTTP request metrics, and the place other parts of the service register theirs.
  Metrics& metrics() { return metrics_; }

 private:
  class Listener;  // the HTTP library's server and its thread

  // handle() without the CORS headers of the answer.
  HttpResponse answer(HttpRequest& request) const;

  ServerOptions options_;
  std::shared_ptr<const TlsContext> tls_;  // null for plain HTTP
  CorsPolicy cors_;
  Gate gate_;
  Metrics metrics_;
  struct RouteTable;
  std::unique_ptr<RouteTable> routes_;
  std::unique_ptr<Listener> listener_;
};

// Sends GET `url` ("http://host:port/path", or https:// without verifying the certificate); the
// response status, or nullopt when no response came within `timeout` (refused, unreachable, not
// an http:// or https:// URL).
std::optional<int> http_get_status(const std::string& url, std::chrono::milliseconds timeout);

}  // namespace indicial::service
