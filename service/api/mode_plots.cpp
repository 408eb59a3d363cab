#include "mode_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "plots.h"
#include "svg_plot.h"

namespace indicial::service {
namespace {

using Json = nlohmann::json;

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kIbpaColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                                        "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
constexpr const char* kMarkColour = "#d62728";        // the flutter point, the least-damped mode
constexpr const char* kDivergenceColour = "#6a3d9a";  // the divergence velocity
constexpr const char* kStyleColour = "#555";          // legend entries of a line style alone
constexpr int kMostIbpasMarked = 64;  // damping against IBPA: a dot per IBPA up to this many
// The V-g panel shows damping ratios within +-this: a mode far from the flutter boundary (heavily
// damped, or an overdamped one near -1) would otherwise flatten the zero crossings.
constexpr double kDampingWindow = 0.3;

// Mode 0 solid, mode 1 dashed, further modes dotted.
std::string mode_dash(int mode) { return mode == 0 ? "" : mode == 1 ? "7 4" : "2 3"; }

std::string mode_name(int mode) {
  return "mode " + std::to_string(mode) +
         (mode == 0   ? ", lower frequency"
          : mode == 1 ? ", higher frequency"
                      : "");
}

// A number to four significant digits: 128.2, 0.2694, 1.25e-05.
std::string short_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string ibpa_text(double ibpa_deg) { return "IBPA " + short_text(ibpa_deg) + "°"; }

// A list of numbers and nulls, null as NaN.
std::vector<double> numbers(const Json& list) {
  std::vector<double> values;
  values.reserve(list.size());
  for (const Json& value : list)
    values.push_back(value.is_number() ? value.get<double>() : kMissing);
  return values;
}

double least_finite(const std::vector<double>& values) {
  double least = std::numeric_limits<double>::infinity();
  for (double value : values) {
    if (std::isfinite(value)) least = std::min(least, value);
  }
  return least;
}

// "V-g and V-f diagrams: B = 4, stagger 30°, s/c 1", or naming the stored fit of the rotor.
std::string case_title(const std::string& what, const Json& request, std::string extra = "") {
  std::string words = rotor_case_words(request);
  if (request.is_object() && request.contains("fit_id") && !request.contains("cascade")) {
    words += (words.empty() ? "fit " : ", fit ") + request["fit_id"].get<std::string>();
  }
  if (!extra.empty()) words += (words.empty() ? "" : ", ") + extra;
  return words.empty() ? what : what + ": " + words;
}

// One mode of one IBPA along the sweep.
struct SweepCurve {
  double ibpa_deg = 0;
  int mode = 0;
  std::string label;  // "bending" or "torsion"
  std::vector<double> frequency_hz, damping_ratio;
};

std::vector<SweepCurve> sweep_curves(const Json& response) {
  std::vector<SweepCurve> curves;
  for (const Json& curve : response.at("curves")) {
    curves.push_back({curve.at("ibpa_deg").get<double>(), curve.at("mode").get<int>(),
                      curve.value("label", ""), numbers(curve.at("frequency_hz")),
                      numbers(curve.at("damping_ratio"))});
  }
  return curves;
}

std::vector<double> distinct_ibpas(const std::vector<SweepCurve>& curves) {
  std::vector<double> ibpas;
  for (const SweepCurve& curve : curves) {
    if (std::find(ibpas.begin(), ibpas.end(), curve.ibpa_deg) == ibpas.end()) {
      ibpas.push_back(curve.ibpa_deg);
    }
  }
  return ibpas;
}

int most_modes(const std::vector<SweepCurve>& curves) {
  int modes = 0;
  for (const SweepCurve& curve : curves) modes = std::max(modes, curve.mode + 1);
  return modes;
}

// Every curve, coloured by IBPA and dashed by mode; the legend names the colours and the dashes.
void draw_every_curve(const std::vector<double>& velocity, const std::vector<SweepCurve>& curves,
                      PlotPanel& damping, PlotPanel& frequency) {
  const std::vector<double> ibpas = distinct_ibpas(curves);
  const auto colour = [&](double ibpa_deg) {
    const auto at = std::find(ibpas.begin(), ibpas.end(), ibpa_deg) - ibpas.begin();
    return std::string(kIbpaColours[at % std::size(kIbpaColours)]);
  };
  for (const SweepCurve& curve : curves) {
    damping.add_series("", velocity, curve.damping_ratio, SeriesStyle::kLine,
                       colour(curve.ibpa_deg), mode_dash(curve.mode));
    frequency.add_series("", velocity, curve.frequency_hz, SeriesStyle::kLine,
                         colour(curve.ibpa_deg), mode_dash(curve.mode));
  }
  for (PlotPanel* panel : {&damping, &frequency}) {
    for (double ibpa_deg : ibpas) {
      panel->add_series(ibpa_text(ibpa_deg), {}, {}, SeriesStyle::kLine, colour(ibpa_deg));
    }
    for (int mode = 0; mode < most_modes(curves); ++mode) {
      panel->add_series(mode_name(mode), {}, {}, SeriesStyle::kLine, kStyleColour, mode_dash(mode));
    }
  }
}

// The IBPA of the flutter point, else of the least damping anywhere in the sweep.
double critical_ibpa(const Json& response, const std::vector<SweepCurve>& curves) {
  if (response.contains("flutter") && response["flutter"].is_object()) {
    return response["flutter"].at("ibpa_deg").get<double>();
  }
  double critical = curves.front().ibpa_deg;
  double least = std::numeric_limits<double>::infinity();
  for (const SweepCurve& curve : curves) {
    if (least_finite(curve.damping_ratio) < least) {
      least = least_finite(curve.damping_ratio);
      critical = curve.ibpa_deg;
    }
  }
  return critical;
}

// At each velocity the least (or largest) finite value over `curves` of `field`.
std::vector<double> envelope(const std::vector<const SweepCurve*>& curves, std::size_t points,
                             std::vector<double> SweepCurve::*field, bool largest) {
  std::vector<double> bound(points, kMissing);
  for (const SweepCurve* curve : curves) {
    const std::vector<double>& values = curve->*field;
    for (std::size_t i = 0; i < points && i < values.size(); ++i) {
      if (!std::isfinite(values[i])) continue;
      if (!std::isfinite(bound[i]) || (largest ? values[i] > bound[i] : values[i] < bound[i])) {
        bound[i] = values[i];
      }
    }
  }
  return bound;
}

// The modes of the critical IBPA, the least damping over every curve, and per mode the range of
// frequency over every IBPA.
void draw_critical_and_envelopes(const std::vector<double>& velocity,
                                 const std::vector<SweepCurve>& curves, double critical,
                                 PlotPanel& damping, PlotPanel& frequency) {
  const std::size_t ibpas = distinct_ibpas(curves).size();
  std::vector<const SweepCurve*> every;
  for (const SweepCurve& curve : curves) every.push_back(&curve);
  damping.add_series("least damping over all " + std::to_string(ibpas) + " IBPAs", velocity,
                     envelope(every, velocity.size(), &SweepCurve::damping_ratio, false),
                     SeriesStyle::kLine, "#222");
  for (int mode = 0; mode < most_modes(curves); ++mode) {
    std::vector<const SweepCurve*> of_mode;
    for (const SweepCurve& curve : curves) {
      if (curve.mode == mode) of_mode.push_back(&curve);
    }
    const std::string dash = mode_dash(mode);
    frequency
        .add_series("mode " + std::to_string(mode) + ": range over all IBPAs", velocity,
                    envelope(of_mode, velocity.size(), &SweepCurve::frequency_hz, false),
                    SeriesStyle::kLine, "#999", dash)
        .add_series("", velocity,
                    envelope(of_mode, velocity.size(), &SweepCurve::frequency_hz, true),
                    SeriesStyle::kLine, "#999", dash);
  }
  for (const SweepCurve& curve : curves) {
    if (curve.ibpa_deg != critical) continue;
    const std::string name = ibpa_text(curve.ibpa_deg) + ", mode " + std::to_string(curve.mode) +
                             (curve.label.empty() ? "" : " (" + curve.label + ")");
    damping.add_series(name, velocity, curve.damping_ratio, SeriesStyle::kLine, kMarkColour,
                       mode_dash(curve.mode));
    frequency.add_series(name, velocity, curve.frequency_hz, SeriesStyle::kLine, kMarkColour,
                         mode_dash(curve.mode));
  }
}

void mark_flutter_and_divergence(const Json& response, PlotPanel& damping, PlotPanel& frequency) {
  if (response.contains("flutter") && response["flutter"].is_object()) {
    const Json& flutter = response["flutter"];
    const double velocity = flutter.at("velocity").get<double>();
    std::string label = "flutter: U = " + short_text(velocity) + " m/s, " +
                        ibpa_text(flutter.at("ibpa_deg").get<double>());
    if (flutter.contains("label")) label += ", " + flutter["label"].get<std::string>();
    damping.add_marker(
        {velocity, flutter.at("damping_ratio").get<double>(), label, "flutter-point", kMarkColour});
    frequency.add_marker(
        {velocity, flutter.at("frequency_hz").get<double>(),
         "flutter: " + short_text(flutter.at("frequency_hz").get<double>()) +
             " Hz, k = " + short_text(flutter.at("reduced_frequency").get<double>()),
         "flutter-point", kMarkColour});
  }
  if (response.contains("divergence") && response["divergence"].is_object()) {
    const Json& divergence = response["divergence"];
    const double velocity = divergence.at("velocity").get<double>();
    const std::string label = "divergence: U = " + short_text(velocity) + " m/s, " +
                              ibpa_text(divergence.at("ibpa_deg").get<double>());
    for (PlotPanel* panel : {&damping, &frequency}) {
      panel->add_guide({PlotGuide::Axis::kX, velocity, label, kDivergenceColour});
    }
  }
}

// The damping axis over the data's range within +-kDampingWindow (zero always shown); the
// panel's title says so when a curve leaves the window.
void limit_damping_axis(const std::vector<SweepCurve>& curves, PlotPanel& damping) {
  double low = 0.0, high = 0.0;
  for (const SweepCurve& curve : curves) {
    for (double value : curve.damping_ratio) {
      if (!std::isfinite(value)) continue;
      low = std::min(low, value);
      high = std::max(high, value);
    }
  }
  if (low >= -kDampingWindow && high <= kDampingWindow) return;
  damping.y_limits = {std::max(low, -kDampingWindow), std::min(high, kDampingWindow)};
  damping.title += ", ζ within ±" + short_text(kDampingWindow) + " shown";
}

}  // namespace

std::string flutter_plot_svg(const Json& response, const Json& request) {
  const std::vector<double> velocity = numbers(response.at("velocity"));
  const std::vector<SweepCurve> curves = sweep_curves(response);
  SvgPlot plot(case_title("V-g and V-f diagrams", request), 900, 320);
  PlotPanel& damping = plot.add_panel("Damping ratio against flow velocity (V-g)",
                                      {"flow velocity U", "m/s"}, {"damping ratio ζ", ""});
  PlotPanel& frequency = plot.add_panel("Frequency against flow velocity (V-f)",
                                        {"flow velocity U", "m/s"}, {"frequency f", "Hz"});
  if (!curves.empty()) {
    if (static_cast<int>(distinct_ibpas(curves).size()) <= kMostIbpasDrawnEach) {
      draw_every_curve(velocity, curves, damping, frequency);
    } else {
      draw_critical_and_envelopes(velocity, curves, critical_ibpa(response, curves), damping,
                                  frequency);
    }
  }
  damping.add_guide({PlotGuide::Axis::kY, 0.0, "zero damping", kStyleColour});
  mark_flutter_and_divergence(response, damping, frequency);
  limit_damping_axis(curves, damping);
  return plot.render();
}

std::string stability_plot_svg(const Json& response, const Json& request) {
  const Json& waves = response.at("tuned");
  std::size_t modes = 0;
  for (const Json& wave : waves) modes = std::max(modes, wave.at("modes").size());
  std::vector<double> ibpa;
  std::vector<std::vector<double>> damping_of(modes), frequency_of(modes);
  struct Least {
    double damping = std::numeric_limits<double>::infinity(), ibpa = 0, frequency = 0;
  } least;
  for (const Json& wave : waves) {
    ibpa.push_back(wave.at("ibpa_deg").get<double>());
    const Json& wave_modes = wave.at("modes");
    for (std::size_t m = 0; m < modes; ++m) {
      const bool present = m < wave_modes.size();
      const double damping = present ? wave_modes[m].at("damping_ratio").get<double>() : kMissing;
      const double frequency = present ? wave_modes[m].at("frequency_hz").get<double>() : kMissing;
      damping_of[m].push_back(damping);
      frequency_of[m].push_back(frequency);
      if (present && damping < least.damping) least = {damping, ibpa.back(), frequency};
    }
  }
  std::vector<std::string> extra;
  if (const Json::json_pointer at("/flow/velocity"); request.is_object() && request.contains(at)) {
    extra.push_back("U = " + short_text(request.at(at).get<double>()) + " m/s");
  }
  const bool mistuned = response.contains("mistuned") && response["mistuned"].is_object();
  if (mistuned) extra.push_back("mistuned");
  std::string extra_words;
  for (const std::string& word : extra) extra_words += (extra_words.empty() ? "" : ", ") + word;

  SvgPlot plot(case_title("Aeroelastic modes against IBPA", request, extra_words), 900, 300);
  PlotPanel& damping = plot.add_panel("Damping ratio of each mode against interblade phase angle",
                                      {"interblade phase angle β", "deg"}, {"damping ratio ζ", ""});
  PlotPanel& frequency = plot.add_panel("Frequency of each mode against interblade phase angle",
                                        {"interblade phase angle β", "deg"}, {"frequency f", "Hz"});
  const SeriesStyle style = static_cast<int>(ibpa.size()) <= kMostIbpasMarked
                                ? SeriesStyle::kLineAndMarkers
                                : SeriesStyle::kLine;
  for (std::size_t m = 0; m < modes; ++m) {
    const std::string colour = kIbpaColours[m % std::size(kIbpaColours)];
    damping.add_series(mode_name(static_cast<int>(m)), ibpa, damping_of[m], style, colour);
    frequency.add_series(mode_name(static_cast<int>(m)), ibpa, frequency_of[m], style, colour);
  }
  damping.add_guide({PlotGuide::Axis::kY, 0.0, "zero damping", kStyleColour});
  if (std::isfinite(least.damping)) {
    damping.add_marker(
        {least.ibpa, least.damping,
         "least damped: " + ibpa_text(least.ibpa) + ", ζ = " + short_text(least.damping),
         "least-damped-mode", kMarkColour});
    frequency.add_marker({least.ibpa, least.frequency,
                          "least damped: " + short_text(least.frequency) + " Hz",
                          "least-damped-mode", kMarkColour});
  }
  if (mistuned) {
    double rotor_least = std::numeric_limits<double>::infinity();
    for (const Json& mode : response["mistuned"].at("modes")) {
      rotor_least = std::min(rotor_least, mode.at("damping_ratio").get<double>());
    }
    if (std::isfinite(rotor_least)) {
      damping.add_guide({PlotGuide::Axis::kY, rotor_least,
                         "mistuned rotor, least damped: ζ = " + short_text(rotor_least),
                         kDivergenceColour});
    }
  }
  return plot.render();
}

}  // namespace indicial::service
