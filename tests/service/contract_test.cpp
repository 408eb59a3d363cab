// The contract: every response of the running service, for every route and status the OpenAPI
// document declares, has the declared media type and satisfies the declared schema.
#include <catch2/catch.hpp>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "app_fixture.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

// (path pattern, lower-case method, status) as the OpenAPI document keys its responses.
using Exchange = std::tuple<std::string, std::string, std::string>;

std::string media_type(const std::string& content_type) {
  return content_type.substr(0, content_type.find(';'));
}

class Contract {
 public:
  explicit Contract(const SchemaValidator& validator)
      : validator_(validator), document_(validator.document()) {}

  // Every exchange the document declares.
  std::set<Exchange> declared() const {
    std::set<Exchange> exchanges;
    for (const auto& [path, operations] : document_.at("paths").items()) {
      for (const auto& [method, operation] : operations.items()) {
        if (!operation.contains("responses")) continue;
        for (const auto& [status, unused] : operation.at("responses").items()) {
          exchanges.emplace(path, method, status);
        }
      }
    }
    return exchanges;
  }

  // Checks `result` of `method` on route `pattern` against the declared response.
  void check(const std::string& pattern, const std::string& method, const httplib::Result& result) {
    REQUIRE(result);
    const std::string status = std::to_string(result->status);
    INFO(method << " " << pattern << " -> " << status << ": " << result->body.substr(0, 300));
    const Json& responses = document_.at("paths").at(pattern).at(method).at("responses");
    REQUIRE(responses.contains(status));
    const Json& response = resolve(responses.at(status));
    covered_.emplace(pattern, method, status);
    if (!response.contains("content")) {
      CHECK(result->body.empty());
      return;
    }
    const std::string type = media_type(result->get_header_value("Content-Type"));
    REQUIRE(response.at("content").contains(type));
    const Json& schema = response.at("content").at(type).at("schema");
    if (!schema.contains("$ref")) return;  // a plain string (SVG, metrics) or any object
    const std::string ref = schema.at("$ref");
    const std::string name = ref.substr(ref.rfind('/') + 1);
    const std::vector<FieldError> errors = validator_.validate(name, Json::parse(result->body));
    std::ostringstream text;
    for (const FieldError& error : errors) text << error.pointer << ": " << error.message << "\n";
    INFO("violations of " << name << ":\n" << text.str());
    CHECK(errors.empty());
  }

  const std::set<Exchange>& covered() const { return covered_; }

 private:
  const Json& resolve(const Json& response) const {
    if (!response.contains("$ref")) return response;
    const std::string ref = response.at("$ref");
    return document_.at(Json::json_pointer(ref.substr(1)));
  }

  const SchemaValidator& validator_;
  const Json& document_;
  std::set<Exchange> covered_;
};

}  // namespace

TEST_CASE("every declared response of the service satisfies its OpenAPI schema", "[contract]") {
  RunningApp running([](AppOptions& options) {
    options.limits.max_body_bytes = 16 * 1024;
    options.limits.max_queued_jobs = 1;
  });
  Contract contract(SchemaValidator::published());
  httplib::Client client = running.client();
  std::string oversized(20 * 1024, ' ');
  oversized.front() = '[';
  oversized.back() = ']';
  const auto post = [&](const std::string& path, const std::string& body,
                        const std::string& type = "application/json") {
    return client.Post(path.c_str(), body, type.c_str());
  };
  const auto get = [&](const std::string& path, const std::string& etag = "") {
    return etag.empty() ? client.Get(path.c_str())
                        : client.Get(path.c_str(), httplib::Headers{{"If-None-Match", etag}});
  };
  // The 400, 413, 415 and 422 answers of a POST route, and its 200 for `good`.
  const auto check_document_route = [&](const std::string& path, const Json& good, int ok) {
    const httplib::Result answer = post(path, good.dump());
    REQUIRE(answer);
    CHECK(answer->status == ok);
    contract.check(path, "post", answer);
    contract.check(path, "post", post(path, "{\"cascade\": "));
    contract.check(path, "post", post(path, oversized));
    contract.check(path, "post", post(path, good.dump(), "text/plain"));
    contract.check(path, "post", post(path, "{\"cascade\": 1}"));
  };
  Json with_unknown_fit = stability_request();
  with_unknown_fit["fit_id"] = "0123456789abcdef";

  SECTION("the synchronous computations") {
    check_document_route("/v1/coefficients", coefficients_request(), 200);
    check_document_route("/v1/stability", stability_request(), 200);
    contract.check("/v1/stability", "post", post("/v1/stability", with_unknown_fit.dump()));
    check_document_route("/v1/forces", forces_request(), 200);
    Json flutter = flutter_request();
    check_document_route("/v1/flutter", flutter, 200);
    for (const auto& [path, body] : {std::pair{"/v1/flutter", flutter_request()},
                                     std::pair{"/v1/stability", stability_request()}}) {
      for (const char* accept : {"image/svg+xml", "text/html", "image/png"}) {
        contract.check(path, "post",
                       client.Post(path, httplib::Headers{{"Accept", accept}}, body.dump(),
                                   "application/json"));
      }
    }
    flutter["fit_id"] = "0123456789abcdef";
    contract.check("/v1/flutter", "post", post("/v1/flutter", flutter.dump()));
    Json forced = forced_response_request();
    check_document_route("/v1/forced-response", forced, 200);
    forced["fit_id"] = "0123456789abcdef";
    contract.check("/v1/forced-response", "post", post("/v1/forced-response", forced.dump()));
    Json forces = forces_request();
    forces["fit_id"] = "0123456789abcdef";
    contract.check("/v1/forces", "post", post("/v1/forces", forces.dump()));
  }

  SECTION("fits") {
    check_document_route("/v1/fits", fit_request(), 201);
    const httplib::Result hit = post("/v1/fits", fit_request().dump());
    contract.check("/v1/fits", "post", hit);
    const std::string id = Json::parse(hit->body)["id"];
    contract.check("/v1/fits", "get", get("/v1/fits?limit=1"));
    contract.check("/v1/fits", "get", get("/v1/fits?limit=0"));
    contract.check("/v1/fits", "get", get("/v1/fits?cursor=nope"));
    for (const char* suffix : {"", "/plot.svg"}) {
      const std::string pattern = std::string("/v1/fits/{id}") + suffix;
      const std::string path = "/v1/fits/" + id + suffix;
      const httplib::Result fresh = get(path);
      contract.check(pattern, "get", fresh);
      contract.check(pattern, "get", get(path, fresh->get_header_value("ETag")));
    }
    contract.check("/v1/fits/{id}", "get", get("/v1/fits/none"));
    contract.check("/v1/fits/{id}/plot.svg", "get", get("/v1/fits/none/plot.svg"));
    contract.check("/v1/fits/{id}/report.html", "get", get("/v1/fits/" + id + "/report.html"));
    contract.check("/v1/fits/{id}/report.html", "get", get("/v1/fits/none/report.html"));
  }

  SECTION("jobs") {
    check_document_route("/v1/jobs", job_request(), 202);
    Json job = job_request();
    job.erase("fit");
    job["fit_id"] = "0123456789abcdef";
    contract.check("/v1/jobs", "post", post("/v1/jobs", job.dump()));
    const std::string done =
        Json::parse(get("/v1/jobs?limit=1")->body)["items"][0]["id"].get<std::string>();
    wait_for_job(running.app, done, [](const Json& j) { return j["status"] == "succeeded"; });
    contract.check("/v1/jobs", "get", get("/v1/jobs"));
    contract.check("/v1/jobs", "get", get("/v1/jobs?cursor=nope"));
    contract.check("/v1/jobs", "get", get("/v1/jobs?limit=0"));
    contract.check("/v1/jobs/{id}", "get", get("/v1/jobs/" + done));
    for (const char* suffix : {"/result", "/plot.svg"}) {
      const std::string pattern = std::string("/v1/jobs/{id}") + suffix;
      const httplib::Result fresh = get("/v1/jobs/" + done + suffix);
      contract.check(pattern, "get", fresh);
      contract.check(pattern, "get",
                     get("/v1/jobs/" + done + suffix, fresh->get_header_value("ETag")));
      contract.check(pattern, "get", get(std::string("/v1/jobs/none") + suffix));
    }
    contract.check("/v1/jobs/{id}/plot.svg", "get",
                   get("/v1/jobs/" + done + "/plot.svg?forces=true"));
    contract.check("/v1/jobs/{id}/plot.svg", "get",
                   get("/v1/jobs/" + done + "/plot.svg?forces=maybe"));
    for (const char* accept : {"text/csv", "application/x-npz", "image/png"}) {
      contract.check("/v1/jobs/{id}/result", "get",
                     client.Get(("/v1/jobs/" + done + "/result").c_str(),
                                httplib::Headers{{"Accept", accept}}));
    }
    contract.check("/v1/jobs/{id}/report.html", "get", get("/v1/jobs/" + done + "/report.html"));
    contract.check("/v1/jobs/{id}/report.html", "get", get("/v1/jobs/none/report.html"));
    contract.check("/v1/jobs/{id}", "delete", client.Delete(("/v1/jobs/" + done).c_str()));
    contract.check("/v1/jobs/{id}", "delete", client.Delete("/v1/jobs/none"));
    contract.check("/v1/jobs/{id}", "get", get("/v1/jobs/none"));

    running.march->hold = true;
    const std::string running_id = Json::parse(post("/v1/jobs", job_request().dump())->body)["id"];
    wait_for_job(running.app, running_id, [](const Json& j) { return j["status"] == "running"; });
    contract.check("/v1/jobs/{id}", "get", get("/v1/jobs/" + running_id));
    contract.check("/v1/jobs/{id}/result", "get", get("/v1/jobs/" + running_id + "/result"));
    contract.check("/v1/jobs/{id}/plot.svg", "get", get("/v1/jobs/" + running_id + "/plot.svg"));
    contract.check("/v1/jobs", "post", post("/v1/jobs", job_request().dump()));  // queued
    const httplib::Result full = post("/v1/jobs", job_request().dump());
    CHECK(full->status == 429);
    contract.check("/v1/jobs", "post", full);
    contract.check("/v1/jobs/{id}", "delete", client.Delete(("/v1/jobs/" + running_id).c_str()));
  }

  SECTION("sweeps") {
    check_document_route("/v1/sweeps", sweep_request(), 202);
    Json unknown_fit = sweep_request();
    unknown_fit["fit_id"] = "0123456789abcdef";
    contract.check("/v1/sweeps", "post", post("/v1/sweeps", unknown_fit.dump()));
    const std::string done =
        Json::parse(get("/v1/sweeps?limit=1")->body)["items"][0]["id"].get<std::string>();
    wait_for_job(
        running.app, done, [](const Json& s) { return s["status"] == "succeeded"; }, "/v1/sweeps/");
    contract.check("/v1/sweeps", "get", get("/v1/sweeps"));
    contract.check("/v1/sweeps", "get", get("/v1/sweeps?cursor=nope"));
    contract.check("/v1/sweeps", "get", get("/v1/sweeps?limit=0"));
    contract.check("/v1/sweeps/{id}", "get", get("/v1/sweeps/" + done));
    contract.check("/v1/sweeps/{id}", "get", get("/v1/sweeps/none"));
    const httplib::Result result = get("/v1/sweeps/" + done + "/result");
    contract.check("/v1/sweeps/{id}/result", "get", result);
    contract.check("/v1/sweeps/{id}/result", "get",
                   get("/v1/sweeps/" + done + "/result", result->get_header_value("ETag")));
    contract.check("/v1/sweeps/{id}/result", "get", get("/v1/sweeps/none/result"));
    contract.check("/v1/sweeps/{id}", "delete", client.Delete(("/v1/sweeps/" + done).c_str()));
    contract.check("/v1/sweeps/{id}", "delete", client.Delete("/v1/sweeps/none"));

    // A march holds the one worker: a sweep waits in the queue, which is then full.
    running.march->hold = true;
    const std::string march = Json::parse(post("/v1/jobs", job_request().dump())->body)["id"];
    wait_for_job(running.app, march, [](const Json& j) { return j["status"] == "running"; });
    const std::string queued = Json::parse(post("/v1/sweeps", sweep_request().dump())->body)["id"];
    contract.check("/v1/sweeps/{id}", "get", get("/v1/sweeps/" + queued));
    contract.check("/v1/sweeps/{id}/result", "get", get("/v1/sweeps/" + queued + "/result"));
    const httplib::Result full = post("/v1/sweeps", sweep_request().dump());
    CHECK(full->status == 429);
    contract.check("/v1/sweeps", "post", full);
    contract.check("/v1/sweeps/{id}", "delete", client.Delete(("/v1/sweeps/" + queued).c_str()));
    client.Delete(("/v1/jobs/" + march).c_str());
  }

  SECTION("operations") {
    contract.check("/v1/health", "get", get("/v1/health"));
    contract.check("/v1/limits", "get", get("/v1/limits"));
    contract.check("/v1/openapi.json", "get", get("/v1/openapi.json"));
    contract.check("/metrics", "get", get("/metrics"));
    contract.check("/", "get", get("/"));
  }

  SECTION("access with API tokens") {
    RunningApp guarded([](AppOptions& options) {
      options.tokens = TokenTable::parse(sha256_hex("alice") + " alice submit\n" +
                                         sha256_hex("reader") + " reader read\n");
      options.metrics_need_admin = true;
      options.max_computations_per_token = 1;
    });
    httplib::Client guarded_client = guarded.client();
    const auto as = [&](const std::string& token) {
      return token.empty() ? httplib::Headers{}
                           : httplib::Headers{{"Authorization", "Bearer " + token}};
    };
    const auto send = [&](const std::string& method, const std::string& pattern,
                          const std::string& token, const std::string& body = "{}") {
      std::string path = pattern;
      if (const std::size_t id = path.find("{id}"); id != std::string::npos) {
        path.replace(id, 4, "0123456789abcdef");
      }
      if (method == "post")
        return guarded_client.Post(path.c_str(), as(token), body, "application/json");
      if (method == "delete") return guarded_client.Delete(path.c_str(), as(token));
      return guarded_client.Get(path.c_str(), as(token));
    };
    for (const auto& [pattern, operations] :
         SchemaValidator::published().document()["paths"].items()) {
      for (const auto& [method, operation] : operations.items()) {
        if (pattern == "/v1/health" || !operation.contains("responses")) continue;
        contract.check(pattern, method, send(method, pattern, ""));  // 401
        if (method != "get") contract.check(pattern, method, send(method, pattern, "reader"));
      }
    }
    contract.check("/metrics", "get", send("get", "/metrics", "alice"));  // 403: not an admin
    // Alice's one computation holds her share: her next ones are 429 while others could run.
    guarded.march->hold_computations = true;
    int held_status = 0;
    std::thread held([&] {
      httplib::Client other = guarded.client();
      const auto result = other.Post("/v1/coefficients", as("alice"), coefficients_request().dump(),
                                     "application/json");
      held_status = result ? result->status : -1;
    });
    while (guarded.march->computations_started == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    for (const auto& [pattern, body] :
         {std::pair{"/v1/coefficients", coefficients_request()},
          std::pair{"/v1/fits", fit_request()}, std::pair{"/v1/stability", stability_request()},
          std::pair{"/v1/flutter", flutter_request()},
          std::pair{"/v1/forced-response", forced_response_request()},
          std::pair{"/v1/forces", forces_request()}}) {
      const httplib::Result refused = send("post", pattern, "alice", body.dump());
      REQUIRE(refused);
      CHECK(refused->status == 429);
      contract.check(pattern, "post", refused);
    }
    guarded.march->hold_computations = false;
    held.join();
    CHECK(held_status == 200);
  }

  // Together, the sections answer every status the document declares.
  static std::set<Exchange> covered;
  covered.insert(contract.covered().begin(), contract.covered().end());
  static int sections = 0;
  if (++sections == 6) {
    std::set<Exchange> missing;
    for (const Exchange& exchange : contract.declared()) {
      if (covered.count(exchange) == 0) missing.insert(exchange);
    }
    std::ostringstream text;
    for (const auto& [path, method, status] : missing) {
      text << method << " " << path << " " << status << "\n";
    }
    INFO("declared but never answered:\n" << text.str());
    CHECK(missing.empty());
  }
}
