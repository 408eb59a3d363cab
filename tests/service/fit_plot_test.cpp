// The picture of a fit at mach > 0: it compares the fit with the compressible coefficients and
// marks the cut-on frequencies of the acoustic modes, which the test finds from the dispersion
// relation in closed form.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fit_request.h"
#include "indicial/cascade.h"
#include "plots.h"
#include "service_limits.h"

using namespace indicial::service;
using indicial::kPi;
using Json = nlohmann::json;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The cut-on frequencies within |k| <= k_max of phase angle beta: k_r = B |sigma_r| / M -
// sigma_r sin xi, sigma_r = (beta + 2 pi r) / s, at k > 0, and those of -beta mirrored to k < 0.
std::vector<double> cut_on_frequencies(double mach, double stagger, double pitch, double beta,
                                       double k_max) {
  const double b = std::sqrt(1.0 - mach * mach);
  std::vector<double> frequencies;
  for (double sign : {1.0, -1.0}) {
    for (int r = -20; r <= 20; ++r) {
      const double sigma = (sign * beta + 2.0 * kPi * r) / pitch;
      const double k = b * std::abs(sigma) / mach - sigma * std::sin(stagger);
      if (k > 0.0 && k <= k_max) frequencies.push_back(sign * k);
    }
  }
  return frequencies;
}

}  // namespace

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
  REQUIRE(expected.size() == 2);  // k = 3.87 of r = 0 and its mirror
  CHECK(count(svg, ">cut-on</text>") == 4 * expected.size());
  CHECK(svg.find("nan") == std::string::npos);

  // At mach 0 there are no acoustic modes to mark.
  Json incompressible = body;
  incompressible["cascade"].erase("mach");
  const Json document_0 =
      compute_fit_document(read_fit_request(incompressible, Limits{}), "plot-test-0");
  CHECK(count(fit_plot_svg(document_0), ">cut-on</text>") == 0);
}
