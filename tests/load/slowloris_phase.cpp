#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <string>
#include <thread>

#include "load_phases.h"

namespace indicial::load {
namespace {

using Clock = std::chrono::steady_clock;

// How long the slow clients trickle before the probing clients start, so that the slow ones
// are the first to be given server threads.
constexpr std::chrono::seconds kHeadStart{2};

struct SlowFigures {
  std::int64_t bytes_sent = 0;
  std::int64_t answered = 0;  // the server answered the request once it was complete
  std::int64_t dropped = 0;   // the server closed the connection while the head trickled
  std::int64_t unconnected = 0;

  void merge(const SlowFigures& other) {
    bytes_sent += other.bytes_sent;
    answered += other.answered;
    dropped += other.dropped;
    unconnected += other.unconnected;
  }
};

// "http://127.0.0.1:8080" -> the IPv4 socket address; nullopt for anything else.
std::optional<sockaddr_in> loopback_address(const std::string& url) {
  const std::string scheme = "http://";
  const std::size_t colon = url.rfind(':');
  if (url.rfind(scheme, 0) != 0 || colon == std::string::npos || colon < scheme.size()) {
    return std::nullopt;
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(std::atoi(url.c_str() + colon + 1)));
  const std::string host = url.substr(scheme.size(), colon - scheme.size());
  if (inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1) return std::nullopt;
  return address;
}

// One slowloris client: sends a request head one byte per `trickle` until `until`, then the
// rest of it at once, and reads the status line of the answer.
void trickle_request_head(const sockaddr_in& address, std::chrono::milliseconds trickle,
                          Clock::time_point until, SlowFigures& figures) {
  const std::string head =
      "GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nUser-Agent: slowloris\r\n"
      "X-Padding: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\r\nConnection: close\r\n\r\n";
  const int sock = ::socket(AF_INET, SOCK_STREAM, 0);
  if (sock < 0 ||
      ::connect(sock, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    ++figures.unconnected;
    if (sock >= 0) ::close(sock);
    return;
  }
  std::size_t sent = 0;
  bool dropped = false;
  while (sent + 1 < head.size() && Clock::now() < until && !dropped) {
    dropped = ::send(sock, head.data() + sent, 1, MSG_NOSIGNAL) != 1;
    if (!dropped) ++sent;
    std::this_thread::sleep_for(trickle);
  }
  if (!dropped) {
    const ssize_t rest = ::send(sock, head.data() + sent, head.size() - sent, MSG_NOSIGNAL);
    dropped = rest != static_cast<ssize_t>(head.size() - sent);
    if (!dropped) sent = head.size();
  }
  figures.bytes_sent += static_cast<std::int64_t>(sent);
  timeval timeout{10, 0};
  ::setsockopt(sock, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  char status_line[16] = {};
  const ssize_t received = dropped ? 0 : ::recv(sock, status_line, sizeof status_line - 1, 0);
  if (received >= 12 && std::string(status_line).rfind("HTTP/1.1 ", 0) == 0) {
    ++figures.answered;
  } else {
    ++figures.dropped;
  }
  ::close(sock);
}

}  // namespace

nlohmann::json run_slowloris_phase(const PhaseOptions& options) {
  const std::optional<sockaddr_in> address = loopback_address(options.url);
  if (!address) return {{"phase", "slowloris"}, {"errors", 1}, {"error_kinds", {{"url", 1}}}};
  const Clock::time_point start = Clock::now();
  const Clock::time_point end = start + options.duration;
  SlowFigures slow;
  std::thread slow_clients([&] {
    slow = run_concurrently<SlowFigures>(options.slow_connections, [&](int, SlowFigures& figures) {
      trickle_request_head(*address, options.trickle, end, figures);
    });
  });
  std::this_thread::sleep_for(kHeadStart);
  const Clock::time_point probes_start = Clock::now();
  const Tally probes = run_concurrently<Tally>(options.connections, [&](int, Tally& tally) {
    post_coefficients_until(options, end, options.pause, tally);
  });
  const double probe_seconds = std::chrono::duration<double>(Clock::now() - probes_start).count();
  slow_clients.join();
  nlohmann::json report = probes.report("slowloris", options.connections, probe_seconds);
  report["slow_connections"] = options.slow_connections;
  report["slow_trickle_ms"] = options.trickle.count();
  report["slow_bytes_sent"] = slow.bytes_sent;
  report["slow_answered"] = slow.answered;
  report["slow_dropped_by_server"] = slow.dropped;
  report["slow_unconnected"] = slow.unconnected;
  return report;
}

}  // namespace indicial::load
