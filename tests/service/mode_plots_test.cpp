// The V-g / V-f diagrams and the damping against IBPA, drawn from made-up response documents
// whose flutter point, divergence and least-damped mode are known: each is marked where the
// picture's own axes (read from its tick labels) put it, and every text stays on the canvas.
#include "mode_plots.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "svg_document.h"

using indicial::service::flutter_plot_svg;
using indicial::service::kMostIbpasDrawnEach;
using indicial::service::stability_plot_svg;
using indicial::service::testing::drawn_panels;
using indicial::service::testing::DrawnPanel;
using indicial::service::testing::parse_svg;
using indicial::service::testing::SvgElement;
using indicial::service::testing::text_extent;
using Json = nlohmann::json;

namespace {

Json rotor_request(int blades) {
  return {{"blades", blades},
          {"cascade", {{"stagger_deg", 30.0}, {"pitch_chord_ratio", 1.0}, {"elastic_axis", 0.5}}}};
}

// A sweep over U = 10..100 m/s of two IBPAs with straight-line damping and frequency: the
// higher-frequency mode of IBPA 180 deg loses its damping, 0.025 - 0.0004 U, at U = 62.5 m/s
// (70 - 0.3 U = 51.25 Hz there); IBPA 0 deg's lower mode becomes static from U = 90 m/s and the
// sweep diverges at 85 m/s.
Json small_sweep() {
  Json velocity = Json::array(), curves = Json::array();
  for (int i = 1; i <= 10; ++i) velocity.push_back(10.0 * i);
  const auto curve = [&](double ibpa, int mode, auto frequency, auto damping) {
    Json f = Json::array(), zeta = Json::array();
    for (const Json& u : velocity) {
      const double U = u.get<double>();
      const bool static_mode = ibpa == 0.0 && mode == 0 && U >= 90.0;
      f.push_back(static_mode ? Json() : Json(frequency(U)));
      zeta.push_back(static_mode ? Json() : Json(damping(U)));
    }
    curves.push_back({{"ibpa_deg", ibpa},
                      {"mode", mode},
                      {"label", mode == 0 ? "bending" : "torsion"},
                      {"bending_share", mode == 0 ? 0.9 : 0.2},
                      {"frequency_hz", f},
                      {"damping_ratio", zeta},
                      {"reduced_frequency", Json::array()}});
  };
  curve(
      0.0, 0, [](double U) { return 30.0 - 0.05 * U; }, [](double U) { return 0.04 - 2e-4 * U; });
  curve(
      0.0, 1, [](double U) { return 60.0 + 0.02 * U; }, [](double) { return 0.05; });
  curve(
      180.0, 0, [](double) { return 32.0; }, [](double) { return 0.03; });
  curve(
      180.0, 1, [](double U) { return 70.0 - 0.3 * U; }, [](double U) { return 0.025 - 4e-4 * U; });
  return {{"velocity", velocity},
          {"curves", curves},
          {"flutter",
           {{"velocity", 62.5},
            {"frequency_hz", 51.25},
            {"ibpa_deg", 180.0},
            {"mode", 1},
            {"label", "torsion"},
            {"reduced_frequency", 0.5},
            {"damping_ratio", 0.0}}},
          {"divergence", {{"velocity", 85.0}, {"ibpa_deg", 0.0}}}};
}

std::size_t texts_containing(const SvgElement& root, const std::string& what) {
  std::size_t n = 0;
  for (const SvgElement* text : root.all("text")) n += text->text.find(what) != std::string::npos;
  return n;
}

std::size_t texts_equal_to(const SvgElement& root, const std::string& what) {
  std::size_t n = 0;
  for (const SvgElement* text : root.all("text")) n += text->text == what;
  return n;
}

// Every text that is not rotated lies on the canvas; every haloed label (of a guide or marker)
// lies inside the plot area of its panel.
void check_texts_inside(const SvgElement& root, const std::vector<DrawnPanel>& panels) {
  const double width = root.number("width"), height = root.number("height");
  for (const SvgElement* text : root.all("text")) {
    if (text->has("transform")) continue;
    INFO(text->text);
    const auto [left, right] = text_extent(*text);
    CHECK(left >= 0.0);
    CHECK(right <= width);
    CHECK(text->number("y") <= height);
  }
  for (const DrawnPanel& panel : panels) {
    for (const SvgElement* text : panel.group->all("text")) {
      if (text->attribute("stroke") != "white") continue;
      INFO(text->text);
      const auto [left, right] = text_extent(*text);
      CHECK(left >= panel.left);
      CHECK(right <= panel.right);
      CHECK(text->number("y") > panel.top);
      CHECK(text->number("y") < panel.bottom);
    }
  }
}

// The groups of class `name` in `panel`.
std::vector<const SvgElement*> marked(const DrawnPanel& panel, const std::string& name) {
  std::vector<const SvgElement*> groups;
  for (const SvgElement* g : panel.group->all("g")) {
    if (g->attribute("class") == name) groups.push_back(g);
  }
  return groups;
}

// The dashed guide lines of `panel`: vertical ones (x1 = x2) or horizontal ones.
std::vector<const SvgElement*> guides(const DrawnPanel& panel, bool vertical) {
  std::vector<const SvgElement*> lines;
  for (const SvgElement* line : panel.group->all("line")) {
    if (line->attribute("stroke-dasharray") != "5 3") continue;
    if ((line->number("x1") == line->number("x2")) == vertical) lines.push_back(line);
  }
  return lines;
}

}  // namespace

TEST_CASE("the V-g and V-f diagrams mark the flutter point and the divergence velocity",
          "[plot][flutter]") {
  const Json sweep = small_sweep();
  const auto root = parse_svg(flutter_plot_svg(sweep, rotor_request(2)));
  CHECK(texts_containing(*root, "V-g and V-f diagrams: B = 2, stagger 30°, s/c 1") == 1);
  const std::vector<DrawnPanel> panels = drawn_panels(*root);
  REQUIRE(panels.size() == 2);
  check_texts_inside(*root, panels);

  // Four curves in each panel, coloured by IBPA and dashed by mode, named in both legends.
  CHECK(root->all("polyline").size() == 2 * 4);
  for (const char* entry :
       {"IBPA 0°", "IBPA 180°", "mode 0, lower frequency", "mode 1, higher frequency"}) {
    CHECK(texts_equal_to(*root, entry) == 2);
  }

  // The flutter point at (62.5 m/s, damping 0) and (62.5 m/s, 51.25 Hz), where the axes put it.
  const double marked_y[] = {0.0, 51.25};  // damping ratio, frequency [Hz]
  for (int p = 0; p < 2; ++p) {
    const auto points = marked(panels[p], "flutter-point");
    REQUIRE(points.size() == 1);
    CHECK(points[0]->number("data-x") == 62.5);
    const SvgElement& dot = *points[0]->all("circle").at(0);
    CHECK(dot.number("cx") == Approx(panels[p].x.pixel(62.5)).margin(0.1));
    CHECK(dot.number("cy") == Approx(panels[p].y.pixel(marked_y[p])).margin(0.1));
  }
  CHECK(texts_containing(*root, "flutter: U = 62.5 m/s, IBPA 180°, torsion") == 1);
  CHECK(texts_containing(*root, "flutter: 51.25 Hz, k = 0.5") == 1);

  // The divergence velocity as a vertical line in both panels, and zero damping.
  for (const DrawnPanel& panel : panels) {
    const auto lines = guides(panel, true);
    REQUIRE(lines.size() == 1);
    CHECK(lines[0]->number("x1") == Approx(panel.x.pixel(85.0)).margin(0.1));
  }
  CHECK(texts_containing(*root, "divergence: U = 85 m/s, IBPA 0°") == 2);
  const auto zero = guides(panels[0], false);
  REQUIRE(zero.size() == 1);
  CHECK(zero[0]->number("y1") == Approx(panels[0].y.pixel(0.0)).margin(0.1));
  CHECK(guides(panels[1], false).empty());
}

TEST_CASE("a sweep without flutter or divergence marks neither", "[plot][flutter]") {
  Json sweep = small_sweep();
  sweep["flutter"] = nullptr;
  sweep["divergence"] = nullptr;
  const auto root = parse_svg(flutter_plot_svg(sweep, {{"fit_id", "0123abcd"}}));
  CHECK(texts_containing(*root, "V-g and V-f diagrams: fit 0123abcd") == 1);
  for (const DrawnPanel& panel : drawn_panels(*root)) {
    CHECK(marked(panel, "flutter-point").empty());
    CHECK(guides(panel, true).empty());
  }
  CHECK(texts_containing(*root, "zero damping") == 1);
}

TEST_CASE("a sweep of many IBPAs draws the critical IBPA and envelopes, not every curve",
          "[plot][flutter]") {
  // 16 IBPAs; damping 0.02 + 0.01 cos(beta) - 1e-4 U is least at 180 deg and never crosses.
  const int blades = 2 * kMostIbpasDrawnEach;
  Json velocity = Json::array(), curves = Json::array();
  for (int i = 0; i < 5; ++i) velocity.push_back(20.0 + 20.0 * i);
  for (int l = 0; l < blades; ++l) {
    const double beta = 360.0 * l / blades;
    for (int mode = 0; mode < 2; ++mode) {
      Json f = Json::array(), zeta = Json::array();
      for (const Json& u : velocity) {
        f.push_back(40.0 * (mode + 1) + 0.1 * l);
        zeta.push_back(0.02 + 0.01 * std::cos(beta * M_PI / 180.0) - 1e-4 * u.get<double>() +
                       0.001 * mode);
      }
      curves.push_back({{"ibpa_deg", beta},
                        {"mode", mode},
                        {"label", "bending"},
                        {"frequency_hz", f},
                        {"damping_ratio", zeta}});
    }
  }
  const Json sweep = {
      {"velocity", velocity}, {"curves", curves}, {"flutter", nullptr}, {"divergence", nullptr}};
  const auto root = parse_svg(flutter_plot_svg(sweep, rotor_request(blades)));
  const std::vector<DrawnPanel> panels = drawn_panels(*root);
  REQUIRE(panels.size() == 2);
  check_texts_inside(*root, panels);
  // Damping: the least damping and the two modes of 180 deg; frequency: per mode its range over
  // the IBPAs (two lines) and the two modes of 180 deg.
  CHECK(panels[0].group->all("polyline").size() == 3);
  CHECK(panels[1].group->all("polyline").size() == 6);
  CHECK(texts_containing(*root, "least damping over all 16 IBPAs") == 1);
  CHECK(texts_containing(*root, "IBPA 180°, mode 0 (bending)") == 2);
  CHECK(texts_containing(*root, "IBPA 22.5°") == 0);
  CHECK(texts_containing(*root, "range over all IBPAs") == 2);
}

namespace {

// Four IBPAs of two modes each; the higher mode at 90 deg is the least damped (0.004).
Json stability_response() {
  Json tuned = Json::array();
  const double damping[4][2] = {{0.03, 0.02}, {0.025, 0.004}, {0.02, 0.01}, {0.028, 0.015}};
  for (int l = 0; l < 4; ++l) {
    Json modes = Json::array();
    for (int m = 0; m < 2; ++m) {
      modes.push_back({{"frequency_hz", 50.0 * (m + 1) + l}, {"damping_ratio", damping[l][m]}});
    }
    tuned.push_back({{"ibpa_deg", 90.0 * l}, {"modes", modes}});
  }
  return {{"tuned", tuned}, {"mistuned", nullptr}, {"stable", true}};
}

}  // namespace

TEST_CASE("damping against IBPA marks the least-damped mode and zero damping", "[plot]") {
  Json request = rotor_request(4);
  request["flow"] = {{"velocity", 75.0}};
  const auto root = parse_svg(stability_plot_svg(stability_response(), request));
  CHECK(texts_containing(*root,
                         "Aeroelastic modes against IBPA: B = 4, stagger 30°, s/c 1, "
                         "U = 75 m/s") == 1);
  const std::vector<DrawnPanel> panels = drawn_panels(*root);
  REQUIRE(panels.size() == 2);
  check_texts_inside(*root, panels);
  CHECK(root->all("polyline").size() == 2 * 2);
  const double at[] = {0.004, 101.0};  // damping ratio and frequency of the least-damped mode
  for (int p = 0; p < 2; ++p) {
    const auto points = marked(panels[p], "least-damped-mode");
    REQUIRE(points.size() == 1);
    CHECK(points[0]->number("data-x") == 90.0);
    CHECK(points[0]->number("data-y") == at[p]);
    const SvgElement& dot = *points[0]->all("circle").at(0);
    CHECK(dot.number("cx") == Approx(panels[p].x.pixel(90.0)).margin(0.1));
    CHECK(dot.number("cy") == Approx(panels[p].y.pixel(at[p])).margin(0.1));
  }
  CHECK(texts_containing(*root, "least damped: IBPA 90°, ζ = 0.004") == 1);
  const auto zero = guides(panels[0], false);
  REQUIRE(zero.size() == 1);
  CHECK(zero[0]->number("y1") == Approx(panels[0].y.pixel(0.0)).margin(0.1));
}

TEST_CASE("damping against IBPA of a mistuned rotor adds the whole rotor's least damping",
          "[plot]") {
  Json response = stability_response();
  response["mistuned"] = {{"modes", {{{"damping_ratio", 0.006}}, {{"damping_ratio", 0.002}}}}};
  const auto root = parse_svg(stability_plot_svg(response, rotor_request(4)));
  CHECK(texts_containing(*root, "s/c 1, mistuned") == 1);
  const std::vector<DrawnPanel> panels = drawn_panels(*root);
  check_texts_inside(*root, panels);
  const auto lines = guides(panels[0], false);
  REQUIRE(lines.size() == 2);  // zero damping and the mistuned rotor's least damping
  CHECK(lines[1]->number("y1") == Approx(panels[0].y.pixel(0.002)).margin(0.1));
  CHECK(texts_containing(*root, "mistuned rotor, least damped: ζ = 0.002") == 1);
}

TEST_CASE("the V-g panel shows damping within a window around zero", "[plot][flutter]") {
  // An overdamped mode at -0.9 and a heavily damped one at 0.8 would flatten the crossing.
  Json sweep = small_sweep();
  sweep["curves"][1]["damping_ratio"][9] = -0.9;
  sweep["curves"][2]["damping_ratio"][0] = 0.8;
  const auto root = parse_svg(flutter_plot_svg(sweep, rotor_request(2)));
  CHECK(texts_containing(*root, "(V-g), ζ within ±0.3 shown") == 1);
  const std::vector<DrawnPanel> panels = drawn_panels(*root);
  REQUIRE(panels.size() == 2);
  CHECK(panels[0].y.value0 == Approx(-0.3));  // the lowest and highest ticks
  CHECK(panels[0].y.value1 == Approx(0.3));
  const SvgElement& dot = *marked(panels[0], "flutter-point").at(0)->all("circle").at(0);
  CHECK(dot.number("cy") == Approx(panels[0].y.pixel(0.0)).margin(0.1));
  // Without such modes the axis is the data's, -0.015 (IBPA 180 deg, mode 1 at 100 m/s) to
  // 0.05 (IBPA 0 deg, mode 1), ticked every 0.01.
  const std::vector<DrawnPanel> plain =
      drawn_panels(*parse_svg(flutter_plot_svg(small_sweep(), {})));
  CHECK(plain[0].y.value1 == Approx(0.05));
}
