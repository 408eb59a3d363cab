// The rotor as one dense linear system, written out from the documented realisation of the
// fits independently of the engine: the reference of the exact-propagation tests.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "aero_test_models.h"
#include "indicial/interblade_coupling.h"
#include "indicial/march.h"

namespace indicial::test {

// The rotor as one linear system s' = J s, s = [x, x', y], written out from the documented
// realisation of the fits, over the full spectrum l = 0..B-1 (complex), in engine units:
//   (M_b - A_b) x'' = (P_b - K_b) x + V_b x' + G y,  y_(l,i)' = -mu_(l,i) y_(l,i) + input_l,
// x = [h_0/c, alpha_0, h_1/c, alpha_1, ...], wave amplitudes X_l = (1/B) sum_n x_n exp(-j n b_l).
struct LinearRotor {
  Eigen::MatrixXcd jacobian;
  Eigen::VectorXcd initial;
  int dofs = 0;
};

// Coupling between blades, SI, over [h_0..h_{B-1}, alpha_0..alpha_{B-1}]: forces -K x - C x'.
struct BladeSpaceCoupling {
  Eigen::MatrixXd stiffness;
  Eigen::MatrixXd damping;
};

// K_c and C_c of a coupling written out here: k (x_n - x_{n+1}) on blade n and its opposite on
// blade n + 1, per DOF block.
inline BladeSpaceCoupling written_out_coupling(const InterbladeCoupling& coupling, int blades) {
  BladeSpaceCoupling matrices{Eigen::MatrixXd::Zero(2 * blades, 2 * blades),
                              Eigen::MatrixXd::Zero(2 * blades, 2 * blades)};
  const auto add = [&](const std::vector<double>& k, int dof, Eigen::MatrixXd& m) {
    for (int n = 0; n < blades; ++n) {
      const double spring = k.size() == 1 ? k[0] : k[n];
      const int a = dof * blades + n, b = dof * blades + (n + 1) % blades;
      m(a, a) += spring, m(b, b) += spring, m(a, b) -= spring, m(b, a) -= spring;
    }
  };
  if (coupling.stiffness_matrix.size() != 0) {
    matrices.stiffness = coupling.stiffness_matrix;
  } else {
    add(coupling.bending_stiffness, 0, matrices.stiffness);
    add(coupling.torsion_stiffness, 1, matrices.stiffness);
  }
  if (!coupling.bending_damping.empty()) add(coupling.bending_damping, 0, matrices.damping);
  if (!coupling.torsion_damping.empty()) add(coupling.torsion_damping, 1, matrices.damping);
  return matrices;
}

inline LinearRotor assemble(const std::vector<BladeProperties>& rotor, const FlowConditions& flow,
                            const RotorAeroModel& model, const InitialConditions& start,
                            const BladeSpaceCoupling& coupling = {}) {
  const int blades = static_cast<int>(rotor.size()), dofs = 2 * blades;
  const double rho = flow.density, u = flow.velocity, c = flow.chord;
  // Blade dofs -> wave dofs (H_l, A_l at 2l, 2l+1) and back.
  Eigen::MatrixXcd to_waves = Eigen::MatrixXcd::Zero(dofs, dofs);
  for (int l = 0; l < blades; ++l) {
    for (int n = 0; n < blades; ++n) {
      const Complex w = std::polar(1.0, -2.0 * kPi * l * n / blades) / double(blades);
      to_waves(2 * l, 2 * n) = to_waves(2 * l + 1, 2 * n + 1) = w;
    }
  }
  const Eigen::MatrixXcd to_blades = to_waves.inverse();
  Eigen::MatrixXcd position = Eigen::MatrixXcd::Zero(dofs, dofs), velocity = position,
                   added = position;
  std::vector<double> decay;
  std::vector<Eigen::VectorXcd> input_rows;  // per lag: its input as a row over [x, x']
  std::vector<Eigen::VectorXcd> force_columns;
  const int fits_force[4] = {0, 0, 1, 1}, fits_dof[4] = {0, 1, 0, 1};
  for (int l = 0; l < blades; ++l) {
    const IbpaModel& m = model.ibpas[l];
    const RationalFit* fits[4] = {&m.lift_h, &m.lift_alpha, &m.moment_h, &m.moment_alpha};
    for (int k = 0; k < 4; ++k) {
      const RationalFit& fit = *fits[k];
      const int f = 2 * l + fits_force[k], d = 2 * l + fits_dof[k], poles = fit.poles();
      Complex lag_sum = 0.0, mu_sum = 0.0;
      for (int i = 0; i < poles; ++i) {
        lag_sum += fit.a[1 + i];
        mu_sum += fit.a[1 + i] * fit.mu[i];
        Eigen::VectorXcd row = Eigen::VectorXcd::Zero(2 * dofs);
        Eigen::VectorXcd column = Eigen::VectorXcd::Zero(dofs);
        const bool bending = fits_dof[k] == 0;
        // input: H_l' (bending) or A_l (pitching); force gain -a mu or a mu^2.
        row.segment(bending ? dofs : 0, dofs) = to_waves.row(d).transpose();
        column(f) = bending ? -fit.a[1 + i] * fit.mu[i] : fit.a[1 + i] * fit.mu[i] * fit.mu[i];
        decay.push_back(fit.mu[i]);
        input_rows.push_back(row);
        force_columns.push_back(column);
      }
      if (fits_dof[k] == 0) {
        velocity(f, d) += fit.a[0] + lag_sum;
        added(f, d) += fit.a[poles + 1];
      } else {
        position(f, d) += fit.a[0] - mu_sum;
        velocity(f, d) += lag_sum + fit.a[poles + 1];
        added(f, d) += fit.a[poles + 2];
      }
    }
  }
  // Wave-space gains to blade space.
  position = to_blades * position * to_waves;
  velocity = to_blades * velocity * to_waves;
  added = to_blades * added * to_waves;
  Eigen::MatrixXcd mass = Eigen::MatrixXcd::Zero(dofs, dofs), stiffness = mass;
  for (int n = 0; n < blades; ++n) {
    const BladeProperties& b = rotor[n];
    const double md = b.mass * b.cg_offset, ea = b.inertia + b.mass * b.cg_offset * b.cg_offset;
    mass(2 * n, 2 * n) = b.mass / (rho * c * c);
    mass(2 * n, 2 * n + 1) = mass(2 * n + 1, 2 * n) = md / (rho * c * c * c);
    mass(2 * n + 1, 2 * n + 1) = ea / (rho * c * c * c * c);
    stiffness(2 * n, 2 * n) = b.bending_stiffness / (rho * u * u);
    stiffness(2 * n + 1, 2 * n + 1) = b.torsion_stiffness / (rho * u * u * c * c);
  }
  // The coupling in engine units: lift / (rho U^2 c), moment / (rho U^2 c^2), h = c H,
  // d/dt = (U / c) d/ds.
  Eigen::MatrixXcd damping = Eigen::MatrixXcd::Zero(dofs, dofs);
  if (coupling.stiffness.size() != 0) {
    for (int n = 0; n < blades; ++n) {
      for (int p = 0; p < blades; ++p) {
        for (int r = 0; r < 2; ++r) {
          for (int d = 0; d < 2; ++d) {
            const double force_scale = rho * u * u * (r == 0 ? c : c * c);
            const double length = d == 0 ? c : 1.0;  // h = c H, alpha = A
            const double rate = u / c;
            stiffness(2 * n + r, 2 * p + d) +=
                coupling.stiffness(r * blades + n, d * blades + p) * length / force_scale;
            damping(2 * n + r, 2 * p + d) +=
                coupling.damping(r * blades + n, d * blades + p) * length * rate / force_scale;
          }
        }
      }
    }
  }
  const int lags = static_cast<int>(decay.size()), size = 2 * dofs + lags;
  Eigen::MatrixXcd lag_forces(dofs, lags);
  for (int i = 0; i < lags; ++i) lag_forces.col(i) = to_blades * force_columns[i];
  const Eigen::MatrixXcd inverse = (mass - added).inverse();
  LinearRotor system;
  system.dofs = dofs;
  system.jacobian = Eigen::MatrixXcd::Zero(size, size);
  auto& j = system.jacobian;
  j.block(0, dofs, dofs, dofs).setIdentity();
  j.block(dofs, 0, dofs, dofs) = inverse * (position - stiffness);
  j.block(dofs, dofs, dofs, dofs) = inverse * (velocity - damping);
  j.block(dofs, 2 * dofs, dofs, lags) = inverse * lag_forces;
  for (int i = 0; i < lags; ++i) {
    j.block(2 * dofs + i, 0, 1, 2 * dofs) = input_rows[i].transpose();
    j(2 * dofs + i, 2 * dofs + i) = -decay[i];
  }
  // Start: displacements, impulsive velocities, steady lags (pitching y = A_l / mu, bending 0).
  system.initial = Eigen::VectorXcd::Zero(size);
  for (int n = 0; n < blades; ++n) {
    system.initial(2 * n) = start.h[n] / c;
    system.initial(2 * n + 1) = start.alpha[n];
    system.initial(dofs + 2 * n) = start.h_dot[n] / u;
    system.initial(dofs + 2 * n + 1) = start.alpha_dot[n] * c / u;
  }
  for (int i = 0; i < lags; ++i) {
    const bool pitching = input_rows[i].head(dofs).squaredNorm() > 0.0;
    if (pitching) {
      system.initial(2 * dofs + i) =
          input_rows[i].head(dofs).cwiseProduct(system.initial.head(dofs)).sum() / decay[i];
    }
  }
  return system;
}

}  // namespace indicial::test
