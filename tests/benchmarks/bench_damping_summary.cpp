// Cost of a job's damping summary and stability verdict against its march: prints medians of
// process CPU time (not a test). The march is 4000 steps over 0.1 s, blade 0 displaced 2 mm.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

#include "../engine/aero_test_models.h"
#include "cpu_time.h"
#include "damping_summary.h"
#include "indicial/march.h"
#include "indicial/stability.h"

using namespace indicial;
using namespace indicial::test;

int main() {
  std::printf("%5s %12s %14s %14s %8s %14s\n", "B", "march [ms]", "summary [ms]", "dense eig [ms]",
              "krylov", "|dl|/|l| dense");
  for (int blades : {4, 16, 32, 64, 128}) {
    service::JobRequest job;
    job.rotor.blades = blades;
    job.rotor.aerodynamics = rotor_model(blades, synthetic_model);
    job.flow = reference_flow();
    job.structure = scattered_rotor(blades);
    job.initial.h.assign(blades, 0.0);
    job.initial.h[0] = 0.002;
    job.settings.steps = 4000;
    job.settings.end_time = 0.1;
    MarchResult result;
    const int repeats = blades <= 32 ? 11 : 5;
    const double march_seconds = median_cpu_seconds(repeats, [&] {
      result = march(job.structure, job.flow, job.rotor.aerodynamics, job.initial, job.settings);
    });
    const double summary_seconds =
        median_cpu_seconds(repeats, [&] { service::damping_report(job, result.histories); });
    const LeastDampedModes search =
        least_damped_modes(job.structure, job.flow, job.rotor.aerodynamics);
    // The dense eigen-solve of every mode (the independent reference), once, up to B = 64.
    double dense_seconds = 0.0, difference = 0.0;
    if (blades <= 64) {
      std::vector<AeroelasticMode> dense;
      dense_seconds = median_cpu_seconds(
          1, [&] { dense = rotor_modes(job.structure, job.flow, job.rotor.aerodynamics); });
      const auto least = std::min_element(dense.begin(), dense.end(), [](auto& a, auto& b) {
        return a.damping_ratio < b.damping_ratio;
      });
      difference = std::abs(least->eigenvalue - search.modes.front().mode.eigenvalue) /
                   std::abs(least->eigenvalue);
    }
    std::printf("%5d %12.1f %14.1f %14.1f %8d %14.1e\n", blades, 1e3 * march_seconds,
                1e3 * summary_seconds, 1e3 * dense_seconds, search.krylov_dimension, difference);
  }
}
