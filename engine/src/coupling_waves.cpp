#include "coupling_waves.h"

#include "indicial/cascade.h"
#include "indicial/rational_fit.h"

namespace indicial::detail {

Eigen::MatrixXcd coupling_in_waves(const Eigen::MatrixXd& blade_space,
                                   const std::vector<int>& ibpas) {
  const int blades = static_cast<int>(blade_space.rows() / 2);
  const int waves = static_cast<int>(ibpas.size());
  Eigen::MatrixXcd modes(blades, waves);  // exp(j n beta_w)
  for (int n = 0; n < blades; ++n) {
    for (int w = 0; w < waves; ++w) {
      modes(n, w) = std::polar(1.0, 2.0 * kPi * ((n * ibpas[w]) % blades) / blades);
    }
  }
  Eigen::MatrixXcd result(2 * waves, 2 * waves);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) {
      const Eigen::MatrixXcd block =
          modes.adjoint() *
          blade_space.block(r * blades, c * blades, blades, blades).cast<Complex>() * modes /
          static_cast<double>(blades);
      for (int w = 0; w < waves; ++w) {
        for (int v = 0; v < waves; ++v) result(2 * w + r, 2 * v + c) = block(w, v);
      }
    }
  }
  return result;
}

}  // namespace indicial::detail
