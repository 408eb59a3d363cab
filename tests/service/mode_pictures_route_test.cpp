// POST /v1/flutter and POST /v1/stability as pictures: the Accept header picks JSON, SVG or an
// HTML page, 406 for what is not offered before anything is computed; the
// picture marks the flutter point of the JSON answer and the least-damped mode of the JSON
// answer where its axes put them.
#include <catch2/catch.hpp>
#include <fstream>
#include <limits>

#include "app_fixture.h"
#include "html_page.h"
#include "svg_document.h"

using indicial::service::HttpHeaders;
using indicial::service::HttpResponse;
using indicial::service::testing::call;
using indicial::service::testing::drawn_panels;
using indicial::service::testing::DrawnPanel;
using indicial::service::testing::Json;
using indicial::service::testing::parse_svg;
using indicial::service::testing::RunningApp;
using indicial::service::testing::SvgElement;

namespace {

Json flutter_example() {
  std::ifstream file(std::string(INDICIAL_SOURCE_DIR) + "/clients/examples/flutter_reference.json");
  return Json::parse(file);
}

HttpResponse post(const RunningApp& running, const std::string& route, const Json& body,
                  const std::string& accept) {
  HttpHeaders headers = {{"Content-Type", "application/json"}};
  if (!accept.empty()) headers.emplace("Accept", accept);
  return call(running.app, "POST", route, body.dump(), headers);
}

std::string header(const HttpResponse& response, const std::string& name) {
  return indicial::service::find_header(response.headers, name).value_or("");
}

// The marker of class `name` in `panel`.
const SvgElement& marker(const DrawnPanel& panel, const std::string& name) {
  for (const SvgElement* g : panel.group->all("g")) {
    if (g->attribute("class") == name) return *g;
  }
  FAIL("no marker " << name);
  return *panel.group;
}

}  // namespace

TEST_CASE("POST /v1/flutter negotiates JSON, SVG, HTML or 406", "[flutter][plot][app]") {
  RunningApp running;
  const Json request = flutter_example();
  const HttpResponse json = post(running, "/v1/flutter", request, "");
  REQUIRE(json.status == 200);
  CHECK(json.content_type == "application/json");
  CHECK(header(json, "Vary") == "Accept");
  const Json document = Json::parse(json.body);
  REQUIRE(document["flutter"].is_object());
  REQUIRE(document["divergence"].is_object());

  // image/svg+xml preferred over JSON, or reached through image/*.
  for (const char* accept : {"image/svg+xml", "application/json;q=0.5, image/svg+xml", "image/*",
                             "text/html;q=0.2, image/svg+xml;q=0.9"}) {
    INFO(accept);
    const HttpResponse svg = post(running, "/v1/flutter", request, accept);
    REQUIRE(svg.status == 200);
    CHECK(svg.content_type == "image/svg+xml");
    CHECK(header(svg, "Vary") == "Accept");
  }
  for (const char* accept : {"application/json", "*/*", "image/svg+xml;q=0.5, application/*"}) {
    INFO(accept);
    const HttpResponse same = post(running, "/v1/flutter", request, accept);
    CHECK(same.content_type == "application/json");
    CHECK(Json::parse(same.body) == document);
  }

  // The SVG marks the JSON answer's flutter point, at its velocity on the drawn axes.
  const auto root = parse_svg(post(running, "/v1/flutter", request, "image/svg+xml").body);
  const std::vector<DrawnPanel> panels = drawn_panels(*root);
  REQUIRE(panels.size() == 2);
  const double velocity = document["flutter"]["velocity"];
  const double marked_y[] = {document["flutter"]["damping_ratio"],
                             document["flutter"]["frequency_hz"]};
  for (int p = 0; p < 2; ++p) {
    const SvgElement& point = marker(panels[p], "flutter-point");
    CHECK(point.number("data-x") == velocity);
    const SvgElement& dot = *point.all("circle").at(0);
    CHECK(dot.number("cx") == Approx(panels[p].x.pixel(velocity)).margin(0.1));
    CHECK(dot.number("cy") == Approx(panels[p].y.pixel(marked_y[p])).margin(0.1));
  }
  bool divergence_labelled = false;
  for (const SvgElement* text : root->all("text")) {
    divergence_labelled = divergence_labelled || text->text.rfind("divergence: U = ", 0) == 0;
  }
  CHECK(divergence_labelled);

  // The HTML page: the verdict, the picture inline, the request; the pages' policy.
  const HttpResponse page = post(running, "/v1/flutter", request, "text/html");
  REQUIRE(page.status == 200);
  CHECK(page.content_type == "text/html; charset=utf-8");
  CHECK(header(page, "Content-Security-Policy") ==
        indicial::service::html_content_security_policy());
  CHECK(header(page, "X-Content-Type-Options") == "nosniff");
  CHECK(header(page, "Vary") == "Accept");
  for (const char* text : {"Flutter at U = ", "<svg ", "flutter-point", "Divergence at U = ",
                           "<h2>Request</h2>", "&quot;velocity&quot;", "bracket [m/s]"}) {
    CHECK(page.body.find(text) != std::string::npos);
  }
  CHECK(page.body.find("<script") == std::string::npos);
}

TEST_CASE("an Accept header taking none of the offered types gets 406 before any computation",
          "[flutter][plot][app]") {
  RunningApp running;
  for (const char* route : {"/v1/flutter", "/v1/stability"}) {
    for (const char* accept :
         {"image/png", "text/csv", "image/svg+xml;q=0, application/json;q=0"}) {
      INFO(route << " " << accept);
      // An empty body: the answer is 406 before the body is read.
      const HttpResponse refused = post(running, route, Json::object(), accept);
      CHECK(refused.status == 406);
      CHECK(refused.content_type == "application/problem+json");
      CHECK(header(refused, "Vary") == "Accept");
      const Json problem = Json::parse(refused.body);
      CHECK(problem["offered"][0] == "application/json");
      CHECK(problem["offered"][1] == "image/svg+xml");
      CHECK(problem["offered"][2] == "text/html");
    }
  }
  CHECK(running.march->computations_started == 0);
  // Bad bodies get their usual answers whatever the picked type.
  CHECK(post(running, "/v1/flutter", Json::object(), "image/svg+xml").status == 422);
}

TEST_CASE("POST /v1/stability as SVG marks the JSON answer's least-damped mode", "[plot][app]") {
  RunningApp running;
  const Json request = indicial::service::testing::stability_request();
  const HttpResponse json = post(running, "/v1/stability", request, "application/json");
  REQUIRE(json.status == 200);
  CHECK(header(json, "Vary") == "Accept");
  const Json document = Json::parse(json.body);
  double least = std::numeric_limits<double>::infinity(), least_ibpa = 0, least_frequency = 0;
  for (const Json& wave : document["tuned"]) {
    for (const Json& mode : wave["modes"]) {
      if (mode["damping_ratio"].get<double>() < least) {
        least = mode["damping_ratio"];
        least_ibpa = wave["ibpa_deg"];
        least_frequency = mode["frequency_hz"];
      }
    }
  }
  const HttpResponse svg = post(running, "/v1/stability", request, "image/svg+xml");
  REQUIRE(svg.status == 200);
  CHECK(svg.content_type == "image/svg+xml");
  const auto root = parse_svg(svg.body);
  const std::vector<DrawnPanel> panels = drawn_panels(*root);
  REQUIRE(panels.size() == 2);
  const double marked_y[] = {least, least_frequency};
  for (int p = 0; p < 2; ++p) {
    const SvgElement& point = marker(panels[p], "least-damped-mode");
    CHECK(point.number("data-x") == least_ibpa);
    CHECK(point.number("data-y") == marked_y[p]);
    const SvgElement& dot = *point.all("circle").at(0);
    CHECK(dot.number("cx") == Approx(panels[p].x.pixel(least_ibpa)).margin(0.1));
    CHECK(dot.number("cy") == Approx(panels[p].y.pixel(marked_y[p])).margin(0.1));
  }

  // The page: the verdict, the least-damped mode in words, the picture, the tables, the request.
  const HttpResponse page = post(running, "/v1/stability", request, "text/html");
  REQUIRE(page.status == 200);
  CHECK(page.content_type == "text/html; charset=utf-8");
  CHECK(header(page, "Content-Security-Policy") ==
        indicial::service::html_content_security_policy());
  const std::string verdict =
      document["stable"].get<bool>() ? "Stable: every mode decays" : "Unstable: a mode grows";
  const std::string least_words = "Least-damped mode: IBPA " +
                                  indicial::service::short_number(least_ibpa) + "°, " +
                                  indicial::service::short_number(least_frequency) + " Hz";
  for (const std::string& text :
       {verdict, least_words, std::string("least-damped-mode"), std::string("<h2>Tuned rotor</h2>"),
        std::string("<h2>Request</h2>")}) {
    INFO(text);
    CHECK(page.body.find(text) != std::string::npos);
  }
  CHECK(page.body.find("<h2>Mistuned rotor</h2>") == std::string::npos);
  CHECK(page.body.find("<script") == std::string::npos);
}
