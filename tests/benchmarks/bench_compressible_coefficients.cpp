// Times full coefficient tables at M = 0.5 against M = 0: B = 4 IBPAs x 101 reduced frequencies
// on [-10, 10] (four coefficients each), reference cascade (stagger 30 deg, s/c 1), one thread.
// Prints the median CPU time of several repeats and the ratio.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "cpu_time.h"
#include "indicial/coefficient_envelope.h"
#include "indicial/coefficients.h"

namespace {

double median_milliseconds(int repeats, const indicial::Cascade& cascade,
                           const std::vector<double>& frequencies) {
  return median_thread_cpu_milliseconds(repeats, [&] {
    indicial::coefficient_table(cascade, indicial::rotor_ibpas(4), frequencies);
  });
}

}  // namespace

int main() {
  std::vector<double> frequencies;
  for (int i = 0; i < 101; ++i) frequencies.push_back(-10.0 + 0.2 * i);
  indicial::Cascade cascade{30.0 * indicial::kPi / 180.0, 1.0, 0.5};
  const double incompressible = median_milliseconds(11, cascade, frequencies);
  cascade.mach = 0.5;
  const double compressible = median_milliseconds(3, cascade, frequencies);
  std::printf("coefficient tables, B = 4 x 101 frequencies on [-10, 10], median CPU time\n");
  std::printf("  M = 0   (terms %d): %10.2f ms\n", indicial::initial_galerkin_terms(cascade),
              incompressible);
  std::printf("  M = 0.5 (terms %d): %10.2f ms  (%.1f x)\n",
              indicial::initial_galerkin_terms(cascade), compressible,
              compressible / incompressible);
  return 0;
}
