#include "plots.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <optional>

#include "cascade_request.h"
#include "fit_request.h"
#include "indicial/acoustic_modes.h"
#include "indicial/coefficients.h"
#include "svg_plot.h"

namespace indicial::service {
namespace {

constexpr const char* kCoefficientNames[] = {"C_Lh", "C_La", "C_Mh", "C_Ma"};
constexpr const char* kCoefficientColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"};
constexpr int kMostIbpasDrawn = 8;  // evenly spaced, besides the worst fitted one

std::vector<double> scaled(const nlohmann::json& values, double factor) {
  std::vector<double> result;
  result.reserve(values.size());
  for (const auto& value : values) result.push_back(value.get<double>() * factor);
  return result;
}

// A number as "%g" writes it: 30, 1.5, 0.0001.
std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

// The number at `pointer` in `document`, if it is one.
std::optional<double> number_at(const nlohmann::json& document, const char* pointer) {
  const nlohmann::json::json_pointer at(pointer);
  if (!document.is_object() || !document.contains(at) || !document.at(at).is_number()) {
    return std::nullopt;
  }
  return document.at(at).get<double>();
}

// "stagger 30°, s/c 1" from a cascade document.
std::string cascade_words(const nlohmann::json& cascade) {
  std::vector<std::string> words;
  if (const auto stagger = number_at(cascade, "/stagger_deg")) {
    words.push_back("stagger " + number(*stagger) + "°");
  }
  if (const auto pitch = number_at(cascade, "/pitch_chord_ratio")) {
    words.push_back("s/c " + number(*pitch));
  }
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : ", ") + word;
  return text;
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) {
    if (!word.empty()) text += (text.empty() ? "" : ", ") + word;
  }
  return text;
}

// The largest absolute value and the root mean square of `values`.
std::pair<double, double> peak_and_rms(const std::vector<double>& values) {
  double peak = 0.0, squares = 0.0;
  for (double value : values) {
    peak = std::max(peak, std::abs(value));
    squares += value * value;
  }
  return {peak, values.empty() ? 0.0 : std::sqrt(squares / static_cast<double>(values.size()))};
}

// One degree of freedom of every blade of a job result, in the units drawn.
struct BladeHistories {
  const char* title;   // "Bending" or "Torsion"
  const char* dof;     // "bending" or "torsion"
  const char* symbol;  // "h" or "alpha"
  const char* unit;
  std::vector<std::vector<double>> blades;
};

void draw_each_blade(SvgPlot& plot, const std::vector<double>& t, const BladeHistories& dof) {
  PlotPanel& panel = plot.add_panel(dof.title, {"time t", "s"},
                                    {std::string(dof.dof) + " " + dof.symbol, dof.unit});
  for (std::size_t n = 0; n < dof.blades.size(); ++n) {
    panel.add_series("blade " + std::to_string(n), t, dof.blades[n]);
  }
}

// |x| at each time over every blade, the blade of the largest amplitude, and per blade the
// largest and RMS amplitude against the blade index.
void draw_envelope(SvgPlot& plot, const std::vector<double>& t, const BladeHistories& dof) {
  const std::size_t blades = dof.blades.size();
  std::vector<double> envelope(t.size(), 0.0), index, peak, rms;
  std::size_t largest = 0;
  for (std::size_t n = 0; n < blades; ++n) {
    const std::vector<double>& x = dof.blades[n];
    for (std::size_t i = 0; i < x.size() && i < t.size(); ++i) {
      envelope[i] = std::max(envelope[i], std::abs(x[i]));
    }
    const auto [blade_peak, blade_rms] = peak_and_rms(x);
    index.push_back(static_cast<double>(n));
    peak.push_back(blade_peak);
    rms.push_back(blade_rms);
    if (blade_peak > peak[largest]) largest = n;
  }
  const std::string symbol = dof.symbol;
  plot.add_panel(std::string(dof.title) + " envelope over " + std::to_string(blades) + " blades",
                 {"time t", "s"}, {std::string(dof.dof) + " " + symbol, dof.unit})
      .add_series("largest |" + symbol + "|", t, envelope, SeriesStyle::kLine, "#7f7f7f")
      .add_series("blade " + std::to_string(largest) + " (largest)", t, dof.blades[largest],
                  SeriesStyle::kLine, "#1f77b4");
  plot.add_panel(std::string(dof.title) + " amplitude per blade", {"blade", ""},
                 {"|" + symbol + "|", dof.unit})
      .add_series("largest |" + symbol + "|", index, peak, SeriesStyle::kLineAndMarkers, "#d62728")
      .add_series("RMS " + symbol, index, rms, SeriesStyle::kLineAndMarkers, "#1f77b4");
}

// The cut-on frequencies of the acoustic modes within |k| <= k_max at phase angle beta: those of
// the modes propagating at k_max, of beta at k > 0 and of -beta at k < 0 (C(k, beta) =
// conj C(-k, -beta)); none at mach 0. The plane wave of beta = 0, cut on from k = 0, is not marked.
std::vector<double> cut_on_frequencies(const Cascade& cascade, double beta, double k_max) {
  std::vector<double> frequencies;
  for (double sign : {1.0, -1.0}) {
    for (const AcousticMode& mode : cut_on_modes(cascade, sign * beta, k_max)) {
      const double k = cut_on_frequency(cascade, sign * beta, mode.order);
      if (k > 0.0) frequencies.push_back(sign * k);
    }
  }
  return frequencies;
}

std::complex<double> coefficient(const UnsteadyCoefficients& v, int c) {
  return c == 0 ? v.lift_h : c == 1 ? v.lift_alpha : c == 2 ? v.moment_h : v.moment_alpha;
}

// The IBPAs drawn in detail: every one, or kMostIbpasDrawn evenly spaced and the worst fitted.
std::vector<std::size_t> drawn_ibpas(const nlohmann::json& ibpas) {
  const std::size_t count = ibpas.size();
  std::vector<std::size_t> drawn;
  if (count <= static_cast<std::size_t>(kMostIbpasDrawn)) {
    for (std::size_t l = 0; l < count; ++l) drawn.push_back(l);
    return drawn;
  }
  for (int i = 0; i < kMostIbpasDrawn; ++i) drawn.push_back(i * count / kMostIbpasDrawn);
  std::size_t worst = 0;
  double worst_error = -1.0;
  for (std::size_t l = 0; l < count; ++l) {
    for (const char* name : kCoefficientNames) {
      const double error = ibpas[l].at(name).at("max_error").get<double>();
      if (error > worst_error) {
        worst_error = error;
        worst = l;
      }
    }
  }
  if (std::find(drawn.begin(), drawn.end(), worst) == drawn.end()) {
    drawn.insert(std::upper_bound(drawn.begin(), drawn.end(), worst), worst);
  }
  return drawn;
}

std::string ibpa_name(double ibpa_deg) {
  char name[32];
  std::snprintf(name, sizeof name, "IBPA %.1f°", ibpa_deg);
  return name;
}

}  // namespace

std::string rotor_case_words(const nlohmann::json& request) {
  std::vector<std::string> words;
  if (const auto blades = number_at(request, "/blades")) words.push_back("B = " + number(*blades));
  if (request.is_object() && request.contains("cascade")) {
    words.push_back(cascade_words(request["cascade"]));
  }
  return joined(words);
}

std::string job_case_title(const nlohmann::json& request, const nlohmann::json& result) {
  std::vector<std::string> words = {rotor_case_words(request)};
  if (const auto velocity = number_at(request, "/flow/velocity")) {
    words.push_back("U = " + number(*velocity) + " m/s");
  }
  for (const char* dof : {"bending", "torsion"}) {
    const std::string pointer = std::string("/summary/frequency_domain/") + dof + "/ibpa_deg";
    if (const auto ibpa = number_at(result, pointer.c_str())) {
      words.push_back(ibpa_name(*ibpa));
      break;
    }
  }
  if (request.is_object() && request.contains("mistuning") && !request["mistuning"].empty()) {
    words.push_back("mistuned");
  }
  if (const auto order = number_at(request, "/forcing/engine_order")) {
    words.push_back("engine order " + number(*order) + " forcing");
  }
  const std::string text = joined(words);
  return text.empty() ? "Blade response" : "Blade response: " + text;
}

std::string job_plot_svg(const nlohmann::json& result, const nlohmann::json& request,
                         JobPlotOptions options) {
  SvgPlot plot(job_case_title(request, result), 900, 300);
  const std::vector<double> t = scaled(result.at("t"), 1.0);
  BladeHistories bending{"Bending", "bending", "h", "mm", {}};
  BladeHistories torsion{"Torsion", "torsion", "alpha", "deg", {}};
  BladeHistories lift{"Lift", "lift", "L", "N/m", {}};
  BladeHistories moment{"Moment", "moment", "M", "N m/m", {}};
  for (const auto& blade : result.at("blades")) {
    bending.blades.push_back(scaled(blade.at("h"), 1000.0));
    torsion.blades.push_back(scaled(blade.at("alpha_deg"), 1.0));
    if (options.forces) {
      lift.blades.push_back(scaled(blade.at("lift"), 1.0));
      moment.blades.push_back(scaled(blade.at("moment"), 1.0));
    }
  }
  std::vector<const BladeHistories*> drawn = {&bending, &torsion};
  if (options.forces) drawn.insert(drawn.end(), {&lift, &moment});
  const bool each = static_cast<int>(bending.blades.size()) <= kMostBladesDrawnEach;
  for (const BladeHistories* dof : drawn) {
    if (each) {
      draw_each_blade(plot, t, *dof);
    } else {
      draw_envelope(plot, t, *dof);
    }
  }
  return plot.render();
}

std::string fit_plot_svg(const nlohmann::json& document) {
  const nlohmann::json& cascade_doc = document.at("cascade");
  const Cascade cascade{radians(cascade_doc.at("stagger_deg").get<double>()),
                        cascade_doc.at("pitch_chord_ratio").get<double>(),
                        cascade_doc.at("elastic_axis").get<double>(),
                        cascade_doc.value("mach", 0.0)};
  const nlohmann::json& settings = document.at("fit");
  const double k_max = settings.at("k_max").get<double>();
  const int samples = settings.at("samples").get<int>();
  const std::optional<int> terms =
      document.contains("terms") ? std::optional<int>(document["terms"].get<int>()) : std::nullopt;
  std::vector<double> k_samples, k_curve;
  for (int i = 0; i < samples; ++i) k_samples.push_back(-k_max + 2.0 * k_max * i / (samples - 1));
  for (int i = 0; i <= 400; ++i) k_curve.push_back(-k_max + 2.0 * k_max * i / 400);

  const nlohmann::json& ibpas = document.at("ibpas");
  std::vector<std::string> words = {
      cascade_words(cascade_doc), "x_ea/c " + number(cascade_doc.at("elastic_axis").get<double>())};
  if (const auto blades = number_at(document, "/blades")) words.push_back("B = " + number(*blades));
  if (settings.value("damped_harmonic", false)) {
    words.push_back("M " + number(cascade.mach) + ", damped-harmonic terms");
  } else if (settings.contains("poles")) {
    const nlohmann::json& poles = settings["poles"];
    words.push_back((poles.is_number() ? number(poles.get<double>()) : poles.get<std::string>()) +
                    " poles");
  }
  SvgPlot plot("Rational fits: " + joined(words), 1200, 260, 2);

  // The fit error of every coefficient at every IBPA, against the tolerance.
  const std::optional<double> tolerance = settings.value("damped_harmonic", false)
                                              ? number_at(document, "/fit/damped_tolerance")
                                              : number_at(document, "/fit/tolerance");
  std::vector<double> ibpa_deg;
  for (const auto& row : ibpas) ibpa_deg.push_back(row.at("ibpa_deg").get<double>());
  for (const char* error : {"max_error", "rms_error"}) {
    PlotPanel& panel = plot.add_panel(
        std::string(error[0] == 'm' ? "Largest" : "RMS") + " fit error against IBPA",
        {"IBPA", "deg"}, {error[0] == 'm' ? "max error / max|C|" : "rms error / max|C|", ""});
    for (int c = 0; c < 4; ++c) {
      std::vector<double> values;
      for (const auto& row : ibpas)
        values.push_back(row.at(kCoefficientNames[c]).at(error).get<double>());
      panel.add_series(kCoefficientNames[c], ibpa_deg, values, SeriesStyle::kLineAndMarkers,
                       kCoefficientColours[c]);
    }
    if (tolerance) {
      panel.add_series("tolerance", {ibpa_deg.front(), ibpa_deg.back()}, {*tolerance, *tolerance},
                       SeriesStyle::kLine, "#7f7f7f");
    }
  }

  // The cascade's coefficients at the samples and the fitted curves, per IBPA drawn.
  const std::vector<std::size_t> drawn = drawn_ibpas(ibpas);
  std::vector<PlotPanel> residuals(4);
  std::vector<PlotPanel> values;
  for (std::size_t l : drawn) {
    const nlohmann::json& row = ibpas[l];
    const double beta_deg = row.at("ibpa_deg").get<double>();
    const auto table =
        coefficient_table(cascade, {radians(beta_deg)}, k_samples, {.terms = terms}).rows;
    const std::vector<double> cut_on = cut_on_frequencies(cascade, radians(beta_deg), k_max);
    for (int c = 0; c < 4; ++c) {
      const RationalFit fit = fit_from_json(
          row.at(kCoefficientNames[c]),
          c % 2 == 0 ? CoefficientForm::bending : CoefficientForm::pitching, "/ibpas");
      std::vector<double> re, im, fit_re, fit_im, residual;
      double largest = 0.0;
      for (const auto& sample : table)
        largest = std::max(largest, std::abs(coefficient(sample.coefficients, c)));
      for (std::size_t i = 0; i < table.size(); ++i) {
        const std::complex<double> value = coefficient(table[i].coefficients, c);
        re.push_back(value.real());
        im.push_back(value.imag());
        const double difference = std::abs(fit(k_samples[i]) - value);
        residual.push_back(largest > 0.0 ? difference / largest : difference);
      }
      for (double k : k_curve) {
        const std::complex<double> value = fit(k);
        fit_re.push_back(value.real());
        fit_im.push_back(value.imag());
      }
      residuals[c].add_series(ibpa_name(beta_deg), k_samples, residual);
      PlotPanel panel{std::string(kCoefficientNames[c]) + " at " + ibpa_name(beta_deg),
                      {"reduced frequency k", ""},
                      {kCoefficientNames[c], ""},
                      {},
                      {},
                      {},
                      std::nullopt};
      panel.add_series("Re (cascade)", k_samples, re, SeriesStyle::kMarkers, "#1f77b4")
          .add_series("Im (cascade)", k_samples, im, SeriesStyle::kMarkers, "#d62728")
          .add_series("Re (fit)", k_curve, fit_re, SeriesStyle::kLine, "#1f77b4")
          .add_series("Im (fit)", k_curve, fit_im, SeriesStyle::kLine, "#d62728");
      for (double k : cut_on) {
        panel.add_guide({PlotGuide::Axis::kX, k, "cut-on", "#2ca02c"});
      }
      values.push_back(std::move(panel));
    }
  }
  for (int c = 0; c < 4; ++c) {
    PlotPanel& panel =
        plot.add_panel(std::string(kCoefficientNames[c]) + " residual |fit - cascade| / max|C|",
                       {"reduced frequency k", ""}, {"residual", ""});
    panel.series = std::move(residuals[c].series);
  }
  for (PlotPanel& panel : values) {
    PlotPanel& drawn_panel = plot.add_panel(panel.title, panel.x_axis, panel.y_axis);
    drawn_panel.series = std::move(panel.series);
    drawn_panel.guides = std::move(panel.guides);
  }
  return plot.render();
}

}  // namespace indicial::service
