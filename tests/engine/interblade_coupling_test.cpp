// The structural coupling between blades: its circulant eigenvalues on a tuned rotor's traveling
// waves, the modes of a coupled mistuned rotor against the dense linear system written out in
// linear_rotor.h, no change without coupling, and the refusal of bad input.
#include "indicial/interblade_coupling.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>

#include "aero_test_models.h"
#include "indicial/forced_response.h"
#include "indicial/input_error.h"
#include "indicial/stability.h"
#include "linear_rotor.h"

using namespace indicial;
using namespace indicial::test;

namespace {

// The eigenvalues [1/s] of a linear system's Jacobian J (engine units), with their conjugates:
// those of the real matrix [Re J, -Im J; Im J, Re J] (a real solver, so that no complex Eigen
// solver is instantiated here beside the engine's, built with other complex-division flags).
Eigen::VectorXcd eigenvalues_si(const LinearRotor& system, const FlowConditions& flow) {
  const Eigen::MatrixXcd& j = system.jacobian;
  const Eigen::Index n = j.rows();
  Eigen::MatrixXd real(2 * n, 2 * n);
  real << j.real(), -j.imag(), j.imag(), j.real();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(real, false);
  return solver.eigenvalues() * (flow.velocity / flow.chord);
}

// |lambda - nearest reference| / |lambda|.
double nearest_gap(Complex lambda, const Eigen::VectorXcd& reference) {
  return (reference.array() - lambda).abs().minCoeff() / std::abs(lambda);
}

InitialConditions at_rest(int blades) {
  const std::vector<double> zeros(blades, 0.0);
  return {zeros, zeros, zeros, zeros};
}

std::vector<BladeProperties> mistuned_blades(int blades) {
  std::vector<BladeProperties> rotor(blades, reference_blade());
  for (int n = 0; n < blades; ++n) {
    rotor[n].bending_stiffness *= 1.0 + 0.04 * std::sin(1.9 * n + 0.2);
    rotor[n].torsion_stiffness *= 1.0 + 0.05 * std::cos(2.3 * n + 0.7);
    rotor[n].mass *= 1.0 + 0.03 * std::cos(1.3 * n);
  }
  return rotor;
}

// Springs and dampers that differ on every interface.
InterbladeCoupling mistuned_shroud(int blades) {
  const BladeProperties blade = reference_blade();
  InterbladeCoupling coupling;
  for (int n = 0; n < blades; ++n) {
    coupling.bending_stiffness.push_back(0.2 * blade.bending_stiffness * (1.0 + 0.3 * std::cos(n)));
    coupling.torsion_stiffness.push_back(0.1 * blade.torsion_stiffness * (1.0 + 0.4 * std::sin(n)));
    coupling.bending_damping.push_back(2.0 + n);
    coupling.torsion_damping.push_back(1e-3 * (1.0 + 0.5 * n));
  }
  return coupling;
}

}  // namespace

TEST_CASE(
    "a tuned rotor with uniform coupling has on each phase angle the eigenvalues of its 2-DOF "
    "system stiffened by the coupling's circulant eigenvalue",
    "[coupling][stability]") {
  const int blades = 6;
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  const BladeProperties blade = reference_blade();
  const double k_h = 0.3 * blade.bending_stiffness, k_a = 0.2 * blade.torsion_stiffness;
  InterbladeCoupling shroud;
  shroud.bending_stiffness = {k_h};
  shroud.torsion_stiffness = {k_a};
  const auto coupled = tuned_rotor_modes(blade, reference_flow(), model, true, shroud);
  const auto free = tuned_rotor_modes(blade, reference_flow(), model, true);
  REQUIRE(coupled.size() == static_cast<std::size_t>(blades));
  double largest_gap = 0.0;
  for (int l = 0; l < blades; ++l) {
    const double beta = 2.0 * kPi * l / blades;
    // One blade at this phase angle with K + 2 k_c (1 - cos beta): the 2-DOF system.
    BladeProperties stiffened = blade;
    stiffened.bending_stiffness += 2.0 * k_h * (1.0 - std::cos(beta));
    stiffened.torsion_stiffness += 2.0 * k_a * (1.0 - std::cos(beta));
    RotorAeroModel one;
    one.ibpas = {model.ibpas[l]};
    const Eigen::VectorXcd reference =
        eigenvalues_si(assemble({stiffened}, reference_flow(), one, at_rest(1)), reference_flow());
    REQUIRE(coupled[l].modes.size() == 2);
    for (std::size_t m = 0; m < 2; ++m) {
      largest_gap = std::max(largest_gap, nearest_gap(coupled[l].modes[m].eigenvalue, reference));
      if (l == blades / 2) {  // beta = pi: the coupling stiffens most, by 4 k_c
        CHECK(coupled[l].modes[m].frequency_hz > 1.1 * free[l].modes[m].frequency_hz);
      }
    }
    if (l == 0) CHECK(coupled[l].modes[0].eigenvalue == free[l].modes[0].eigenvalue);
  }
  CHECK(largest_gap < 1e-9);
}

TEST_CASE("a coupled mistuned rotor's modes are the eigenvalues of its dense linear system",
          "[coupling][stability]") {
  const int blades = 5;
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  const auto rotor = mistuned_blades(blades);
  InterbladeCoupling springs = mistuned_shroud(blades);
  // The same dampers with a full stiffness matrix: the springs plus a bending-torsion term.
  InterbladeCoupling matrix = springs;
  matrix.bending_stiffness.clear();
  matrix.torsion_stiffness.clear();
  Eigen::VectorXd v(2 * blades);
  for (int i = 0; i < 2 * blades; ++i) v[i] = (i < blades ? 300.0 : 0.4) * std::cos(0.9 * i);
  matrix.stiffness_matrix = written_out_coupling(springs, blades).stiffness + v * v.transpose();
  for (const InterbladeCoupling& coupling : {springs, matrix}) {
    const Eigen::VectorXcd reference =
        eigenvalues_si(assemble(rotor, reference_flow(), model, at_rest(blades),
                                written_out_coupling(coupling, blades)),
                       reference_flow());
    const auto dense = rotor_modes(rotor, reference_flow(), model, true, coupling);
    REQUIRE(dense.size() == static_cast<std::size_t>(2 * blades));
    for (const AeroelasticMode& mode : dense) CHECK(nearest_gap(mode.eigenvalue, reference) < 1e-9);
    // The shift-invert search (no dense shortcut) finds the least-damped one.
    const LeastDampedModes search =
        least_damped_modes(rotor, reference_flow(), model, true, 4, 0, coupling);
    REQUIRE(search.krylov_dimension > 0);
    CHECK(nearest_gap(search.modes.front().mode.eigenvalue, reference) < 1e-9);
    const RotorStability verdict = rotor_stability(rotor, reference_flow(), model, true, coupling);
    CHECK(verdict.mistuned);
  }
  // The coupling changes the modes: the reference is not the uncoupled rotor.
  const auto uncoupled = rotor_modes(rotor, reference_flow(), model);
  const auto coupled = rotor_modes(rotor, reference_flow(), model, true, springs);
  CHECK(coupled.back().frequency_hz > 1.05 * uncoupled.back().frequency_hz);
}

TEST_CASE("zero coupling changes no result, bit for bit", "[coupling]") {
  const int blades = 4;
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  const auto rotor = mistuned_blades(blades);
  InterbladeCoupling zero;
  zero.bending_stiffness = {0.0};
  zero.torsion_damping = std::vector<double>(blades, 0.0);
  InitialConditions start = at_rest(blades);
  start.alpha[1] = 0.01;
  MarchOptions options;
  options.steps = 200;
  const MarchResult a = march(rotor, reference_flow(), model, start, options);
  const MarchResult b = march(rotor, reference_flow(), model, start, options, {}, nullptr, zero);
  CHECK(a.summary.substeps == b.summary.substeps);
  CHECK(a.histories.h == b.histories.h);
  CHECK(a.histories.alpha == b.histories.alpha);
  CHECK(a.histories.lift == b.histories.lift);
  const auto modes_a = rotor_modes(rotor, reference_flow(), model);
  const auto modes_b = rotor_modes(rotor, reference_flow(), model, true, zero);
  REQUIRE(modes_a.size() == modes_b.size());
  for (std::size_t i = 0; i < modes_a.size(); ++i) {
    CHECK(modes_a[i].eigenvalue == modes_b[i].eigenvalue);
  }
  const EngineOrderForcing forcing{1, 100.0, 50.0, 0.1};
  const auto x = steady_response(rotor, reference_flow(), model, forcing, 100.0);
  const auto y = steady_response(rotor, reference_flow(), model, forcing, 100.0, true, zero);
  for (int n = 0; n < blades; ++n) {
    CHECK(x[n].h == y[n].h);
    CHECK(x[n].alpha == y[n].alpha);
  }
}

TEST_CASE("bad coupling input is refused naming the field", "[coupling]") {
  const int blades = 4;
  const auto field_of = [&](const InterbladeCoupling& coupling) {
    try {
      blade_space_coupling(coupling, blades);
    } catch (const InputError& error) {
      return error.field();
    }
    return std::string("accepted");
  };
  InterbladeCoupling c;
  c.bending_stiffness = {1.0, 2.0};
  CHECK(field_of(c) == "coupling/bending_stiffness");
  c = {};
  c.torsion_stiffness = {1.0, 2.0, -3.0, 4.0};
  CHECK(field_of(c) == "coupling/torsion_stiffness/2");
  c = {};
  c.bending_damping = {std::nan("")};
  CHECK(field_of(c) == "coupling/bending_damping");
  c = {};
  c.stiffness_matrix = Eigen::MatrixXd::Identity(2 * blades, 2 * blades);
  CHECK(field_of(c) == "accepted");
  c.stiffness_matrix(0, 1) = 0.5;  // not symmetric
  CHECK(field_of(c) == "coupling/stiffness_matrix");
  c.stiffness_matrix = -Eigen::MatrixXd::Identity(2 * blades, 2 * blades);  // not semi-definite
  CHECK(field_of(c) == "coupling/stiffness_matrix");
  c.stiffness_matrix = Eigen::MatrixXd::Identity(blades, blades);  // wrong size
  CHECK(field_of(c) == "coupling/stiffness_matrix");
  c.stiffness_matrix = Eigen::MatrixXd::Identity(2 * blades, 2 * blades);
  c.torsion_stiffness = {1.0};  // both forms
  CHECK(field_of(c) == "coupling/stiffness_matrix");
}

TEST_CASE("a tuned rotor's modes see mistuned springs by their mean over the interfaces",
          "[coupling][stability]") {
  const int blades = 4;
  const double k = reference_blade().bending_stiffness;
  InterbladeCoupling mistuned, mean;
  mistuned.bending_stiffness = {0.1 * k, 0.3 * k, 0.2 * k, 0.4 * k};
  mean.bending_stiffness = {0.25 * k};
  const RotorAeroModel model = rotor_model(blades, synthetic_model);
  const auto a = tuned_rotor_modes(reference_blade(), reference_flow(), model, true, mistuned);
  const auto b = tuned_rotor_modes(reference_blade(), reference_flow(), model, true, mean);
  for (int l = 0; l < blades; ++l) {
    for (std::size_t m = 0; m < a[l].modes.size(); ++m) {
      CHECK(std::abs(a[l].modes[m].eigenvalue - b[l].modes[m].eigenvalue) <
            1e-10 * std::abs(b[l].modes[m].eigenvalue));
    }
  }
}
