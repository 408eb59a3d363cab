// The frequency-domain flutter equation of one traveling wave, in engine units (p = j k the
// Laplace variable of s = t U / c, x = (h / c, alpha)):
//   D(p) x = (p^2 M + K - Q(k)) x = 0,  Q = [[p C_Lh, C_La], [p C_Mh, C_Ma]],  k = -j p,
// with M, K the engine-unit structure and C the coefficient solver's (or the fit's) coefficients.
#include <Eigen/SVD>
#include <cmath>

#include "indicial/flutter.h"

namespace indicial {
namespace {

Eigen::Matrix2cd flutter_matrix(const StructuralMatrices& structure, Complex p,
                                const UnsteadyCoefficients& c, bool coupling) {
  Eigen::Matrix2cd aero;
  aero << p * c.lift_h, coupling ? c.lift_alpha : 0.0, coupling ? p * c.moment_h : 0.0,
      c.moment_alpha;
  return p * p * structure.mass.cast<Complex>() + structure.stiffness.cast<Complex>() - aero;
}

UnsteadyCoefficients fitted(const IbpaModel& model, Complex k) {
  return {model.lift_h(k), model.lift_alpha(k), model.moment_h(k), model.moment_alpha(k)};
}

}  // namespace

FlutterDeterminantCheck flutter_determinant_check(const BladeProperties& blade,
                                                  const FlowConditions& flow,
                                                  const RotorAeroModel& model, int ibpa_index,
                                                  Complex eigenvalue, bool coupling,
                                                  const FlutterCheckInput& check) {
  const double time_scale = EngineUnits(flow).rate;
  const StructuralMatrices structure = engine_matrices(blade, flow);
  const Complex p0 = eigenvalue / time_scale;
  const double k0 = p0.imag();
  const CoefficientSolver solver(check.cascade, model.ibpas[ibpa_index].ibpa, 2.0 * k0 + 1.0,
                                 check.options);
  const auto exact = [&](Complex p) {
    return flutter_matrix(structure, p, solver.at(Complex(0.0, -1.0) * p), coupling);
  };
  // At the real reduced frequency of the flutter point (the eigenvalue's imaginary part).
  const Complex p_real(0.0, k0);
  const Eigen::Matrix2cd d = exact(p_real);
  const Eigen::Matrix2cd d_fit = flutter_matrix(
      structure, p_real, fitted(model.ibpas[ibpa_index], Complex(k0, 0.0)), coupling);
  const Eigen::Vector2d sigma = Eigen::JacobiSVD<Eigen::Matrix2cd>(d).singularValues();
  FlutterDeterminantCheck result;
  result.relative_singular_value = sigma[1] / sigma[0];
  result.fit_error_bound =
      Eigen::JacobiSVD<Eigen::Matrix2cd>(d - d_fit).singularValues()[0] / sigma[0];
  // The root of det D(p) = 0 from the fitted eigenvalue (secant iteration).
  Complex previous = p0 * (1.0 + 1e-4), current = p0;
  Complex f_previous = exact(previous).determinant();
  for (result.iterations = 0; result.iterations < 50; ++result.iterations) {
    const Complex f_current = exact(current).determinant();
    if (f_current == f_previous) break;
    const Complex next = current - f_current * (current - previous) / (f_current - f_previous);
    previous = current;
    f_previous = f_current;
    current = next;
    if (std::abs(current - previous) <= 1e-13 * std::abs(current)) break;
  }
  result.eigenvalue = current * time_scale;
  result.damping_ratio = -result.eigenvalue.real() / std::abs(result.eigenvalue);
  result.frequency_hz = result.eigenvalue.imag() / (2.0 * kPi);
  return result;
}

}  // namespace indicial
