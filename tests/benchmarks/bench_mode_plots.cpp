// Cost and size of the V-g / V-f picture of a flutter sweep against the sweep itself: prints
// medians of process CPU time (not a test). The reference rotor's sweep 20..400 m/s with 4 and
// 36 blades (one curve per IBPA and mode, and the critical IBPA with envelopes).
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "cpu_time.h"
#include "flutter_request.h"
#include "mode_plots.h"

int main() {
  std::ifstream file(std::string(INDICIAL_SOURCE_DIR) + "/clients/examples/flutter_reference.json");
  const nlohmann::json example = nlohmann::json::parse(file);
  const indicial::service::Limits limits;
  std::printf("%6s %7s %12s %12s %12s\n", "blades", "points", "sweep [ms]", "svg [ms]", "svg [kB]");
  for (int blades : {4, 36}) {
    for (int points : {39, 400}) {
      nlohmann::json request = example;
      request["blades"] = blades;
      request["velocity"]["points"] = points;
      nlohmann::json sweep;
      const double analysis = median_cpu_seconds(
          5, [&] { sweep = indicial::service::flutter_document(request, limits, nullptr); });
      std::string svg;
      const double picture = median_cpu_seconds(
          11, [&] { svg = indicial::service::flutter_plot_svg(sweep, request); });
      std::printf("%6d %7d %12.2f %12.3f %12.1f\n", blades, points, 1e3 * analysis, 1e3 * picture,
                  svg.size() / 1e3);
    }
  }
}
