#include "http_connections.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>

namespace indicial::service {
namespace {

using Clock = std::chrono::steady_clock;

// Waits up to `timeout` for `events` on `sock`; true if one of them (or an error) occurred.
bool wait_for(socket_t sock, short events, std::chrono::milliseconds timeout) {
  pollfd entry{sock, events, 0};
  int ready = 0;
  do {
    ready = ::poll(&entry, 1, static_cast<int>(std::max<std::int64_t>(timeout.count(), 0)));
  } while (ready < 0 && errno == EINTR);
  return ready > 0;
}

std::chrono::milliseconds until(Clock::time_point moment) {
  return std::chrono::ceil<std::chrono::milliseconds>(moment - Clock::now());
}

// The numeric address and port of the peer (or of this end) of `sock`.
void address_of(socket_t sock, bool peer, std::string& ip, int& port) {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  const int got = peer ? ::getpeername(sock, reinterpret_cast<sockaddr*>(&address), &length)
                       : ::getsockname(sock, reinterpret_cast<sockaddr*>(&address), &length);
  char text[INET6_ADDRSTRLEN] = "";
  port = 0;
  if (got == 0 && address.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(address);
    ::inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
    port = ntohs(v4.sin_port);
  } else if (got == 0 && address.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(address);
    ::inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
    port = ntohs(v6.sin6_port);
  }
  ip = text;
}

}  // namespace

// One client connection and the bytes received on it that no request has consumed yet.
struct ConnectionServer::Connection {
  enum class Received { kData, kNothing, kClosed };

  Connection(socket_t socket, ConnectionGate* counted_by) : sock(socket), gate(counted_by) {
    address_of(sock, true, client, client_port);
  }
  ~Connection() {
    tls.reset();  // its close_notify goes out before the socket closes
    ::shutdown(sock, SHUT_WR);
    ::close(sock);
    if (gate != nullptr) gate->release(client);
  }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  std::string_view unread() const { return std::string_view(received).substr(consumed); }

  // Reads what the connection holds now into `data`, without waiting: the bytes read (> 0),
  // or 0 with `wait` saying what to wait for (kFailed: closed).
  std::size_t read_now(char* data, std::size_t size, TlsSession::Wait& wait) {
    if (tls) return tls->read(data, size, wait);
    const ssize_t n = ::recv(sock, data, size, MSG_DONTWAIT);
    const bool later = n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR);
    wait = n > 0 ? TlsSession::Wait::kNone
                 : (later ? TlsSession::Wait::kReadable : TlsSession::Wait::kFailed);
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }

  // Writes what the socket takes now: the bytes written, or 0 with `wait` saying why none.
  std::size_t write_now(const char* data, std::size_t size, TlsSession::Wait& wait) {
    if (tls) return tls->write(data, size, wait);
    const ssize_t n = ::send(sock, data, size, MSG_NOSIGNAL | MSG_DONTWAIT);
    const bool later = n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR);
    wait = n > 0 ? TlsSession::Wait::kNone
                 : (later ? TlsSession::Wait::kWritable : TlsSession::Wait::kFailed);
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }

  // True if bytes were received that neither `received` nor the socket shows: TLS records
  // decrypted but not yet read.
  bool has_pending() const { return tls && tls->has_pending(); }

  // Appends what the connection holds now, without waiting.
  Received receive_available() {
    char buffer[16384];
    bool appended = false;
    TlsSession::Wait wait = TlsSession::Wait::kNone;
    do {
      const std::size_t n = read_now(buffer, sizeof buffer, wait);
      if (n == 0) break;
      if (unread().empty()) {
        received.clear();
        consumed = 0;
        request_started = Clock::now();
      }
      received.append(buffer, n);
      appended = true;
    } while (has_pending());  // the poller sees only the socket: leave nothing decrypted
    if (appended) return Received::kData;
    return wait == TlsSession::Wait::kFailed ? Received::kClosed : Received::kNothing;
  }

  // When the connection stops waiting for its next request: the request deadline once a byte
  // of it has come, else the idle timeout (the first-request timeout for a new connection).
  Clock::time_point wait_deadline(const ConnectionLimits& limits) const {
    if (request_started) return *request_started + limits.request_deadline;
    return waiting_since + (served == 0 ? limits.first_request_timeout : limits.idle_timeout);
  }

  const socket_t sock;
  ConnectionGate* const gate;       // releases the connection when it closes; null if not admitted
  std::unique_ptr<TlsSession> tls;  // null for plain HTTP
  std::string client;
  int client_port = 0;
  std::string received;
  std::size_t consumed = 0;  // bytes of `received` that requests have read
  std::size_t served = 0;    // requests answered
  Clock::time_point waiting_since = Clock::now();
  std::optional<Clock::time_point> request_started;  // the first byte of the current request
  bool deadline_passed = false;  // a read of the current request met its deadline
};

namespace {

thread_local ConnectionServer::Connection* current_connection = nullptr;

// The library's view of a connection: reads come first from the bytes already received, then
// from the socket, each within the read timeout and all before the request's deadline.
class ConnectionStream final : public httplib::Stream {
 public:
  ConnectionStream(ConnectionServer::Connection& connection, Clock::time_point deadline,
                   const ConnectionLimits& limits)
      : connection_(connection), deadline_(deadline), limits_(limits) {}

  bool is_readable() const override {
    return !connection_.unread().empty() || connection_.has_pending() ||
           wait_for(connection_.sock, POLLIN, read_wait());
  }
  bool is_writable() const override {
    return wait_for(connection_.sock, POLLOUT, limits_.write_timeout);
  }

  ssize_t read(char* ptr, size_t size) override {
    const std::string_view unread = connection_.unread();
    if (!unread.empty()) {
      const std::size_t n = std::min(size, unread.size());
      std::memcpy(ptr, unread.data(), n);
      connection_.consumed += n;
      return static_cast<ssize_t>(n);
    }
    while (true) {
      TlsSession::Wait wait = TlsSession::Wait::kNone;
      const std::size_t n = connection_.read_now(ptr, size, wait);
      if (n > 0) return static_cast<ssize_t>(n);
      if (wait == TlsSession::Wait::kFailed) return 0;  // closed: the library stops reading
      const std::chrono::milliseconds left = read_wait();
      if (left.count() <= 0 || !wait_for(connection_.sock, events(wait), left)) {
        connection_.deadline_passed = Clock::now() >= deadline_;
        return -1;
      }
    }
  }

  ssize_t write(const char* ptr, size_t size) override {
    while (true) {
      TlsSession::Wait wait = TlsSession::Wait::kNone;
      const std::size_t n = connection_.write_now(ptr, size, wait);
      if (n > 0) return static_cast<ssize_t>(n);
      if (wait == TlsSession::Wait::kFailed ||
          !wait_for(connection_.sock, events(wait), limits_.write_timeout)) {
        return -1;
      }
    }
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = connection_.client;
    port = connection_.client_port;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    address_of(connection_.sock, false, ip, port);
  }
  socket_t socket() const override { return connection_.sock; }

 private:
  std::chrono::milliseconds read_wait() const {
    return std::min<std::chrono::milliseconds>(limits_.read_timeout, until(deadline_));
  }
  // The poll events a read or write that could not proceed waits for (TLS may read to write).
  static short events(TlsSession::Wait wait) {
    return wait == TlsSession::Wait::kWritable ? POLLOUT : POLLIN;
  }

  ConnectionServer::Connection& connection_;
  const Clock::time_point deadline_;
  const ConnectionLimits& limits_;
};

}  // namespace

// The library's worker pool, whose shutdown (when the listen loop ends, before the library
// deletes the pool) first stops the poller: no connection is handed to a pool that is gone.
class ConnectionServer::WorkerPool : public httplib::TaskQueue {
 public:
  WorkerPool(ConnectionServer& server, std::size_t threads) : server_(server), workers_(threads) {}
  ~WorkerPool() override { server_.pool_ = nullptr; }

  void enqueue(std::function<void()> task) override { workers_.enqueue(std::move(task)); }
  void shutdown() override {
    server_.close_waiting_connections();
    workers_.shutdown();
  }

 private:
  ConnectionServer& server_;
  httplib::ThreadPool workers_;
};

bool current_request_deadline_passed() {
  return current_connection != nullptr && current_connection->deadline_passed;
}

bool current_client_disconnected() {
  if (current_connection == nullptr) return false;
  pollfd entry{current_connection->sock, POLLRDHUP, 0};
  return ::poll(&entry, 1, 0) > 0 && (entry.revents & (POLLRDHUP | POLLHUP | POLLERR)) != 0;
}

ConnectionServer::ConnectionServer(ConnectionLimits limits, EarlyAnswer answer,
                                   std::shared_ptr<const TlsContext> tls)
    : limits_(limits),
      answer_(std::move(answer)),
      tls_(std::move(tls)),
      gate_(limits.max_connections, limits.max_connections_per_client),
      wake_fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (wake_fd_ < 0) throw std::runtime_error("cannot create the connection poller's eventfd");
  new_task_queue = [this] {
    auto* pool = new WorkerPool(*this, limits_.threads);
    pool_ = pool;
    return pool;
  };
  poller_ = std::thread([this] { poll_waiting(); });
}

ConnectionServer::~ConnectionServer() {
  close_waiting_connections();
  ::close(wake_fd_);
}

void ConnectionServer::close_waiting_connections() {
  std::lock_guard stopping(stopping_mutex_);
  {
    std::lock_guard lock(waiting_mutex_);
    if (closing_) return;
    closing_ = true;
  }
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t written = ::write(wake_fd_, &one, sizeof one);
  poller_.join();
  std::lock_guard lock(waiting_mutex_);
  waiting_.clear();
}

bool ConnectionServer::process_and_close_socket(socket_t sock) {
  const int yes = 1;
  ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  std::string client;
  int port = 0;
  address_of(sock, true, client, port);
  std::unique_ptr<TlsSession> session;
  if (tls_ != nullptr) {
    session = tls_->accept(sock, Clock::now() + limits_.first_request_timeout);
    if (session == nullptr) {
      Connection failed(sock, nullptr);  // closes the socket
      return true;
    }
  }
  if (!gate_.admit(client)) {
    Connection refused(sock, nullptr);
    refused.tls = std::move(session);
    answer_early(refused, 503,
                 "Too many open connections (at most " + std::to_string(limits_.max_connections) +
                     " in all, " + std::to_string(limits_.max_connections_per_client) +
                     " per client address); try again later.",
                 "");
    return true;
  }
  auto connection = std::make_shared<Connection>(sock, &gate_);
  connection->tls = std::move(session);
  serve(connection);
  return true;
}

void ConnectionServer::serve(const std::shared_ptr<Connection>& connection) {
  while (true) {
    const HeadScan scan = scan_head(connection->unread(), limits_.head);
    if (scan.state == HeadState::kIncomplete) {
      const Connection::Received received = connection->receive_available();
      if (received == Connection::Received::kClosed) return;
      if (received == Connection::Received::kData) continue;
      wait_for_head(connection);
      return;
    }
    const std::string method(request_method(connection->unread()));
    if (scan.state == HeadState::kTooLarge) {
      answer_early(*connection, 431,
                   "The request head exceeds " + std::to_string(limits_.head.max_head_bytes) +
                       " bytes, or one of its lines " +
                       std::to_string(limits_.head.max_line_bytes) + " bytes.",
                   is_parsed_method(method) ? method : "");
      return;
    }
    if (!is_token(method)) {
      answer_early(*connection, 400, "The request line does not start with a method.", "");
      return;
    }
    if (!is_parsed_method(method)) {
      answer_early(*connection, 501, "This server does not implement the method.", method);
      return;
    }
    connection->received.erase(0, connection->consumed);
    connection->consumed = 0;
    remove_range_fields(connection->received, scan.length);
    if (!connection->request_started) connection->request_started = Clock::now();
    bool closing = false;
    {
      std::lock_guard lock(waiting_mutex_);
      closing = closing_;
    }
    const bool last = closing || connection->served + 1 >= limits_.keep_alive_max_count;
    ConnectionStream stream(*connection, *connection->request_started + limits_.request_deadline,
                            limits_);
    bool client_closes = false;
    current_connection = connection.get();
    const bool answered = process_request(stream, last, client_closes, {});
    current_connection = nullptr;
    ++connection->served;
    if (!answered || client_closes || last) return;
    connection->waiting_since = Clock::now();
    connection->request_started.reset();
    if (!connection->unread().empty()) connection->request_started = connection->waiting_since;
  }
}

void ConnectionServer::wait_for_head(std::shared_ptr<Connection> connection) {
  {
    std::lock_guard lock(waiting_mutex_);
    if (closing_) return;  // the connection closes as it is released
    waiting_.push_back(std::move(connection));
  }
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t written = ::write(wake_fd_, &one, sizeof one);
}

void ConnectionServer::poll_waiting() {
  std::vector<std::shared_ptr<Connection>> watched;
  std::vector<pollfd> entries;
  while (true) {
    {
      std::lock_guard lock(waiting_mutex_);
      if (closing_) return;
      watched = waiting_;
    }
    entries.assign(1, pollfd{wake_fd_, POLLIN, 0});
    std::chrono::milliseconds timeout{1000};
    for (const auto& connection : watched) {
      entries.push_back(pollfd{connection->sock, POLLIN, 0});
      timeout = std::min(timeout, until(connection->wait_deadline(limits_)));
    }
    const int ready = ::poll(entries.data(), entries.size(),
                             static_cast<int>(std::max<std::int64_t>(timeout.count(), 0)));
    if (ready < 0 && errno != EINTR) return;
    std::uint64_t wakes = 0;
    if (entries[0].revents != 0) {
      [[maybe_unused]] const ssize_t read = ::read(wake_fd_, &wakes, sizeof wakes);
    }
    std::vector<Connection*> done;  // leave the waiting list
    std::vector<std::shared_ptr<Connection>> complete;
    const Clock::time_point now = Clock::now();
    for (std::size_t i = 0; i < watched.size(); ++i) {
      Connection& connection = *watched[i];
      if (entries[i + 1].revents != 0) {
        const Connection::Received received = connection.receive_available();
        const bool closed = received == Connection::Received::kClosed;
        if (closed ||
            scan_head(connection.unread(), limits_.head).state != HeadState::kIncomplete) {
          done.push_back(&connection);
          if (!closed) complete.push_back(watched[i]);
        }
      } else if (now >= connection.wait_deadline(limits_)) {
        if (connection.request_started) {
          answer_early(connection, 408,
                       "The request was not received within " +
                           std::to_string(limits_.request_deadline.count()) + " s.",
                       "");
        }
        done.push_back(&connection);
      }
    }
    {
      std::lock_guard lock(waiting_mutex_);
      std::erase_if(waiting_, [&](const std::shared_ptr<Connection>& connection) {
        return std::find(done.begin(), done.end(), connection.get()) != done.end();
      });
    }
    watched.clear();
    WorkerPool* pool = pool_.load();
    for (auto& connection : complete) {
      pool->enqueue([this, connection] { serve(connection); });
    }
  }
}

void ConnectionServer::answer_early(Connection& connection, int status, std::string_view detail,
                                    std::string_view method) {
  const std::string response = answer_(status, detail, method);
  TlsSession::Wait wait = TlsSession::Wait::kNone;
  connection.write_now(response.data(), response.size(), wait);
  // Reads what the client has sent already, so that closing does not reset the connection
  // (which could discard the answer before the client reads it).
  for (int chunk = 0; chunk < 64 && connection.receive_available() == Connection::Received::kData;
       ++chunk) {
    connection.received.clear();
    connection.consumed = 0;
  }
}

}  // namespace indicial::service
