// Times full coefficient tables: B IBPAs x 101 reduced frequencies on [-10, 10] (four coefficients
// each), reference cascade (stagger 30 deg, s/c 1; docs/results.md), one thread. Prints the median
// of several repeats.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "cpu_time.h"
#include "indicial/coefficient_envelope.h"
#include "indicial/coefficients.h"

namespace {

// The median CPU time of `repeats` tables (CPU time, so that other load does not count).
double median_milliseconds(int repeats, const indicial::Cascade& cascade, int blades,
                           const std::vector<double>& frequencies) {
  return median_thread_cpu_milliseconds(repeats, [&] {
    indicial::coefficient_table(cascade, indicial::rotor_ibpas(blades), frequencies);
  });
}

}  // namespace

int main() {
  std::vector<double> frequencies;
  for (int i = 0; i < 101; ++i) frequencies.push_back(-10.0 + 0.2 * i);
  const indicial::Cascade reference{30.0 * indicial::kPi / 180.0, 1.0, 0.5};
  const indicial::Cascade tight{60.0 * indicial::kPi / 180.0, 0.5, 0.5};
  std::printf("coefficient tables, 101 frequencies on [-10, 10], median CPU time of repeats\n");
  std::printf("  reference cascade (terms %d), B = 4:  %8.2f ms\n",
              indicial::initial_galerkin_terms(reference),
              median_milliseconds(21, reference, 4, frequencies));
  std::printf("  reference cascade (terms %d), B = 64: %8.2f ms\n",
              indicial::initial_galerkin_terms(reference),
              median_milliseconds(5, reference, 64, frequencies));
  std::printf("  s/c 0.5, stagger 60 (terms %d), B = 4:  %8.2f ms\n",
              indicial::initial_galerkin_terms(tight),
              median_milliseconds(11, tight, 4, frequencies));
  return 0;
}
