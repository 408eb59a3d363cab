// A job's plot.svg is rendered once, on its first request, and served from the store after.
#include <catch2/catch.hpp>

#include "app_fixture.h"
#include "sqlite_test_tools.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

// Submits the test job and waits until it has succeeded; its id.
std::string succeeded_job(const Application& app) {
  const HttpResponse accepted = call(app, "POST", "/v1/jobs", job_request().dump());
  REQUIRE(accepted.status == 202);
  const std::string id = Json::parse(accepted.body)["id"];
  wait_for_job(app, id, [](const Json& job) { return job["status"] == "succeeded"; });
  return id;
}

}  // namespace

TEST_CASE("a job's plot is rendered on the first request only and kept with its result", "[plot]") {
  TemporaryFolder folder;
  const std::filesystem::path database = folder.path() / "plots.db";
  Application app(test_options(database), SchemaValidator::published(),
                  fake_march(std::make_shared<FakeMarch>()));
  app.start();
  const std::string id = succeeded_job(app);
  CHECK_FALSE(app.store().get_result(id)->plot);  // nothing is drawn until asked for

  const HttpResponse first = call(app, "GET", "/v1/jobs/" + id + "/plot.svg");
  REQUIRE(first.status == 200);
  CHECK(app.store().get_result(id)->plot == first.body);

  // A stored picture that no renderer would draw is what the next request gets: it is served
  // from the store, not drawn again.
  const std::string kept = "<svg xmlns=\"http://www.w3.org/2000/svg\"><!-- kept --></svg>";
  execute_sql(database.string(),
              "UPDATE results SET plot = '" + kept + "' WHERE job_id = '" + id + "'");
  const HttpResponse second = call(app, "GET", "/v1/jobs/" + id + "/plot.svg");
  REQUIRE(second.status == 200);
  CHECK(second.body == kept);
  CHECK(second.headers.find("ETag")->second == first.headers.find("ETag")->second);
}

TEST_CASE("a job's plot with forces is drawn on request and does not replace the kept one",
          "[plot]") {
  TemporaryFolder folder;
  Application app(test_options(folder.path() / "forces.db"), SchemaValidator::published(),
                  fake_march(std::make_shared<FakeMarch>()));
  app.start();
  const std::string id = succeeded_job(app);
  const std::string path = "/v1/jobs/" + id + "/plot.svg";
  const HttpResponse plain = call(app, "GET", path);
  const HttpResponse forces = call(app, "GET", path + "?forces=true");
  REQUIRE(plain.status == 200);
  REQUIRE(forces.status == 200);
  CHECK(forces.body.find(">Lift<") != std::string::npos);
  CHECK(plain.body.find(">Lift<") == std::string::npos);
  CHECK(forces.headers.find("ETag")->second != plain.headers.find("ETag")->second);
  CHECK(app.store().get_result(id)->plot == plain.body);
  CHECK(call(app, "GET", path + "?forces=false").body == plain.body);
  CHECK(call(app, "GET", path + "?forces=true", "",
             {{"If-None-Match", forces.headers.find("ETag")->second}})
            .status == 304);
  const HttpResponse refused = call(app, "GET", path + "?forces=yes");
  CHECK(refused.status == 422);
  CHECK(refused.content_type == "application/problem+json");
}
