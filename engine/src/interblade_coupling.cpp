#include "indicial/interblade_coupling.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "indicial/input_error.h"

namespace indicial {
namespace {

// The per-interface values of one spring or damper: empty (none), one value (every interface) or
// one per interface, each finite and >= 0. Returns B values.
std::vector<double> interface_values(const std::vector<double>& given, const std::string& name,
                                     int blades) {
  const std::string field = "coupling/" + name;
  const int count = static_cast<int>(given.size());
  if (count != 0 && count != 1 && count != blades) {
    throw InputError(field, "needs one value for every interface or one value per interface (" +
                                std::to_string(blades) + "), not " + std::to_string(count));
  }
  for (int i = 0; i < count; ++i) {
    if (!(given[i] >= 0.0) || !std::isfinite(given[i])) {
      throw InputError(count == 1 ? field : field + "/" + std::to_string(i),
                       "must be finite and >= 0");
    }
  }
  if (count == blades) return given;
  return std::vector<double>(blades, count == 1 ? given[0] : 0.0);
}

bool all_equal(const std::vector<double>& values) {
  for (double v : values) {
    if (v != values.front()) return false;
  }
  return true;
}

// Adds k (x_n - x_{n+1}) to blade n and its opposite to blade n + 1, for the DOF block `dof`.
void add_springs(const std::vector<double>& k, int dof, Eigen::MatrixXd& matrix) {
  const int blades = static_cast<int>(k.size());
  for (int n = 0; n < blades; ++n) {
    const int a = dof * blades + n, b = dof * blades + (n + 1) % blades;
    matrix(a, a) += k[n];
    matrix(b, b) += k[n];
    matrix(a, b) -= k[n];
    matrix(b, a) -= k[n];
  }
}

void check_matrix(const Eigen::MatrixXd& k, int blades) {
  const std::string field = "coupling/stiffness_matrix";
  if (k.rows() != 2 * blades || k.cols() != 2 * blades) {
    throw InputError(field, "must be 2B x 2B = " + std::to_string(2 * blades) + " x " +
                                std::to_string(2 * blades) +
                                " (bending then torsion of every "
                                "blade), not " +
                                std::to_string(k.rows()) + " x " + std::to_string(k.cols()));
  }
  if (!k.allFinite()) throw InputError(field, "must be finite");
  const double size = k.cwiseAbs().maxCoeff();
  if ((k - k.transpose()).cwiseAbs().maxCoeff() > 1e-12 * size) {
    throw InputError(field, "must be symmetric");
  }
  // Positive semi-definite: the eigenvalues of the symmetric part, to round-off.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (k + k.transpose()),
                                                             Eigen::EigenvaluesOnly);
  if (eigen.eigenvalues().minCoeff() < -1e-10 * size) {
    throw InputError(field, "must be positive semi-definite (its least eigenvalue is " +
                                std::to_string(eigen.eigenvalues().minCoeff()) + ")");
  }
}

}  // namespace

bool InterbladeCoupling::none() const {
  return bending_stiffness.empty() && torsion_stiffness.empty() && bending_damping.empty() &&
         torsion_damping.empty() && stiffness_matrix.size() == 0;
}

CouplingMatrices blade_space_coupling(const InterbladeCoupling& coupling, int blades) {
  CouplingMatrices matrices;
  matrices.stiffness = Eigen::MatrixXd::Zero(2 * blades, 2 * blades);
  matrices.damping = Eigen::MatrixXd::Zero(2 * blades, 2 * blades);
  const auto kh = interface_values(coupling.bending_stiffness, "bending_stiffness", blades);
  const auto ka = interface_values(coupling.torsion_stiffness, "torsion_stiffness", blades);
  const auto ch = interface_values(coupling.bending_damping, "bending_damping", blades);
  const auto ca = interface_values(coupling.torsion_damping, "torsion_damping", blades);
  matrices.uniform = all_equal(ch) && all_equal(ca);
  if (coupling.stiffness_matrix.size() != 0) {
    if (!coupling.bending_stiffness.empty() || !coupling.torsion_stiffness.empty()) {
      throw InputError("coupling/stiffness_matrix",
                       "is given with bending_stiffness or torsion_stiffness: give one or the "
                       "other");
    }
    check_matrix(coupling.stiffness_matrix, blades);
    matrices.stiffness = coupling.stiffness_matrix;
    matrices.uniform = false;  // a general matrix couples the traveling waves
  } else {
    add_springs(kh, 0, matrices.stiffness);
    add_springs(ka, 1, matrices.stiffness);
    matrices.uniform = matrices.uniform && all_equal(kh) && all_equal(ka);
  }
  add_springs(ch, 0, matrices.damping);
  add_springs(ca, 1, matrices.damping);
  return matrices;
}

CouplingMatrices engine_coupling(const InterbladeCoupling& coupling, int blades,
                                 const FlowConditions& flow) {
  CouplingMatrices matrices = blade_space_coupling(coupling, blades);
  const EngineUnits units(flow);
  // h = c H and d/dt = (U / c) d/ds: a damper is a stiffness times U / c.
  for (int r = 0; r < 2 * blades; ++r) {
    for (int c = 0; c < 2 * blades; ++c) {
      const double scale = units.stiffness(r / blades, c / blades);
      matrices.stiffness(r, c) /= scale;
      matrices.damping(r, c) *= units.rate / scale;
    }
  }
  return matrices;
}

}  // namespace indicial
