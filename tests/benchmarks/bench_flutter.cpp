// Cost of a flutter sweep of the reference rotor: prints medians of process CPU time (not a
// test). The sweep is 20..400 m/s at 39 velocities, the fit 2 poles per coefficient.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

#include "cpu_time.h"
#include "indicial/cascade_fit.h"
#include "indicial/flutter.h"

using namespace indicial;

int main() {
  const Cascade cascade{30.0 * kPi / 180.0, 1.0, 0.5};
  CascadeFitOptions settings;
  settings.rational.poles = 2;
  const RotorAeroModel rotor = fit_rotor(cascade, 4, settings);
  const BladeProperties blade{0.8640, 0.000462, 0.0, 394600.0, 211.0};
  std::printf("%6s %10s %12s %16s %18s\n", "points", "solves", "sweep [ms]", "per point [ms]",
              "with check [ms]");
  for (int points : {10, 39, 100, 400}) {
    FlutterOptions options;
    options.density = 1.225;
    options.chord = 0.1;
    options.fit_k_max = settings.k_max;
    for (int i = 0; i < points; ++i) options.velocities.push_back(20.0 + 380.0 * i / (points - 1));
    FlutterAnalysis analysis;
    const double sweep =
        median_cpu_seconds(11, [&] { analysis = flutter_analysis(blade, rotor, options); });
    const double checked = median_cpu_seconds(11, [&] {
      analysis = flutter_analysis(blade, rotor, options, FlutterCheckInput{cascade, {}});
    });
    std::printf("%6d %10d %12.2f %16.3f %18.2f\n", points, analysis.eigen_solves, 1e3 * sweep,
                1e3 * sweep / points, 1e3 * checked);
  }
}
