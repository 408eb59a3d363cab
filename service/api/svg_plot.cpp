#include "svg_plot.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace indicial::service {
namespace {

constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr int kTitleHeight = 34;   // px above the panels when the plot has a title
constexpr int kMarginLeft = 78;    // y tick labels and the y axis label
constexpr int kMarginRight = 170;  // the legend
constexpr int kMarginTop = 30;     // the panel title
constexpr int kMarginBottom = 46;  // x tick labels and the x axis label

std::string format(const char* pattern, double value, int precision = 0) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, precision, value);
  return buffer;
}

// A pixel coordinate, to 0.1 px.
std::string px(double value) { return format("%.*f", value, 1); }

// A tick value with as many digits as its step needs: "0.25", "1500", "1.25e+07".
std::string tick_label(double value, double step) {
  if (value == 0.0) return "0";
  const int step_exponent = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  const double magnitude = std::max(std::abs(value), step);
  if (magnitude >= 1e6 || step < 1e-4) {
    const int value_exponent = static_cast<int>(std::floor(std::log10(magnitude) + 1e-9));
    return format("%.*e", value, std::max(0, value_exponent - step_exponent));
  }
  return format("%.*f", value, std::max(0, -step_exponent));
}

std::string axis_title(const PlotAxis& axis) {
  return axis.unit.empty() ? axis.label : axis.label + " [" + axis.unit + "]";
}

// The smallest and largest finite values of x (or y) over every series, guide and marker of the
// panel, or [0, 1].
std::pair<double, double> finite_range(const PlotPanel& panel, bool use_x) {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  const auto include = [&](double v) {
    if (!std::isfinite(v)) return;
    low = std::min(low, v);
    high = std::max(high, v);
  };
  for (const PlotSeries& s : panel.series) {
    const std::size_t count = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < count; ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) include(use_x ? s.x[i] : s.y[i]);
    }
  }
  for (const PlotGuide& guide : panel.guides) {
    if ((guide.axis == PlotGuide::Axis::kX) == use_x) include(guide.value);
  }
  for (const PlotMarker& marker : panel.markers) {
    if (std::isfinite(marker.x) && std::isfinite(marker.y)) include(use_x ? marker.x : marker.y);
  }
  if (low > high) return {0.0, 1.0};
  return {low, high};
}

// Maps data values linearly onto [pixel_low, pixel_high].
struct Scale {
  double low, high, pixel_low, pixel_high;
  double operator()(double v) const {
    return pixel_low + (v - low) / (high - low) * (pixel_high - pixel_low);
  }
};

// An estimate of the width of `text` in px that errs wide for the sans-serif fonts a renderer
// falls back to (Helvetica, Arial, DejaVu Sans): em fractions by the shape of each character.
double text_width(std::string_view text, double font_size, bool bold = false) {
  double ems = 0.0;
  for (unsigned char c : text) {
    if ((c & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte: the same character
    if (std::string_view(" .,:;'!|ijlIft()[]").find(static_cast<char>(c)) !=
        std::string_view::npos) {
      ems += 0.4;
    } else if (std::isupper(c) || c == 'm' || c == 'w' || c >= 0x80) {
      ems += 0.82;
    } else {
      ems += 0.64;
    }
  }
  return ems * font_size * (bold ? 1.12 : 1.0);
}

// Where a panel's legend goes: entries in columns down the right margin of its cell.
struct LegendLayout {
  int rows = 1;               // entries per column
  double column_width = 0.0;  // px: the sample line and the longest name
  double width = 0.0;         // px: the whole legend with its padding
};

constexpr double kLegendRow = 18.0;  // px between legend entries

LegendLayout legend_layout(const PlotPanel& panel, int panel_height) {
  LegendLayout layout;
  layout.rows = std::max(1, (panel_height - kMarginTop - 20) / static_cast<int>(kLegendRow) + 1);
  double longest = 0.0;
  int entries = 0;
  for (const PlotSeries& series : panel.series) {
    if (series.name.empty()) continue;
    longest = std::max(longest, text_width(series.name, 12));
    ++entries;
  }
  layout.column_width = 28.0 + longest + 12.0;
  const int columns = (entries + layout.rows - 1) / layout.rows;
  layout.width = 14.0 + columns * layout.column_width;
  return layout;
}

constexpr double kLabelGap = 6.0;  // px between a guide or marker and its label

std::string dash_attribute(const std::string& dash) {
  return dash.empty() ? "" : " stroke-dasharray=\"" + escape_xml(dash) + "\"";
}

// A value written so that it reads back as the same double.
std::string exact(double value) { return format("%.*g", value, 17); }

// A label at (x, y) in plot px, haloed in white, kept inside the plot area: anchored at its
// start, or at its end when it would run past the right edge.
void render_label(const std::string& text, double x, double y, double gap, const Scale& sx,
                  const std::string& colour, std::string& svg) {
  const double width = text_width(text, 12);
  const double right = std::max(sx.pixel_low, sx.pixel_high);
  const bool fits_right = x + gap + width <= right;
  svg += "<text x=\"" + px(fits_right ? x + gap : x - gap) + "\" y=\"" + px(y) + "\"" +
         (fits_right ? "" : " text-anchor=\"end\"") + " fill=\"" + escape_xml(colour) +
         "\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">" + escape_xml(text) +
         "</text>\n";
}

void render_guide(const PlotGuide& guide, const Scale& sx, const Scale& sy, std::string& svg) {
  const bool vertical = guide.axis == PlotGuide::Axis::kX;
  const double at = vertical ? sx(guide.value) : sy(guide.value);
  svg += "<line x1=\"" + px(vertical ? at : sx.pixel_low) + "\" y1=\"" +
         px(vertical ? sy.pixel_low : at) + "\" x2=\"" + px(vertical ? at : sx.pixel_high) +
         "\" y2=\"" + px(vertical ? sy.pixel_high : at) + "\" stroke=\"" +
         escape_xml(guide.colour) + "\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"/>\n";
}

// A vertical guide's label near the top of the plot, the `row`-th of them one line lower; a
// horizontal guide's just above its line (below it at the top of the plot), at the left for
// even rows and at the right for odd ones.
void render_guide_label(const PlotGuide& guide, const Scale& sx, const Scale& sy, int row,
                        std::string& svg) {
  if (guide.label.empty()) return;
  const double top = sy.pixel_high;
  if (guide.axis == PlotGuide::Axis::kX) {
    render_label(guide.label, sx(guide.value), top + 14 + 15 * row, 4, sx, guide.colour, svg);
    return;
  }
  const double y = sy(guide.value);
  render_label(guide.label, row % 2 == 0 ? sx.pixel_low : sx.pixel_high,
               y - 5 < top + 12 ? y + 15 : y - 5, 6, sx, guide.colour, svg);
}

void render_marker(const PlotMarker& marker, const Scale& sx, const Scale& sy, std::string& svg) {
  if (!std::isfinite(marker.x) || !std::isfinite(marker.y)) return;
  const double x = sx(marker.x), y = sy(marker.y);
  svg += "<g class=\"" + escape_xml(marker.name) + "\" data-x=\"" + exact(marker.x) +
         "\" data-y=\"" + exact(marker.y) + "\">\n<circle cx=\"" + px(x) + "\" cy=\"" + px(y) +
         "\" r=\"5\" fill=\"" + escape_xml(marker.colour) +
         "\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
  if (!marker.label.empty()) {
    const double top = sy.pixel_high;
    render_label(marker.label, x, y - kLabelGap - 2 < top + 12 ? y + 16 : y - kLabelGap - 2,
                 kLabelGap + 2, sx, marker.colour, svg);
  }
  svg += "</g>\n";
}

// A panel's place on the canvas, in px.
struct Cell {
  double x, y, width, height;
  double legend_width;  // the right margin, shared by every panel of the plot
};

void render_panel(const PlotPanel& panel, int index, const Cell& cell, std::string& svg) {
  const double left = cell.x + kMarginLeft;
  const double right = cell.x + cell.width - cell.legend_width;
  const double top = cell.y;
  const double plot_top = top + kMarginTop;
  const double bottom = top + cell.height - kMarginBottom;
  const auto [x_min, x_max] = finite_range(panel, true);
  const auto [y_min, y_max] = panel.y_limits.value_or(finite_range(panel, false));
  const AxisTicks x_ticks = nice_ticks(x_min, x_max, 8);
  const AxisTicks y_ticks = nice_ticks(y_min, y_max, 5);
  const Scale sx{x_ticks.values.front(), x_ticks.values.back(), left, right};
  const Scale sy{y_ticks.values.front(), y_ticks.values.back(), bottom, plot_top};
  const std::string clip = "panel" + std::to_string(index);
  svg += "<g>\n<text x=\"" + px((left + right) / 2) + "\" y=\"" + px(top + 20) +
         "\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">" +
         escape_xml(panel.title) + "</text>\n";
  svg += "<clipPath id=\"" + clip + "\"><rect x=\"" + px(left) + "\" y=\"" + px(plot_top) +
         "\" width=\"" + px(right - left) + "\" height=\"" + px(bottom - plot_top) +
         "\"/></clipPath>\n";
  for (double tick : x_ticks.values) {
    const std::string x = px(sx(tick));
    svg += "<line x1=\"" + x + "\" y1=\"" + px(plot_top) + "\" x2=\"" + x + "\" y2=\"" +
           px(bottom) + "\" stroke=\"#e0e0e0\"/>\n";
    svg += "<text x=\"" + x + "\" y=\"" + px(bottom + 16) + "\" text-anchor=\"middle\">" +
           tick_label(tick, x_ticks.step) + "</text>\n";
  }
  for (double tick : y_ticks.values) {
    const std::string y = px(sy(tick));
    svg += "<line x1=\"" + px(left) + "\" y1=\"" + y + "\" x2=\"" + px(right) + "\" y2=\"" + y +
           "\" stroke=\"#e0e0e0\"/>\n";
    svg += "<text x=\"" + px(left - 6) + "\" y=\"" + px(sy(tick) + 4) + "\" text-anchor=\"end\">" +
           tick_label(tick, y_ticks.step) + "</text>\n";
  }
  svg += "<rect x=\"" + px(left) + "\" y=\"" + px(plot_top) + "\" width=\"" + px(right - left) +
         "\" height=\"" + px(bottom - plot_top) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  svg += "<text x=\"" + px((left + right) / 2) + "\" y=\"" + px(bottom + 36) +
         "\" text-anchor=\"middle\">" + escape_xml(axis_title(panel.x_axis)) + "</text>\n";
  svg += "<text transform=\"translate(" + px(cell.x + 16) + "," + px((plot_top + bottom) / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + escape_xml(axis_title(panel.y_axis)) +
         "</text>\n";

  svg += "<g clip-path=\"url(#" + clip + ")\">\n";
  for (const PlotGuide& guide : panel.guides) render_guide(guide, sx, sy, svg);
  std::vector<std::string> colours;
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const PlotSeries& series = panel.series[s];
    const std::string colour =
        series.colour.empty() ? kPalette[s % std::size(kPalette)] : escape_xml(series.colour);
    colours.push_back(colour);
    const std::string dash = dash_attribute(series.dash);
    const bool line = series.style != SeriesStyle::kMarkers;
    const bool markers = series.style != SeriesStyle::kLine;
    std::string points;
    int segment_points = 0;
    const auto flush = [&] {
      if (line && segment_points >= 2) {
        svg += "<polyline fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"" + dash +
               " stroke-linejoin=\"round\" points=\"" + points + "\"/>\n";
      }
      points.clear();
      segment_points = 0;
    };
    const std::size_t count = std::min(series.x.size(), series.y.size());
    for (std::size_t i = 0; i < count; ++i) {
      if (!std::isfinite(series.x[i]) || !std::isfinite(series.y[i])) {
        flush();
        continue;
      }
      const std::string x = px(sx(series.x[i]));
      const std::string y = px(sy(series.y[i]));
      points += (points.empty() ? "" : " ") + x + "," + y;
      ++segment_points;
      if (markers) {
        svg += "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"3\" fill=\"" + colour + "\"/>\n";
      }
    }
    flush();
  }
  svg += "</g>\n";
  int rows[2] = {0, 0};  // labels of vertical and of horizontal guides so far
  for (const PlotGuide& guide : panel.guides) {
    render_guide_label(guide, sx, sy, rows[guide.axis == PlotGuide::Axis::kX ? 0 : 1]++, svg);
  }
  for (const PlotMarker& marker : panel.markers) render_marker(marker, sx, sy, svg);

  const LegendLayout legend = legend_layout(panel, static_cast<int>(cell.height));
  int entry = 0;
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    if (panel.series[s].name.empty()) continue;
    const int row = entry % legend.rows, column = entry / legend.rows;
    ++entry;
    const double y = plot_top + 12 + kLegendRow * row;
    const double x = right + 14 + legend.column_width * column;
    if (panel.series[s].style != SeriesStyle::kMarkers) {
      svg += "<line x1=\"" + px(x) + "\" y1=\"" + px(y) + "\" x2=\"" + px(x + 22) + "\" y2=\"" +
             px(y) + "\" stroke=\"" + colours[s] + "\" stroke-width=\"2\"" +
             dash_attribute(panel.series[s].dash) + "/>\n";
    }
    if (panel.series[s].style != SeriesStyle::kLine) {
      svg += "<circle cx=\"" + px(x + 11) + "\" cy=\"" + px(y) + "\" r=\"3\" fill=\"" + colours[s] +
             "\"/>\n";
    }
    svg += "<text x=\"" + px(x + 28) + "\" y=\"" + px(y + 4) + "\">" +
           escape_xml(panel.series[s].name) + "</text>\n";
  }
  svg += "</g>\n";
}

}  // namespace

PlotPanel& PlotPanel::add_series(std::string name, std::vector<double> x, std::vector<double> y,
                                 SeriesStyle style, std::string colour, std::string dash) {
  series.push_back(
      {std::move(name), std::move(x), std::move(y), style, std::move(colour), std::move(dash)});
  return *this;
}

PlotPanel& PlotPanel::add_guide(PlotGuide guide) {
  guides.push_back(std::move(guide));
  return *this;
}

PlotPanel& PlotPanel::add_marker(PlotMarker marker) {
  markers.push_back(std::move(marker));
  return *this;
}

// Step = 1, 2 or 5 x 10^k nearest to (high - low) / target (Heckbert's nice numbers).
AxisTicks nice_ticks(double low, double high, int target) {
  if (!std::isfinite(low) || !std::isfinite(high)) {
    low = 0.0;
    high = 1.0;
  }
  if (low > high) std::swap(low, high);
  if (high - low <= 1e-12 * std::max(std::abs(low), std::abs(high))) {
    const double half_width = low == 0.0 ? 1.0 : 0.1 * std::abs(low);
    low -= half_width;
    high += half_width;
  }
  const double raw_step = (high - low) / std::max(target, 1);
  const int exponent = static_cast<int>(std::floor(std::log10(raw_step)));
  const double fraction = raw_step / std::pow(10.0, exponent);
  const double mantissa = fraction < 1.5 ? 1.0 : fraction < 3.0 ? 2.0 : fraction < 7.0 ? 5.0 : 10.0;
  // k * mantissa * 10^exponent, divided rather than multiplied by a power of ten when the
  // exponent is negative, is the double nearest the decimal tick (3 * 0.1 is not 0.3).
  const double power = std::pow(10.0, std::abs(exponent));
  const auto tick = [&](double k) {
    return exponent < 0 ? k * mantissa / power : k * mantissa * power;
  };
  AxisTicks ticks;
  ticks.step = tick(1.0);
  const double first = std::floor(low / ticks.step + 1e-10);
  const double last = std::ceil(high / ticks.step - 1e-10);
  for (double k = first; k <= last + 0.5; k += 1.0)
    ticks.values.push_back(k == 0.0 ? 0.0 : tick(k));
  return ticks;
}

std::string escape_xml(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&apos;";
        break;
      default:
        const bool control = static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n';
        escaped += control ? ' ' : c;
    }
  }
  return escaped;
}

SvgPlot::SvgPlot(std::string title, int width, int panel_height, int columns)
    : title_(std::move(title)),
      width_(width),
      panel_height_(panel_height),
      columns_(std::max(1, columns)) {}

PlotPanel& SvgPlot::add_panel(std::string title, PlotAxis x_axis, PlotAxis y_axis) {
  panels_.push_back(
      {std::move(title), std::move(x_axis), std::move(y_axis), {}, {}, {}, std::nullopt});
  return panels_.back();
}

std::string SvgPlot::render() const {
  // The right margin holds the widest legend; a cell is wide enough for its panel's title and
  // axis title beside the margins, and the canvas for the plot's title.
  double legend_width = kMarginRight;
  double cell_width = static_cast<double>(width_) / columns_;
  for (const PlotPanel& panel : panels_) {
    legend_width = std::max(legend_width, legend_layout(panel, panel_height_).width);
  }
  cell_width += legend_width - kMarginRight;
  for (const PlotPanel& panel : panels_) {
    const double text =
        std::max(text_width(panel.title, 14, true), text_width(axis_title(panel.x_axis), 12));
    cell_width = std::max(cell_width, kMarginLeft + legend_width + text + 8.0);
  }
  const int title_height = title_.empty() ? 0 : kTitleHeight;
  const int rows = (static_cast<int>(panels_.size()) + columns_ - 1) / columns_;
  const int width = static_cast<int>(std::ceil(
      std::max(cell_width * columns_, title_.empty() ? 0.0 : text_width(title_, 16, true) + 24)));
  const int height = title_height + panel_height_ * rows;
  const std::string w = std::to_string(width);
  const std::string h = std::to_string(height);
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
                    "\" viewBox=\"0 0 " + w + " " + h +
                    "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!title_.empty()) {
    svg += "<text x=\"" + px(width / 2.0) +
           "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">" +
           escape_xml(title_) + "</text>\n";
  }
  for (std::size_t p = 0; p < panels_.size(); ++p) {
    const int row = static_cast<int>(p) / columns_, column = static_cast<int>(p) % columns_;
    const Cell cell{cell_width * column, static_cast<double>(title_height + panel_height_ * row),
                    cell_width, static_cast<double>(panel_height_), legend_width};
    render_panel(panels_[p], static_cast<int>(p), cell, svg);
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace indicial::service
