// The connections of the HTTP server, managed around cpp-httplib 0.11's request parser:
//
// - A connection waits for its request head on one poller thread, not on a worker: a worker is
//   given the connection only once the whole head has arrived, so clients that trickle their
//   heads hold no worker (slowloris).
// - A request has a deadline for its head and body together, counted from its first byte;
//   past it the connection is answered 408 and closed.
// - Open connections are capped in total and per client address (503 beyond).
// - Heads over the size limits are answered 431, unknown methods 501, before the library sees
//   them; Range fields are removed, so every response is the whole representation.
// - Bytes read past one request stay with the connection, so pipelined requests are answered
//   in order.
// - With a TLS context, each connection's handshake is done on a worker before its first
//   request (within the first-request timeout), and every byte after it is encrypted.
// Only http_server.cpp uses this file.
#pragma once

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "connection_gate.h"
#include "request_head.h"
#include "tls_context.h"

namespace indicial::service {

struct ConnectionLimits {
  std::size_t threads = 16;                        // workers of the pool that answers requests
  std::size_t max_connections = 512;               // open connections in total
  std::size_t max_connections_per_client = 256;    // open connections from one address
  std::chrono::seconds request_deadline{30};       // from a request's first byte to its body's last
  std::chrono::seconds first_request_timeout{10};  // a new connection's wait for its first byte
  std::chrono::seconds idle_timeout{2};            // a kept-alive connection's wait for the next
  std::chrono::seconds read_timeout{10};           // one read of a request body
  std::chrono::seconds write_timeout{10};          // one write of a response
  std::size_t keep_alive_max_count = 100;          // requests on one connection
  HeadLimits head;
};

// The bytes of a complete HTTP/1.1 response (with Connection: close) that the server sends
// itself, before the library has parsed the request: `status`, a problem `detail`, and the
// request's method as far as known ("" when not).
using EarlyAnswer =
    std::function<std::string(int status, std::string_view detail, std::string_view method)>;

class ConnectionServer : public httplib::Server {
 public:
  // `tls`: serve HTTPS with it; nullptr: plain HTTP.
  ConnectionServer(ConnectionLimits limits, EarlyAnswer answer,
                   std::shared_ptr<const TlsContext> tls = nullptr);
  ~ConnectionServer() override;

  // Closes the connections waiting for a head and closes every later one once its request is
  // answered; call before stop(). Idempotent; a second caller returns once the poller has
  // stopped.
  void close_waiting_connections();

  std::size_t open_connections() const { return gate_.open(); }

  struct Connection;

 protected:
  bool process_and_close_socket(socket_t sock) override;

 private:
  class WorkerPool;

  // Answers the requests of `connection` whose heads have arrived, then hands it to the poller.
  void serve(const std::shared_ptr<Connection>& connection);
  void wait_for_head(std::shared_ptr<Connection> connection);
  void poll_waiting();
  void answer_early(Connection& connection, int status, std::string_view detail,
                    std::string_view method);

  const ConnectionLimits limits_;
  const EarlyAnswer answer_;
  const std::shared_ptr<const TlsContext> tls_;
  ConnectionGate gate_;
  std::atomic<WorkerPool*> pool_{nullptr};

  std::mutex stopping_mutex_;  // held while the poller stops
  std::mutex waiting_mutex_;
  std::vector<std::shared_ptr<Connection>> waiting_;
  bool closing_ = false;
  int wake_fd_ = -1;
  std::thread poller_;
};

// True if a read of the request being answered on this thread met the request deadline.
bool current_request_deadline_passed();

// True while the request being answered on this thread has a client that has closed its
// connection (a synchronous computation can stop: nobody will read its answer).
bool current_client_disconnected();

}  // namespace indicial::service
