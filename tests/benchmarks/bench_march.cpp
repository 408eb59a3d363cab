// Time-marching speed: prints wall-clock figures of the RK4 step loop (not a test).
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <vector>

#include "../engine/aero_test_models.h"
#include "indicial/march.h"
#include "indicial/stability.h"

using namespace indicial;
using namespace indicial::test;

namespace {

std::vector<BladeProperties> rotor(int blades, bool stiffness_mistuned, bool mass_mistuned) {
  std::vector<BladeProperties> result(blades, reference_blade());
  for (int n = 0; n < blades; ++n) {
    const double spread = 0.02 * ((n * 37) % 11 - 5) / 5.0;  // +-2% pattern
    if (stiffness_mistuned) result[n].torsion_stiffness *= 1.0 + spread;
    if (mass_mistuned) result[n].mass *= 1.0 + spread;
  }
  return result;
}

struct Timing {
  MarchResult result;
  double cpu_seconds = 0.0;  // process CPU time of the whole call (setup included)
};

// Best of `repeats` runs. Wall-clock (march_seconds) suffers on a loaded machine; CPU time less.
Timing timed(const std::vector<BladeProperties>& blades, const RotorAeroModel& model,
             const MarchSettings& settings, int repeats) {
  InitialConditions initial;
  initial.h.assign(blades.size(), 0.0);
  initial.h[0] = 0.002;
  Timing best;
  for (int r = 0; r < repeats; ++r) {
    const std::clock_t start = std::clock();
    MarchResult result = march(blades, reference_flow(), model, initial, settings);
    const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    if (r == 0 || cpu < best.cpu_seconds) best = {std::move(result), cpu};
  }
  return best;
}

void report(const char* name, const Timing& timing) {
  const MarchResult& result = timing.result;
  std::printf(
      "%-50s %7d steps  wall %9.3f ms  cpu %9.3f ms  %8.1f ns/step (cpu)  "
      "mass iterations mean %.2f max %d\n",
      name, result.steps, 1e3 * result.march_seconds, 1e3 * timing.cpu_seconds,
      1e9 * timing.cpu_seconds / result.steps, result.mass_iterations_mean,
      result.mass_iterations_max);
}

}  // namespace

int main() {
  const RotorAeroModel four = rotor_model(4, synthetic_model);
  MarchSettings settings;
  settings.steps = 4000;
  settings.end_time = 0.1;
  report("B=4 recursive, tuned", timed(rotor(4, false, false), four, settings, 20));
  report("B=4 recursive, stiffness mistuned", timed(rotor(4, true, false), four, settings, 20));
  report("B=4 recursive, mass mistuned", timed(rotor(4, true, true), four, settings, 20));
  settings.steps = 40000;
  report("B=4 recursive, stiffness mistuned, steps x10",
         timed(rotor(4, true, false), four, settings, 5));
  settings.steps = 4000;
  settings.convolution = MarchSettings::Convolution::direct;
  report("B=4 direct unbounded, stiffness mistuned",
         timed(rotor(4, true, false), four, settings, 3));
  settings.history_steps = 400;
  report("B=4 direct, 400-step history", timed(rotor(4, true, false), four, settings, 3));

  const RotorAeroModel large = rotor_model(128, synthetic_model);
  MarchSettings long_run;
  long_run.steps = 100000;
  long_run.end_time = 1.0;
  long_run.output_every = 10;
  report("B=128 recursive, tuned, 1e5 steps", timed(rotor(128, false, false), large, long_run, 1));
  report("B=128 recursive, stiffness mistuned, 1e5 steps",
         timed(rotor(128, true, false), large, long_run, 1));
  report("B=128 recursive, mass mistuned, 1e5 steps",
         timed(rotor(128, true, true), large, long_run, 1));
  long_run.output_every = 1;
  report("B=128 recursive, stiffness mistuned, every step out",
         timed(rotor(128, true, false), large, long_run, 1));
  return 0;
}
