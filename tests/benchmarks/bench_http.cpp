// Loopback throughput of the HTTP layer: N threads of keep-alive clients call a trivial route
// for a few seconds; prints requests/s and the p50/p99 latency, with and without access log.
// Usage: bench_http [client_threads=4] [seconds=2]
#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "http_server.h"

namespace {

using Clock = std::chrono::steady_clock;
using indicial::service::HttpRequest;
using indicial::service::HttpServer;
using indicial::service::json_response;
using indicial::service::ServerOptions;

struct Figures {
  double requests_per_second;
  double p50_us;
  double p99_us;
  long failures;
};

Figures hammer(bool access_log, int client_threads, double seconds) {
  std::ostream discard(nullptr);  // formats every access log line, then drops it
  ServerOptions options;
  options.threads = static_cast<std::size_t>(client_threads);
  options.access_log = access_log ? &discard : nullptr;
  HttpServer server(options);
  server.add_route("GET", "/v1/ping/{id}", [](const HttpRequest& request) {
    return json_response(200, {{"id", request.path_param("id")}});
  });
  const int port = server.start();

  std::vector<std::vector<double>> latencies(static_cast<std::size_t>(client_threads));
  std::atomic<long> failures{0};
  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  std::vector<std::thread> clients;
  for (int c = 0; c < client_threads; ++c) {
    clients.emplace_back([&, c] {
      httplib::Client client("127.0.0.1", port);
      client.set_keep_alive(true);
      client.set_tcp_nodelay(true);
      auto& mine = latencies[static_cast<std::size_t>(c)];
      const std::string path = "/v1/ping/" + std::to_string(c);
      while (Clock::now() < deadline) {
        const Clock::time_point sent = Clock::now();
        const auto result = client.Get(path);
        if (!result || result->status != 200) ++failures;
        mine.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent).count());
      }
    });
  }
  for (auto& client : clients) client.join();
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  server.stop();

  std::vector<double> all;
  for (const auto& mine : latencies) all.insert(all.end(), mine.begin(), mine.end());
  std::sort(all.begin(), all.end());
  const auto quantile = [&](double q) {
    return all.empty() ? 0.0
                       : all[static_cast<std::size_t>(q * static_cast<double>(all.size() - 1))];
  };
  return {static_cast<double>(all.size()) / elapsed, quantile(0.50), quantile(0.99), failures};
}

}  // namespace

int main(int argc, char** argv) {
  const int client_threads = argc > 1 ? std::max(1, std::atoi(argv[1])) : 4;
  const double seconds = argc > 2 ? std::max(0.1, std::atof(argv[2])) : 2.0;
  std::printf("bench_http: %d keep-alive client threads, %.1f s per run, GET /v1/ping/{id}\n",
              client_threads, seconds);
  for (bool access_log : {true, false}) {
    const Figures figures = hammer(access_log, client_threads, seconds);
    std::printf(
        "  access log %-3s  %9.0f requests/s   p50 %7.1f us   p99 %7.1f us   failures %ld\n",
        access_log ? "on" : "off", figures.requests_per_second, figures.p50_us, figures.p99_us,
        figures.failures);
  }
  return 0;
}
