// Line charts as standalone SVG documents: panels in a grid of one or more columns, each with a
// title, labelled axes with 1-2-5 ticks, named series in distinct colours and a legend, and
// labelled guide lines and marked points. The canvas grows to hold every title and legend: none
// is clipped.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace indicial::service {

enum class SeriesStyle {
  kLine,            // a polyline through the points (broken at non-finite values)
  kMarkers,         // a dot at each point
  kLineAndMarkers,  // both
};

// A series without points is an entry of the legend alone; one without a name has no entry.
struct PlotSeries {
  std::string name;  // shown in the legend
  std::vector<double> x;
  std::vector<double> y;  // as many values as x; non-finite points are skipped
  SeriesStyle style = SeriesStyle::kLine;
  std::string colour;  // a CSS colour; "" takes the next colour of the palette
  std::string dash;    // an SVG stroke-dasharray such as "6 4"; "" draws solid lines
};

// A dashed line across the plot at one value of x (vertical) or of y (horizontal), labelled
// inside the plot area at its top or left end.
struct PlotGuide {
  enum class Axis { kX, kY };
  Axis axis = Axis::kY;
  double value = 0.0;
  std::string label;
  std::string colour = "#555";
};

// A point drawn as a ringed dot and labelled beside it, inside the plot area. Its group carries
// the class `name` and the point's data coordinates as data-x and data-y.
struct PlotMarker {
  double x = 0.0, y = 0.0;
  std::string label;
  std::string name;  // e.g. "flutter-point"
  std::string colour = "#000";
};

struct PlotAxis {
  std::string label;  // what is plotted, e.g. "torsion alpha"
  std::string unit;   // e.g. "deg"; shown as "torsion alpha [deg]"; "" when dimensionless
};

struct PlotPanel {
  std::string title;
  PlotAxis x_axis;
  PlotAxis y_axis;
  std::vector<PlotSeries> series;
  std::vector<PlotGuide> guides;    // the axes' ranges include their values
  std::vector<PlotMarker> markers;  // the axes' ranges include their points
  // The y axis covers this range instead of the data's; lines beyond it are clipped.
  std::optional<std::pair<double, double>> y_limits;

  PlotPanel& add_series(std::string name, std::vector<double> x, std::vector<double> y,
                        SeriesStyle style = SeriesStyle::kLine, std::string colour = "",
                        std::string dash = "");
  PlotPanel& add_guide(PlotGuide guide);
  PlotPanel& add_marker(PlotMarker marker);
};

// Axis ticks at the multiples of a step of 1, 2 or 5 times a power of ten.
struct AxisTicks {
  double step = 1.0;
  std::vector<double> values;  // increasing; the first <= low and the last >= high
};

// Ticks covering [low, high] at the 1-2-5 step nearest (high - low) / target. An empty range
// is widened around its value; non-finite bounds give the ticks of [0, 1].
AxisTicks nice_ticks(double low, double high, int target = 5);

// `text` with &, <, >, " and ' replaced by entities and control characters by spaces.
std::string escape_xml(std::string_view text);

class SvgPlot {
 public:
  // `width` and `panel_height` in px; the panels fill `columns` columns, row by row. The picture
  // is at least width x (title + rows * panel_height), wider where a legend or title needs it.
  explicit SvgPlot(std::string title = "", int width = 800, int panel_height = 280,
                   int columns = 1);

  // A new panel below the others; the reference stays valid while the plot lives.
  PlotPanel& add_panel(std::string title, PlotAxis x_axis, PlotAxis y_axis);

  // The standalone SVG document (starts with "<svg").
  std::string render() const;

 private:
  std::string title_;
  int width_;
  int panel_height_;
  int columns_;
  std::deque<PlotPanel> panels_;
};

}  // namespace indicial::service
