// Compressible cascade coefficients: M -> 0, the Prandtl-Glauert quasi-steady limit, mirror
// symmetry with modes cut on, the cut-on frequencies, convergence and the cusp at cut-on.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "compressible_kernel.h"
#include "compressible_solver.h"
#include "indicial/acoustic_modes.h"
#include "indicial/coefficients.h"
#include "indicial/input_error.h"
#include "reference_cascade.h"
#include "theodorsen.h"

using indicial::Cascade;
using indicial::CompressibleKernel;
using indicial::CompressibleSolver;
using indicial::InputError;
using indicial::kPi;
using indicial::UnsteadyCoefficients;
using indicial::testing::reference_cascade;
using indicial::testing::relative_difference;
using Complex = std::complex<double>;

namespace {

UnsteadyCoefficients compressible(const Cascade& cascade, double ibpa, double k, int terms = 24) {
  return CompressibleSolver(cascade, ibpa, terms).at(k);
}

UnsteadyCoefficients scaled(const UnsteadyCoefficients& c, double factor) {
  return {factor * c.lift_h, factor * c.lift_alpha, factor * c.moment_h, factor * c.moment_alpha};
}

std::string field_of_error(const Cascade& cascade, double k, double ibpa = 1.0) {
  try {
    indicial::cascade_coefficients(cascade, ibpa, k, {.terms = 8});
  } catch (const InputError& error) {
    return error.field();
  }
  return "none";
}

}  // namespace

TEST_CASE("mach 0 takes the incompressible solver bit for bit", "[compressible]") {
  Cascade cascade = reference_cascade(0.0);
  const auto table = indicial::coefficient_table(cascade, {0.0, kPi / 2, kPi}, {0.0, 0.79, 3.0});
  const indicial::CoefficientSolver solver(cascade, kPi, 3.0, {.terms = table.summary.terms});
  const UnsteadyCoefficients direct = solver.at(0.79);
  const UnsteadyCoefficients row = table.rows[7].coefficients;  // IBPA pi, k = 0.79
  CHECK(row.lift_h == direct.lift_h);
  CHECK(row.lift_alpha == direct.lift_alpha);
  CHECK(row.moment_h == direct.moment_h);
  CHECK(row.moment_alpha == direct.moment_alpha);
}

TEST_CASE("mach outside 0 <= M <= 0.95 is refused naming cascade/mach", "[compressible]") {
  for (double mach : {-0.1, 0.96, 1.0, std::nan("")}) {
    CHECK(field_of_error(reference_cascade(mach), 0.5) == "cascade/mach");
  }
  CHECK(field_of_error(reference_cascade(0.5), 0.5) == "none");
}

TEST_CASE("the steady mode sum is the Prandtl-Glauert cascade kernel", "[compressible]") {
  // At k = 0 the acoustic sum must equal b times the incompressible kernel of the equivalent
  // cascade, -(b/2 pi)(1/x0 + others) (written as the kernel's closed form).
  const CompressibleKernel kernel(reference_cascade(0.5), 0.7, 0.0, 1e-3);
  for (double x0 : {-0.8, -0.3, 0.3, 0.8}) {
    const Complex closed = -kernel.compressibility() / (2.0 * kPi * x0) + kernel.steady_others(x0);
    CHECK(std::abs(kernel.acoustic_sum(x0, false) - closed) < 1e-9 * std::abs(closed));
  }
}

TEST_CASE("the kernel's remainder is continuous across the source point", "[compressible]") {
  // The logarithms subtracted are the whole singularity: no jump, no ln|x0| left (it would
  // change R by its coefficient times ln 1000 between 1e-6 and 1e-3) and no x0 ln|x0| left (its
  // slope would change by its coefficient times ln 10 per decade).
  for (double ibpa : {0.0, 0.7, kPi}) {
    const CompressibleKernel kernel(reference_cascade(0.5), ibpa, 1.5, 1e-6);
    INFO("ibpa " << ibpa);
    CHECK(std::abs(kernel.remainder(-1e-5) - kernel.remainder(1e-5)) < 1e-4);
    for (double side : {-1.0, 1.0}) {
      auto r = [&](double distance) { return kernel.remainder(side * distance); };
      CHECK(std::abs(r(1e-6) - r(1e-3)) < 5e-3);
      const Complex near_slope = (r(1e-4) - r(1e-5)) / 9e-5;
      const Complex far_slope = (r(1e-3) - r(1e-4)) / 9e-4;
      CHECK(std::abs(near_slope - far_slope) < 0.02 * (1.0 + std::abs(far_slope)));
    }
  }
}

TEST_CASE("the remainder matrix sums the same terms as the pointwise remainder", "[compressible]") {
  const std::vector<double> field = {0.01, 0.3, 0.77, 0.999};
  const std::vector<double> source = {0.0105, 0.2, 0.78, 0.9985};
  const CompressibleKernel kernel(reference_cascade(0.7), 1.1, 6.0, 4e-4);
  const Eigen::MatrixXcd matrix = kernel.remainder_matrix(field, source);
  for (std::size_t a = 0; a < field.size(); ++a) {
    for (std::size_t b = 0; b < source.size(); ++b) {
      const Complex pointwise = kernel.remainder(field[a] - source[b]);
      CHECK(std::abs(matrix(a, b) - pointwise) < 1e-12 * (1.0 + std::abs(pointwise)));
    }
  }
}

TEST_CASE("M -> 0 gives the incompressible coefficients", "[compressible]") {
  for (double ibpa : {0.0, 0.7, kPi}) {
    for (double k : {0.0, 0.79, 2.0}) {
      const UnsteadyCoefficients incompressible =
          indicial::cascade_coefficients(reference_cascade(0.0), ibpa, k);
      const double error =
          relative_difference(compressible(reference_cascade(1e-6), ibpa, k, 32), incompressible);
      INFO("ibpa " << ibpa << " k " << k);
      CHECK(error < 2e-6);
    }
  }
}

TEST_CASE("the quasi-steady limit is the Prandtl-Glauert equivalent cascade", "[compressible]") {
  // x unchanged, y stretched by b = sqrt(1 - M^2): the neighbour offset s (sin xi, cos xi)
  // becomes s (sin xi, b cos xi); the loads scale with 1/b.
  const double mach = 0.6;
  const double b = std::sqrt(1.0 - mach * mach);
  const Cascade cascade = reference_cascade(mach);
  Cascade equivalent = reference_cascade(0.0);
  const double along = std::sin(cascade.stagger);
  const double across = b * std::cos(cascade.stagger);
  equivalent.stagger = std::atan2(along, across);
  equivalent.pitch_chord_ratio = std::hypot(along, across);
  for (double ibpa : {kPi / 2, kPi, 1.5 * kPi}) {
    REQUIRE(indicial::cut_on_modes(cascade, ibpa, 1e-3).empty());
    const UnsteadyCoefficients steady =
        scaled(indicial::cascade_coefficients(equivalent, ibpa, 0.0), 1.0 / b);
    CHECK(relative_difference(compressible(cascade, ibpa, 0.0), steady) < 1e-10);
    CHECK(relative_difference(compressible(cascade, ibpa, 1e-3), steady) < 1e-2);
    CHECK(relative_difference(compressible(cascade, ibpa, 1e-4), steady) < 1e-3);
  }
}

TEST_CASE("mirror symmetry holds to round-off with modes cut on", "[compressible]") {
  const Cascade cascade = reference_cascade(0.7);
  Cascade mirrored = cascade;
  mirrored.stagger = -cascade.stagger;
  for (double k : {6.0, 9.0}) {
    const double ibpa = 1.1;
    INFO("k " << k);
    REQUIRE(indicial::cut_on_modes(cascade, ibpa, k).size() >= 2);
    const double error =
        relative_difference(compressible(cascade, ibpa, k), compressible(mirrored, -ibpa, k));
    CHECK(error < 1e-12);
  }
}

TEST_CASE("cut-on frequencies follow the dispersion relation", "[compressible]") {
  // Independently: mode r propagates when the quadratic in gamma from
  // M^2 (k + gamma cos xi + sigma sin xi)^2 = gamma^2 + sigma^2 has real roots; bisect on k.
  const Cascade cascade = reference_cascade(0.5);
  const double c = std::cos(cascade.stagger);
  const double s = std::sin(cascade.stagger);
  const double m2 = cascade.mach * cascade.mach;
  for (double ibpa : {0.7, kPi}) {
    for (int r : {-2, -1, 1, 2}) {
      const double sigma = (indicial::centred_ibpa(ibpa) + 2 * kPi * r) / 1.0;
      auto real_roots = [&](double k) {
        const double w = k + sigma * s;
        const double qa = m2 * c * c - 1.0;
        const double qb = 2.0 * m2 * c * w;
        const double qc = m2 * w * w - sigma * sigma;
        return qb * qb - 4.0 * qa * qc >= 0.0;
      };
      double low = 0.0;
      double high = 100.0;
      REQUIRE(!real_roots(low));
      REQUIRE(real_roots(high));
      for (int i = 0; i < 200; ++i) {
        const double middle = 0.5 * (low + high);
        (real_roots(middle) ? high : low) = middle;
      }
      CHECK(indicial::cut_on_frequency(cascade, ibpa, r) == Approx(low).epsilon(1e-12));
      const auto mode = indicial::acoustic_mode(cascade, ibpa, 1.01 * low, r);
      CHECK(mode.cut_on);
      CHECK(!indicial::acoustic_mode(cascade, ibpa, 0.99 * low, r).cut_on);
      for (Complex gamma : {mode.upstream_wavenumber, mode.downstream_wavenumber}) {
        const Complex lhs = m2 * std::pow(1.01 * low + gamma * c + sigma * s, 2);
        CHECK(std::abs(lhs - (gamma * gamma + sigma * sigma)) < 1e-9 * std::abs(lhs));
      }
    }
  }
  // IBPA 0: the plane wave r = 0 propagates at every k > 0.
  CHECK(indicial::acoustic_mode(cascade, 0.0, 1e-3, 0).cut_on);
}

TEST_CASE("the coefficients converge with the Galerkin terms", "[compressible]") {
  const Cascade cascade = reference_cascade(0.5);
  for (double k : {0.79, 3.0}) {
    const UnsteadyCoefficients n16 = compressible(cascade, kPi, k, 16);
    const UnsteadyCoefficients n24 = compressible(cascade, kPi, k, 24);
    const UnsteadyCoefficients n36 = compressible(cascade, kPi, k, 36);
    const UnsteadyCoefficients n54 = compressible(cascade, kPi, k, 54);
    const double first = relative_difference(n16, n54);
    const double second = relative_difference(n24, n54);
    const double third = relative_difference(n36, n54);
    INFO("k " << k << ": " << first << " " << second << " " << third);
    CHECK(second < first);
    CHECK(third < second);
    CHECK(third < 1e-5);
  }
}

TEST_CASE("the coefficients have a square-root cusp at cut-on", "[compressible]") {
  const Cascade cascade = reference_cascade(0.7);
  const double ibpa = 1.1;
  const double cut_on = indicial::cut_on_frequency(cascade, ibpa, 1);
  auto jump = [&](double dk) {
    return relative_difference(compressible(cascade, ibpa, cut_on + dk),
                               compressible(cascade, ibpa, cut_on - dk));
  };
  const double wide = jump(1e-4);
  const double narrow = jump(1e-6);
  CHECK(narrow < wide);
  CHECK(wide / narrow == Approx(10.0).epsilon(0.5));  // sqrt(1e-4 / 1e-6)
  CHECK(field_of_error(cascade, cut_on, ibpa) == "reduced_frequencies");
}

TEST_CASE("IBPA 0 at k -> 0 answers the plane wave's finite limit", "[compressible]") {
  const Cascade cascade = reference_cascade(0.5);
  const UnsteadyCoefficients limit = compressible(cascade, 0.0, 0.0);
  CHECK(relative_difference(compressible(cascade, 0.0, 1e-7), limit) < 1e-4);
  CHECK(relative_difference(compressible(cascade, 0.0, 1e-5), limit) <
        relative_difference(compressible(cascade, 0.0, 1e-3), limit));
}

TEST_CASE("the reference cascade's Mach dependence matches the classical figures",
          "[compressible]") {
  // s/c 1, stagger 30 deg, IBPA 180 deg, pitch about the leading edge, k = 0.79: Re C_Lh and
  // Im C_Ma grow by about 4 % and 3 % at M = 0.3, 14 % and 10 % at 0.5, 31 % and 16 % at 0.7.
  const UnsteadyCoefficients base =
      indicial::cascade_coefficients(reference_cascade(0.0), kPi, 0.79);
  const double machs[] = {0.3, 0.5, 0.7};
  const double lift_growth[] = {4.0, 14.0, 31.0};
  const double moment_growth[] = {3.0, 10.0, 16.0};
  for (int i = 0; i < 3; ++i) {
    const UnsteadyCoefficients c = compressible(reference_cascade(machs[i]), kPi, 0.79);
    CHECK(100.0 * (c.lift_h.real() / base.lift_h.real() - 1.0) ==
          Approx(lift_growth[i]).margin(0.6));
    CHECK(100.0 * (c.moment_alpha.imag() / base.moment_alpha.imag() - 1.0) ==
          Approx(moment_growth[i]).margin(0.6));
  }
}

TEST_CASE("the gust response tends to Sears for an isolated aerofoil at M -> 0", "[compressible]") {
  // C_Lw -> pi S(k/2) exp(-j k/2), S = C (J0 - j J1) + j J1 with Theodorsen's C; the gust lift
  // acts at the quarter chord. At zero stagger and IBPA pi the neighbours fade like (c/s)^2.
  for (double k : {0.5, 2.0}) {
    const Complex expected = indicial::testing::sears_gust_lift(k);
    double previous = 1.0;
    for (double pitch : {50.0, 100.0}) {
      Cascade cascade = reference_cascade(1e-6);
      cascade.stagger = 0.0;
      cascade.pitch_chord_ratio = pitch;
      cascade.elastic_axis = 0.3;
      const auto gust = CompressibleSolver(cascade, kPi, 24).gust(k);
      const double error = std::abs(gust.lift - expected) / std::abs(expected);
      INFO("k " << k << " s/c " << pitch);
      CHECK(error < 2e-3);
      CHECK(error < previous / 3.0);
      CHECK(std::abs(gust.moment - (0.25 - 0.3) * gust.lift) < 1e-3 * std::abs(gust.lift));
      previous = error;
    }
  }
}
