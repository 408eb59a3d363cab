// The pictures of jobs (titled by the case, one curve per blade for a small rotor and an
// envelope with per-blade amplitudes for a large one) and of fits at mach > 0 (the cut-on
// frequencies of the acoustic modes marked, found here from the dispersion relation in closed
// form).
#include "plots.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fit_request.h"
#include "indicial/cascade.h"
#include "service_limits.h"

using indicial::kPi;
using indicial::service::compute_fit_document;
using indicial::service::fit_plot_svg;
using indicial::service::FitRequest;
using indicial::service::job_case_title;
using indicial::service::job_plot_svg;
using indicial::service::JobPlotOptions;
using indicial::service::kMostBladesDrawnEach;
using indicial::service::Limits;
using indicial::service::read_fit_request;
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

// The cut-on frequency of the pitchwise wavenumber sigma: the least k at which the convected wave
// equation (k M - M a)^2 = a^2 + g^2, with the row's periodicity a sin xi + g cos xi = sigma
// (chord units), has a real axial wavenumber a; by bisection on the discriminant of that
// quadratic in a.
double cut_on_by_bisection(double mach, double stagger, double sigma) {
  const double c = std::cos(stagger), s = std::sin(stagger);
  const auto propagates = [&](double k) {
    const double acoustic = k * mach;
    const double a2 = mach * mach - 1.0 - (s / c) * (s / c);
    const double a1 = -2.0 * acoustic * mach + 2.0 * sigma * s / (c * c);
    const double a0 = acoustic * acoustic - (sigma / c) * (sigma / c);
    return a1 * a1 - 4.0 * a2 * a0 >= 0.0;
  };
  double low = 0.0, high = 1e3;
  for (int i = 0; i < 200; ++i) {
    const double middle = 0.5 * (low + high);
    if (propagates(middle)) {
      high = middle;
    } else {
      low = middle;
    }
  }
  return high;
}

// The cut-on frequencies within |k| <= k_max of phase angle beta at k > 0, and those of -beta
// mirrored to k < 0.
std::vector<double> cut_on_frequencies(double mach, double stagger, double pitch, double beta,
                                       double k_max) {
  std::vector<double> frequencies;
  for (double sign : {1.0, -1.0}) {
    for (int r = -20; r <= 20; ++r) {
      const double k = cut_on_by_bisection(mach, stagger, (sign * beta + 2.0 * kPi * r) / pitch);
      if (k > 1e-9 && k <= k_max) frequencies.push_back(sign * k);
    }
  }
  return frequencies;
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

TEST_CASE("a fit plot at mach > 0 marks the cut-on frequencies of every coefficient",
          "[svg][mach]") {
  const Json body = {
      {"cascade",
       {{"stagger_deg", 30.0}, {"pitch_chord_ratio", 1.0}, {"elastic_axis", 0.0}, {"mach", 0.5}}},
      {"ibpa_deg", {180.0}},
      {"fit", {{"k_max", 4.5}, {"samples", 19}}}};
  const FitRequest request = read_fit_request(body, Limits{});
  const Json document = compute_fit_document(request, "plot-test");
  const std::string svg = fit_plot_svg(document);
  const std::vector<double> expected = cut_on_frequencies(0.5, 30.0 * kPi / 180.0, 1.0, kPi, 4.5);
  REQUIRE(expected.size() == 2);  // k = 4.09 and its mirror (the next, 7.23, is beyond k_max)
  CHECK(count(svg, ">cut-on</text>") == 4 * expected.size());
  CHECK(svg.find("nan") == std::string::npos);

  // At mach 0 there are no acoustic modes to mark.
  Json incompressible = body;
  incompressible["cascade"].erase("mach");
  const Json document_0 =
      compute_fit_document(read_fit_request(incompressible, Limits{}), "plot-test-0");
  CHECK(count(fit_plot_svg(document_0), ">cut-on</text>") == 0);
}
