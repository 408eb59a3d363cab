#include "serve_command.h"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "access_tokens.h"
#include "app.h"
#include "command_flags.h"
#include "database_lock.h"
#include "http_server.h"

namespace indicial::service {
namespace {

constexpr std::chrono::seconds kHealthcheckTimeout{2};

// The values of a flag given as a comma-separated list, e.g. in an environment variable.
std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    std::string item = text.substr(begin, end - begin);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) items.push_back(item);
    begin = end + 1;
  }
  return items;
}

// `text` as an integer in [minimum, maximum]; throws std::invalid_argument naming `what`.
int bounded_integer(const std::string& what, const std::string& text, int minimum, int maximum) {
  std::size_t end = 0;
  long value = 0;
  try {
    value = std::stol(text, &end);
  } catch (const std::exception&) {
    end = 0;
  }
  if (end == 0 || end != text.size() || value < minimum || value > maximum) {
    throw std::invalid_argument(what + " must be an integer from " + std::to_string(minimum) +
                                " to " + std::to_string(maximum) + ", not '" + text + "'");
  }
  return static_cast<int>(value);
}

AppOptions serve_options(const Flags& flags) {
  const auto flag = [&](const std::string& name, const std::string& fallback) {
    const auto it = flags.find(name);
    return it == flags.end() ? fallback : it->second;
  };
  AppOptions options;
  options.server.host = flag("--host", environment_or("INDICIAL_HOST", "127.0.0.1"));
  options.server.port =
      bounded_integer("--port", flag("--port", environment_or("INDICIAL_PORT", "8080")), 0, 65535);
  // A thread answers one request at a time (connections wait for their heads on the poller
  // of http_connections.cpp); heavy computations are bounded apart, by --computations.
  options.server.threads =
      static_cast<std::size_t>(bounded_integer("--threads", flag("--threads", "64"), 1, 1024));
  options.runner.workers =
      static_cast<std::size_t>(bounded_integer("--workers", flag("--workers", "2"), 1, 256));
  const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  options.max_running_computations = static_cast<std::size_t>(
      bounded_integer("--computations", flag("--computations", std::to_string(cores)), 1, 1024));
  options.max_waiting_computations = static_cast<std::size_t>(
      bounded_integer("--waiting-computations", flag("--waiting-computations", "32"), 0, 4096));
  options.database = flag("--db", environment_or("INDICIAL_DB", "var/indicial.db"));
  options.limits = Limits::from_environment();
  const std::string tokens = flag("--tokens", environment_or("INDICIAL_TOKENS_FILE", ""));
  if (!tokens.empty()) {
    try {
      options.tokens = TokenTable::read_file(tokens);
    } catch (const std::runtime_error& error) {
      throw std::invalid_argument("--tokens " + tokens + ": " + error.what());
    }
  }
  options.metrics_need_admin = flags.count("--metrics-auth") != 0;
  if (const auto share = flags.find("--queued-jobs-per-token"); share != flags.end()) {
    options.max_queued_jobs_per_token =
        bounded_integer("--queued-jobs-per-token", share->second, 1, 1000000);
  }
  if (const auto share = flags.find("--computations-per-token"); share != flags.end()) {
    options.max_computations_per_token = static_cast<std::size_t>(
        bounded_integer("--computations-per-token", share->second, 1, 1000000));
  }
  if (options.metrics_need_admin && !options.tokens) {
    throw std::invalid_argument("--metrics-auth needs --tokens (or INDICIAL_TOKENS_FILE)");
  }
  const auto [first_origin, last_origin] = flags.equal_range("--cors-origin");
  for (auto it = first_origin; it != last_origin; ++it) {
    options.server.cors_origins.push_back(it->second);
  }
  if (first_origin == last_origin) {
    options.server.cors_origins = comma_list(environment_or("INDICIAL_CORS_ORIGINS", ""));
  }
  options.server.tls_certificate_file = flag("--tls-cert", environment_or("INDICIAL_TLS_CERT", ""));
  options.server.tls_key_file = flag("--tls-key", environment_or("INDICIAL_TLS_KEY", ""));
  std::string error;
  if (!options.server.is_valid(&error)) throw std::invalid_argument(error);
  return options;
}

// Ends the process if it is still stopping `deadline` after being made: requests still running
// are dropped, and jobs still marching stay `running` in the database, where the next start
// finds and re-queues them. A clean stop destroys the deadline in time.
class ShutdownDeadline {
 public:
  explicit ShutdownDeadline(std::chrono::seconds deadline)
      : watchdog_([this, deadline] {
          std::unique_lock lock(mutex_);
          if (stopped_.wait_for(lock, deadline, [this] { return done_; })) return;
          std::cerr << "indicial: not stopped within the shutdown deadline of " << deadline.count()
                    << " s; exiting, running jobs are left for recovery at the next start"
                    << std::endl;
          std::_Exit(1);
        }) {}
  ~ShutdownDeadline() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    stopped_.notify_one();
    watchdog_.join();
  }
  ShutdownDeadline(const ShutdownDeadline&) = delete;
  ShutdownDeadline& operator=(const ShutdownDeadline&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable stopped_;
  bool done_ = false;
  std::thread watchdog_;  // last: starts once the members it uses exist
};

const char* signal_name(int signal) { return signal == SIGTERM ? "SIGTERM" : "SIGINT"; }

}  // namespace

int run_serve(const std::vector<std::string>& args) {
  // Blocked before any thread starts, so every thread inherits the mask and the signals reach
  // only the sigwait below.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  const auto flags = parse_flags("serve", args,
                                 {"--host", "--port", "--db", "--threads", "--workers",
                                  "--computations", "--waiting-computations", "--shutdown-timeout",
                                  "--tokens", "--cors-origin", "--tls-cert", "--tls-key"},
                                 {"--metrics-auth"});
  if (!flags) return 2;
  AppOptions options;
  std::chrono::seconds shutdown_deadline{0};
  try {
    options = serve_options(*flags);
    const auto timeout = flags->find("--shutdown-timeout");
    shutdown_deadline = std::chrono::seconds(bounded_integer(
        "--shutdown-timeout", timeout == flags->end() ? "30" : timeout->second, 1, 86400));
  } catch (const std::invalid_argument& error) {
    std::cerr << "indicial serve: " << error.what() << "\n";
    return 2;
  }
  try {
    const std::filesystem::path folder = std::filesystem::path(options.database).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder);
    const DatabaseLock owner(options.database);  // before recovery touches the job queue
    const SchemaValidator& schemas = SchemaValidator::published();
    Application application(options, schemas);
    const int port = application.start();
    const bool https = !options.server.tls_certificate_file.empty();
    std::cerr << "indicial: listening on " << (https ? "https://" : "http://")
              << options.server.host << ":" << port << " (database " << options.database << ", "
              << options.server.threads << " HTTP threads, " << options.runner.workers
              << " job workers)" << std::endl;
    if (options.tokens) {
      std::cerr << "indicial: requests need one of " << options.tokens->size() << " API tokens"
                << (options.metrics_need_admin ? ", /metrics an admin token" : "") << std::endl;
    }
    int received = 0;
    sigwait(&stop_signals, &received);
    std::cerr << "indicial: " << signal_name(received)
              << " received; finishing in-flight requests and stopping" << std::endl;
    const ShutdownDeadline deadline(shutdown_deadline);
    application.stop();
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "indicial serve: " << error.what() << "\n";
    return 1;
  }
}

int run_healthcheck(const std::vector<std::string>& args) {
  const auto flags = parse_flags("healthcheck", args, {"--url"});
  if (!flags) return 2;
  const std::string scheme = environment_or("INDICIAL_TLS_CERT", "").empty() ? "http" : "https";
  std::string url = flags->count("--url") != 0
                        ? flags->find("--url")->second
                        : scheme + "://127.0.0.1:" + environment_or("INDICIAL_PORT", "8080");
  while (!url.empty() && url.back() == '/') url.pop_back();
  const std::optional<int> status = http_get_status(url + "/v1/health", kHealthcheckTimeout);
  if (status == 200) return 0;
  std::cerr << "indicial healthcheck: " << url << "/v1/health "
            << (status ? "answered " + std::to_string(*status) : std::string("did not answer"))
            << "\n";
  return 1;
}

}  // namespace indicial::service
