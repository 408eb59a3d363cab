// The pictures of jobs: titled by the case, one curve per blade for a small rotor and an
// envelope with per-blade amplitudes for a large one.
#include "plots.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

using indicial::service::job_case_title;
using indicial::service::job_plot_svg;
using indicial::service::JobPlotOptions;
using indicial::service::kMostBladesDrawnEach;
using Json = nlohmann::json;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Blade n moves as h = (n + 1) mm cos(t), alpha = 0.1 (n + 1) deg sin(t), over one period, under
// a lift -2 (n + 1) N/m cos(t) and a moment 0.01 (n + 1) N m/m sin(t).
Json result_of(int blades) {
  Json t = Json::array(), histories = Json::array();
  for (int i = 0; i <= 100; ++i) t.push_back(2.0 * M_PI * i / 100);
  for (int n = 0; n < blades; ++n) {
    Json h = Json::array(), alpha = Json::array(), lift = Json::array(), moment = Json::array();
    for (const Json& time : t) {
      h.push_back(1e-3 * (n + 1) * std::cos(time.get<double>()));
      alpha.push_back(0.1 * (n + 1) * std::sin(time.get<double>()));
      lift.push_back(-2.0 * (n + 1) * std::cos(time.get<double>()));
      moment.push_back(0.01 * (n + 1) * std::sin(time.get<double>()));
    }
    histories.push_back(
        {{"blade", n}, {"h", h}, {"alpha_deg", alpha}, {"lift", lift}, {"moment", moment}});
  }
  return {{"t", t}, {"blades", histories}};
}

Json request_of(int blades) {
  return {{"blades", blades},
          {"cascade", {{"stagger_deg", 30.0}, {"pitch_chord_ratio", 1.5}, {"elastic_axis", 0.0}}},
          {"flow", {{"density", 1.225}, {"velocity", 75.0}, {"chord", 0.1}}},
          {"mistuning", {{{"blade", 1}, {"torsion_stiffness", 222.0}}}}};
}

}  // namespace

TEST_CASE("a job plot is titled by its case", "[svg][plots]") {
  CHECK(job_case_title(request_of(4), Json()) ==
        "Blade response: B = 4, stagger 30°, s/c 1.5, U = 75 m/s, mistuned");
  Json result;
  result["summary"]["frequency_domain"] = {{"bending", {{"ibpa_deg", 180.0}}},
                                           {"torsion", nullptr}};
  Json tuned = request_of(2);
  tuned.erase("mistuning");
  tuned["forcing"] = {{"engine_order", 3}, {"frequency_hz", 100}};
  CHECK(job_case_title(tuned, result) ==
        "Blade response: B = 2, stagger 30°, s/c 1.5, U = 75 m/s, IBPA 180.0°, engine order 3 "
        "forcing");
  CHECK(job_case_title(Json(), Json()) == "Blade response");
}

TEST_CASE("a small rotor is drawn blade by blade", "[svg][plots]") {
  const std::string svg = job_plot_svg(result_of(kMostBladesDrawnEach), request_of(8));
  CHECK(count(svg, "<polyline") == 2 * kMostBladesDrawnEach);
  CHECK(count(svg, ">blade 7<") == 2);
}

TEST_CASE("a large rotor is drawn as an envelope and per-blade amplitudes", "[svg][plots]") {
  const std::string svg = job_plot_svg(result_of(64), request_of(64));
  CHECK(svg.find("B = 64") != std::string::npos);
  CHECK(svg.find(">Bending envelope over 64 blades<") != std::string::npos);
  CHECK(svg.find(">Torsion amplitude per blade<") != std::string::npos);
  // Per DOF: the envelope, the largest blade and the two amplitude lines, not 64 curves.
  CHECK(count(svg, "<polyline") == 2 * 4);
  CHECK(svg.find(">blade 63 (largest)<") != std::string::npos);  // blade 63 moves the most
  // A marker per blade for the largest and RMS amplitudes, and the legends' two markers.
  CHECK(count(svg, "<circle") == 2 * (2 * 64 + 2));
}

TEST_CASE("lift and moment are drawn when asked for, for small and large rotors", "[svg][plots]") {
  const std::string motion = job_plot_svg(result_of(4), request_of(4));
  CHECK(motion.find(">Lift<") == std::string::npos);
  const std::string forces =
      job_plot_svg(result_of(4), request_of(4), JobPlotOptions{.forces = true});
  for (const char* title : {">Bending<", ">Torsion<", ">Lift<", ">Moment<"}) {
    CHECK(count(forces, title) == 1);
  }
  CHECK(count(forces, "<polyline") == 4 * 4);
  CHECK(forces.find("N m/m") != std::string::npos);
  const std::string large =
      job_plot_svg(result_of(64), request_of(64), JobPlotOptions{.forces = true});
  CHECK(large.find(">Lift envelope over 64 blades<") != std::string::npos);
  CHECK(large.find(">Moment amplitude per blade<") != std::string::npos);
  CHECK(count(large, "<polyline") == 4 * 4);
}
