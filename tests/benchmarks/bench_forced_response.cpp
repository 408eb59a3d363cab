// Cost of a forced-response sweep: prints medians of process CPU time per frequency point (not a
// test). The reference rotor's 2-pole fit at B = 4; synthetic rotors of B blades (the B = 4 fits
// are not reused: each B is fitted), tuned and with +-5 % torsion mistuning.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

#include "cpu_time.h"
#include "indicial/cascade_fit.h"
#include "indicial/forced_response.h"

using namespace indicial;

int main() {
  const Cascade cascade{30.0 * kPi / 180.0, 1.0, 0.5};
  CascadeFitOptions settings;
  settings.rational.poles = 2;
  const BladeProperties blade{0.8640, 0.000462, 0.0, 394600.0, 211.0};
  const FlowConditions flow{1.225, 75.0, 0.1};
  const EngineOrderForcing forcing{1, 0.0, 50.0, 0.1};
  std::printf("%7s %9s %7s %8s %14s %18s\n", "blades", "rotor", "points", "solves", "sweep [ms]",
              "per solve [us]");
  for (int b : {4, 16, 64}) {
    const RotorAeroModel rotor = fit_rotor(cascade, b, settings);
    for (bool mistuned : {false, true}) {
      std::vector<BladeProperties> blades(b, blade);
      if (mistuned) {
        for (int n = 0; n < b; ++n) blades[n].torsion_stiffness *= n % 2 == 0 ? 1.05 : 0.95;
      }
      ForcedResponseOptions options;
      for (int i = 0; i < 141; ++i) options.frequencies_hz.push_back(90.0 + 35.0 * i / 140);
      ForcedResponse response;
      const double sweep = median_cpu_seconds(b == 64 && mistuned ? 3 : 11, [&] {
        response = forced_response(blades, flow, rotor, forcing, options);
      });
      std::printf("%7d %9s %7zu %8ld %14.2f %18.2f\n", b, mistuned ? "mistuned" : "tuned",
                  options.frequencies_hz.size(), response.solves, 1e3 * sweep,
                  1e6 * sweep / response.solves);
    }
  }
}
