#include <cmath>
#include <random>
#include <stdexcept>

#include "indicial/cascade.h"
#include "indicial/mistuning_sweep.h"

namespace indicial {
namespace {

// A uniform deviate in (0, 1): the top 53 bits of the generator's word, centred in their cell.
double open_unit_interval(std::mt19937_64& generator) {
  return (static_cast<double>(generator() >> 11) + 0.5) * 0x1.0p-53;
}

// A standard normal deviate by the Box-Muller transform z = sqrt(-2 ln u1) cos(2 pi u2).
double standard_normal(std::mt19937_64& generator) {
  const double u1 = open_unit_interval(generator);
  const double u2 = open_unit_interval(generator);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

// One deviation per blade, normal of standard deviation sigma truncated to |d| <= 3 sigma
// (redrawn beyond); empty when sigma is 0.
std::vector<double> normal_deviations(std::mt19937_64& generator, double sigma, int blades) {
  std::vector<double> deviations;
  if (sigma == 0.0) return deviations;
  for (int n = 0; n < blades; ++n) {
    double z = standard_normal(generator);
    while (std::abs(z) > 3.0) z = standard_normal(generator);
    deviations.push_back(sigma * z);
  }
  return deviations;
}

// The scale 1 + d (or its square) of blade n, 1 when the list is empty.
double scale(const std::vector<double>& deviations, int n, int power) {
  if (deviations.empty()) return 1.0;
  const double factor = 1.0 + deviations[n];
  return power == 2 ? factor * factor : factor;
}

}  // namespace

std::vector<BladeProperties> mistuned_blades(const BladeProperties& nominal, int blades,
                                             const MistuningPattern& pattern) {
  for (const std::vector<double>* list : {&pattern.frequency, &pattern.bending_stiffness,
                                          &pattern.torsion_stiffness, &pattern.mass}) {
    if (!list->empty() && static_cast<int>(list->size()) != blades)
      throw std::invalid_argument("a mistuning pattern needs one deviation per blade");
  }
  std::vector<BladeProperties> properties(blades, nominal);
  for (int n = 0; n < blades; ++n) {
    BladeProperties& blade = properties[n];
    const double frequency = scale(pattern.frequency, n, 2);
    blade.bending_stiffness *= frequency * scale(pattern.bending_stiffness, n, 1);
    blade.torsion_stiffness *= frequency * scale(pattern.torsion_stiffness, n, 1);
    blade.mass *= scale(pattern.mass, n, 1);
    blade.inertia *= scale(pattern.mass, n, 1);
  }
  return properties;
}

std::uint64_t sample_seed(std::uint64_t seed, int index) {
  std::uint64_t z = seed + (static_cast<std::uint64_t>(index) + 1) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

MistuningPattern sample_pattern(const MistuningDistribution& distribution, int blades, int index) {
  std::mt19937_64 generator(sample_seed(distribution.seed, index));
  MistuningPattern pattern;
  pattern.frequency = normal_deviations(generator, distribution.frequency_deviation, blades);
  pattern.bending_stiffness =
      normal_deviations(generator, distribution.bending_stiffness_deviation, blades);
  pattern.torsion_stiffness =
      normal_deviations(generator, distribution.torsion_stiffness_deviation, blades);
  pattern.mass = normal_deviations(generator, distribution.mass_deviation, blades);
  return pattern;
}

}  // namespace indicial
