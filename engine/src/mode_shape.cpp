#include "mode_shape.h"

#include <algorithm>
#include <cmath>

#include "indicial/cascade.h"

namespace indicial::detail {

Eigen::Vector2d strain_scale(const std::vector<BladeProperties>& blades, double chord) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const BladeProperties& blade : blades) {
    mean += Eigen::Vector2d(blade.bending_stiffness, blade.torsion_stiffness);
  }
  mean /= static_cast<double>(blades.size());
  return mean.cwiseSqrt().cwiseProduct(Eigen::Vector2d(chord, 1.0));
}

StrainMotion strain_motion(const AeroelasticSystem& system, const Eigen::VectorXcd& eigenvector,
                           const Eigen::Vector2d& scale) {
  StrainMotion motion(2 * system.waves());
  for (int w = 0; w < system.waves(); ++w) {
    motion[2 * w] = scale[0] * eigenvector[system.offset[w]];
    motion[2 * w + 1] = scale[1] * eigenvector[system.offset[w] + 1];
  }
  return motion;
}

double bending_share(const StrainMotion& motion) {
  double bending = 0.0;
  for (Eigen::Index w = 0; 2 * w < motion.size(); ++w) bending += std::norm(motion[2 * w]);
  const double total = motion.squaredNorm();
  return total > 0.0 ? bending / total : 0.0;
}

RotorMode rotor_mode(const AeroelasticSystem& system, const Eigen::VectorXcd& z,
                     const AeroelasticMode& mode, const Eigen::Vector2d& scale) {
  const int waves = system.waves();
  RotorMode result{mode, std::vector<double>(waves, 0.0), std::vector<double>(waves, 0.0)};
  result.mode.bending_share = bending_share(strain_motion(system, z, scale));
  double total = 0.0;
  for (int w = 0; w < waves; ++w) {
    for (int d = 0; d < 2; ++d) result.ibpa_content[w] += std::norm(z[system.offset[w] + d]);
    total += result.ibpa_content[w];
  }
  for (double& share : result.ibpa_content) share /= total;
  // Blade n moves as sum_l Z_l exp(j n beta_l); Parseval: the blade shares also sum to total B.
  std::vector<Complex> roots(waves);
  for (int k = 0; k < waves; ++k) roots[k] = std::polar(1.0, 2.0 * kPi * k / waves);
  for (int n = 0; n < waves; ++n) {
    for (int d = 0; d < 2; ++d) {
      Complex amplitude = 0.0;
      for (int w = 0; w < waves; ++w) {
        amplitude += z[system.offset[w] + d] * roots[(n * system.ibpas[w]) % waves];
      }
      result.blade_participation[n] += std::norm(amplitude) / (total * waves);
    }
  }
  result.dominant_blade = static_cast<int>(
      std::max_element(result.blade_participation.begin(), result.blade_participation.end()) -
      result.blade_participation.begin());
  const int wave =
      static_cast<int>(std::max_element(result.ibpa_content.begin(), result.ibpa_content.end()) -
                       result.ibpa_content.begin());
  result.dominant_ibpa = 2.0 * kPi * system.ibpas[wave] / waves;
  return result;
}

}  // namespace indicial::detail
