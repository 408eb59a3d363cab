// Cost and result of structural coupling between blades on a mistuned B = 24 rotor: the
// least-damped modes by shift-invert search against the dense eigen-solve, and a 4000-step march
// (uniform coupling per wave, mistuned coupling in blade space), with and without coupling.
// Prints medians of process CPU time (not a test).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

#include "../engine/aero_test_models.h"
#include "cpu_time.h"
#include "indicial/interblade_coupling.h"
#include "indicial/march.h"
#include "indicial/stability.h"

using namespace indicial;
using namespace indicial::test;

int main() {
  const int blades = 24;
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  const auto rotor = scattered_rotor(blades);
  const BladeProperties blade = reference_blade();
  InterbladeCoupling uniform, mistuned;
  uniform.bending_stiffness = {0.1 * blade.bending_stiffness};
  uniform.torsion_stiffness = {0.1 * blade.torsion_stiffness};
  for (int n = 0; n < blades; ++n) {
    const double scatter = 1.0 + 0.2 * ((n * 29) % 9 - 4) / 4.0;  // +-20 % per interface
    mistuned.bending_stiffness.push_back(0.1 * blade.bending_stiffness * scatter);
    mistuned.torsion_stiffness.push_back(0.1 * blade.torsion_stiffness * scatter);
  }
  mistuned.bending_damping = {2.0};
  InitialConditions start;
  start.h.assign(blades, 0.0);
  start.h[0] = 0.002;
  MarchOptions options;
  options.steps = 4000;
  options.end_time = 0.1;
  std::printf("B = %d, mistuned blades (+-5 %% stiffness)\n", blades);
  std::printf("%-22s %10s %10s %8s %12s %12s %10s %10s\n", "coupling", "search[ms]", "dense[ms]",
              "krylov", "f_least[Hz]", "zeta_least", "|dl|/|l|", "march[ms]");
  const struct {
    const char* name;
    InterbladeCoupling coupling;
  } cases[] = {{"none", {}}, {"uniform shroud", uniform}, {"mistuned shroud +-20%", mistuned}};
  for (const auto& c : cases) {
    LeastDampedModes search;
    const double search_seconds = median_cpu_seconds(5, [&] {
      search = least_damped_modes(rotor, reference_flow(), model, true, 8, 0, c.coupling);
    });
    std::vector<AeroelasticMode> dense;
    const double dense_seconds = median_cpu_seconds(
        1, [&] { dense = rotor_modes(rotor, reference_flow(), model, true, c.coupling); });
    const auto least = std::min_element(dense.begin(), dense.end(), [](auto& a, auto& b) {
      return a.damping_ratio < b.damping_ratio;
    });
    const double gap = std::abs(least->eigenvalue - search.modes.front().mode.eigenvalue) /
                       std::abs(least->eigenvalue);
    const double march_seconds = median_cpu_seconds(
        5, [&] { march(rotor, reference_flow(), model, start, options, {}, nullptr, c.coupling); });
    std::printf("%-22s %10.1f %10.1f %8d %12.2f %12.5f %10.1e %10.1f\n", c.name,
                1e3 * search_seconds, 1e3 * dense_seconds, search.krylov_dimension,
                least->frequency_hz, least->damping_ratio, gap, 1e3 * march_seconds);
  }
}
