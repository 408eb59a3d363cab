// A stand-in march and a running Application on a loopback port, shared by the application,
// runner, contract and bad-input tests. The synchronous routes run the real operations; jobs
// are marched by a fake whose result satisfies the published schema, so that the tests can
// hold, fail and cancel marches at will.
#pragma once

// Eigen before httplib.h: glibc's <resolv.h>, which httplib.h includes, defines the macro _res
// that Eigen's headers use as a parameter name.
#include <Eigen/Dense>

// The HTTP library, for the tests that talk to the application over a socket.
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include "app.h"
#include "digests.h"
#include "ids.h"
#include "request_error.h"
#include "schema_validator.h"

namespace indicial::service::testing {

using Json = nlohmann::json;

// How the fake march behaves, and what it observed.
struct FakeMarch {
  std::atomic<bool> hold{false};             // report progress every millisecond until told to stop
  std::atomic<bool> fail{false};             // throw a RequestError instead of marching
  std::atomic<bool> fail_internally{false};  // throw what a database might instead of marching
  std::atomic<bool> hold_computations{false};  // synchronous computations wait until cleared
  std::atomic<int> computations_started{0};
  std::atomic<int> started{0};
  std::atomic<int> completed{0};
  std::atomic<int> stopped{0};  // marches that ended because progress said to stop
  std::atomic<int> reports{0};  // progress reports answered "go on"
};

inline Json fake_job_result(const Json& request) {
  const int blades = request.at("blades").get<int>();
  Json histories = Json::array();
  Json damping = Json::array();
  for (int b = 0; b < blades; ++b) {
    histories.push_back({{"blade", b},
                         {"h", {0.002, 0.001}},
                         {"alpha_deg", {0.0, 0.1}},
                         {"lift", {0.0, -1.0}},
                         {"moment", {0.0, 0.01}}});
    damping.push_back({{"blade", b},
                       {"tau_h", 0.05},
                       {"tau_alpha", nullptr},
                       {"tau_h_frequency_domain", 0.05},
                       {"tau_alpha_frequency_domain", nullptr},
                       {"tau_h_eigen", 0.05},
                       {"tau_alpha_eigen", nullptr}});
  }
  return {{"t", {0.0, request.at("time").at("end")}},
          {"blades", std::move(histories)},
          {"summary",
           {{"blades", std::move(damping)},
            {"frequency_domain", {{"bending", nullptr}, {"torsion", nullptr}}}}},
          {"timing", {{"march_seconds", 0.001}, {"steps", request.at("time").at("steps")}}}};
}

// The fake march: reports progress (holding while march->hold), or fails when march->fail.
inline JobFunction fake_march(std::shared_ptr<FakeMarch> march) {
  return [march](const Json& request, const JobProgress& progress) -> std::optional<Json> {
    ++march->started;
    if (march->fail) throw RequestError("/structure/mass", "the fake march refuses this rotor");
    if (march->fail_internally) throw std::runtime_error("SQLite: disk I/O error (internal)");
    for (double done = 0.0; march->hold || done == 0.0; done = std::min(done + 1e-3, 0.99)) {
      if (!progress(JobPhase::kMarching, done)) {
        ++march->stopped;
        return std::nullopt;
      }
      ++march->reports;
      if (march->hold) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ++march->completed;
    return fake_job_result(request);
  };
}

// A fresh folder under the system's temporary one, removed with the object.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::random_device random;
    path_ = std::filesystem::temp_directory_path() /
            ("indicial-app-test-" + std::to_string(random()) + std::to_string(random()));
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Quiet options for a test application on 127.0.0.1 and a free port.
inline AppOptions test_options(const std::filesystem::path& database) {
  AppOptions options;
  options.database = database.string();
  options.server.threads = 4;
  options.server.access_log = nullptr;
  options.server.error_log = nullptr;
  options.runner.workers = 1;
  options.runner.poll_interval = std::chrono::milliseconds(20);
  options.runner.log = nullptr;
  return options;
}

// An Application on fakes in a fresh folder, started, with HTTP clients connected to it.
struct RunningApp {
  explicit RunningApp(const std::function<void(AppOptions&)>& adjust = {})
      : march(std::make_shared<FakeMarch>()),
        options(holding_computations(adjusted(test_options(folder.path() / "indicial.db"), adjust),
                                     march)),
        app(options, SchemaValidator::published(), fake_march(march)),
        port(app.start()) {}

  static AppOptions adjusted(AppOptions options, const std::function<void(AppOptions&)>& adjust) {
    if (adjust) adjust(options);
    return options;
  }

  // Synchronous computations are counted, and held while march->hold_computations is set.
  static AppOptions holding_computations(AppOptions options, std::shared_ptr<FakeMarch> march) {
    options.computation_started = [march] {
      ++march->computations_started;
      while (march->hold_computations) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    };
    return options;
  }

  httplib::Client client() const {
    httplib::Client client("127.0.0.1", port);
    client.set_connection_timeout(2);
    client.set_read_timeout(5);
    return client;
  }

  TemporaryFolder folder;
  std::shared_ptr<FakeMarch> march;
  AppOptions options;
  Application app;
  int port;
};

// Answers one request through the application's routes, without a socket.
inline HttpResponse call(const Application& app, const std::string& method,
                         const std::string& target, const std::string& body = "",
                         const HttpHeaders& headers = {{"Content-Type", "application/json"}}) {
  HttpRequest request;
  request.method = method;
  const std::size_t query = target.find('?');
  request.path = target.substr(0, query);
  if (query != std::string::npos) {
    std::string_view rest = std::string_view(target).substr(query + 1);
    while (!rest.empty()) {
      const std::string_view pair = rest.substr(0, rest.find('&'));
      const std::size_t equals = pair.find('=');
      request.query_params.emplace(
          std::string(pair.substr(0, equals)),
          equals == std::string_view::npos ? std::string() : std::string(pair.substr(equals + 1)));
      rest.remove_prefix(std::min(rest.size(), pair.size() + 1));
    }
  }
  request.headers = headers;
  request.body = body;
  return app.handle(request);
}

// Polls GET {collection}{id} (a job, or a sweep under "/v1/sweeps/") through the application
// until `done` holds for its document, waiting generously (a minute) for a slow machine; returns
// the last document.
template <class Predicate>
Json wait_for_job(const Application& app, const std::string& id, Predicate done,
                  const std::string& collection = "/v1/jobs/") {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  Json job;
  do {
    job = Json::parse(call(app, "GET", collection + id).body);
    if (done(job)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  } while (std::chrono::steady_clock::now() < deadline);
  return job;
}

inline Json cascade_json() {
  return {{"stagger_deg", 30.0}, {"pitch_chord_ratio", 1.0}, {"elastic_axis", 0.0}};
}

inline Json coefficients_request() {
  return {{"cascade", cascade_json()},
          {"blades", 4},
          {"reduced_frequencies", {{"min", -1}, {"max", 1}, {"count", 3}}},
          {"options", {{"terms", 24}}}};
}

inline Json fit_request(int blades = 4) {
  return {{"cascade", cascade_json()},
          {"blades", blades},
          {"fit", {{"poles", 2}, {"tolerance", 1e-3}, {"k_max", 10}, {"samples", 101}}}};
}

inline Json flow_json() { return {{"density", 1.225}, {"velocity", 75.0}, {"chord", 0.1}}; }

inline Json structure_json() {
  return {{"mass", 0.864},
          {"inertia", 0.000462},
          {"cg_offset", 0.0},
          {"bending_stiffness", 394600.0},
          {"torsion_stiffness", 211.0}};
}

inline Json job_request() {
  return {{"cascade", cascade_json()},
          {"blades", 4},
          {"fit", {{"poles", 2}}},
          {"flow", flow_json()},
          {"structure", structure_json()},
          {"mistuning", {{{"blade", 2}, {"torsion_stiffness", 222.0}}}},
          {"initial", {{"h", {0.002, 0, 0, 0}}}},
          {"time", {{"end", 0.1}, {"steps", 400}}},
          {"aero", {{"coupling", true}, {"convolution", "recursive"}, {"history_steps", nullptr}}},
          {"output", {{"every", 1}}}};
}

inline Json stability_request() {
  return {{"cascade", cascade_json()},
          {"blades", 4},
          {"flow", flow_json()},
          {"structure", structure_json()}};
}

// A flutter sweep of the stability request's rotor (the velocity is swept, not given).
inline Json flutter_request() {
  Json request = stability_request();
  request["flow"].erase("velocity");
  request["velocity"] = {{"from", 50.0}, {"to", 150.0}, {"points", 5}};
  return request;
}

// A forced-response sweep of the stability request's rotor through its first resonance.
inline Json forced_response_request() {
  Json request = stability_request();
  request["forcing"] = {{"engine_order", 1}, {"lift_amplitude", 50.0}};
  request["frequency"] = {{"from", 80.0}, {"to", 130.0}, {"points", 11}};
  return request;
}

// A mistuning sweep of the stability request's rotor: `samples` seeded draws of 2 % frequency
// mistuning.
inline Json sweep_request(int samples = 8) {
  Json request = stability_request();
  request["distribution"] = {
      {"seed", 2026}, {"samples", samples}, {"standard_deviation", {{"frequency", 0.02}}}};
  return request;
}

inline Json forces_request() {
  return {{"cascade", cascade_json()},
          {"blades", 2},
          {"flow", flow_json()},
          {"motion",
           {{"time_step", 1e-3},
            {"h", {{0.0, 0.001, 0.0, -0.001}, {0.0, 0.0, 0.0, 0.0}}},
            {"alpha_deg", {{0, 1, 0, -1}, {0, 0, 0, 0}}}}}};
}

}  // namespace indicial::service::testing
