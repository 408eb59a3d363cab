// Gust coefficients and the radiated acoustic modes: Sears for an isolated aerofoil, the steady
// lift per unit upstream flow angle, mirror symmetry, M -> 0, and the far field of each mode.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "compressible_kernel.h"
#include "compressible_solver.h"
#include "indicial/acoustic_modes.h"
#include "indicial/coefficients.h"
#include "radiated_modes.h"
#include "reference_cascade.h"
#include "steady_cascade.h"
#include "theodorsen.h"

using indicial::Cascade;
using indicial::CompressibleSolver;
using indicial::GustCoefficients;
using indicial::kPi;
using indicial::RadiatedMode;
using indicial::testing::reference_cascade;
using Complex = std::complex<double>;

namespace {

const Complex kJ(0.0, 1.0);

indicial::CoefficientRow gust_row(const Cascade& cascade, double ibpa, double k) {
  return indicial::coefficient_table(cascade, {ibpa}, {k}, {.terms = {}, .gust = true})
      .rows.front();
}

double relative_difference(const GustCoefficients& x, const GustCoefficients& y) {
  return std::max(std::abs(x.lift - y.lift), std::abs(x.moment - y.moment)) /
         std::max(std::abs(y.lift), std::abs(y.moment));
}

}  // namespace

TEST_CASE("the incompressible gust lift tends to Sears as s/c grows", "[gust]") {
  // Zero stagger, IBPA pi: the neighbours' bound vortices cancel in pairs, so the deviation
  // falls like (c/s)^2; the gust lift acts at the quarter chord.
  for (double k : {0.5, 2.0, 5.0}) {
    const Complex expected = indicial::testing::sears_gust_lift(k);
    double previous = 1.0;
    for (double pitch : {50.0, 100.0}) {
      Cascade cascade = reference_cascade(0.0);
      cascade.stagger = 0.0;
      cascade.pitch_chord_ratio = pitch;
      cascade.elastic_axis = 0.3;
      const GustCoefficients gust = *gust_row(cascade, kPi, k).gust;
      const double error = std::abs(gust.lift - expected) / std::abs(expected);
      INFO("k " << k << " s/c " << pitch << " error " << error);
      CHECK(error < 2e-3);
      CHECK(error < previous / 3.0);
      CHECK(std::abs(gust.moment - (0.25 - 0.3) * gust.lift) < 2e-3 * std::abs(gust.lift));
      previous = error;
    }
  }
}

TEST_CASE("the steady gust is the steady lift per unit upstream flow angle", "[gust]") {
  // At k = 0 the gust is a uniform upwash W: a change W/U of the upstream flow angle, so at
  // IBPA 0 its lift is the cascade's steady lift slope (an independent vortex lattice,
  // Richardson-extrapolated). At every IBPA a uniform upwash is the opposite of the normal
  // velocity of a pitched blade: C_w(0) = -C_a(0).
  for (double stagger_deg : {0.0, 30.0}) {
    Cascade cascade = reference_cascade(0.0);
    cascade.stagger = stagger_deg * kPi / 180.0;
    const double coarse = indicial::testing::steady_lift_slope(cascade, 200);
    const double fine = indicial::testing::steady_lift_slope(cascade, 400);
    const double lattice = -(4.0 * fine - coarse) / 3.0;
    const GustCoefficients steady = *gust_row(cascade, 0.0, 0.0).gust;
    INFO("stagger " << stagger_deg);
    CHECK(steady.lift.real() == Approx(lattice).epsilon(1e-5));
    CHECK(std::abs(steady.lift.imag()) < 1e-12);
    CHECK(relative_difference(*gust_row(cascade, 0.0, 1e-4).gust, steady) < 1e-3);
  }
  for (double mach : {0.0, 0.5}) {
    for (double ibpa : {kPi / 2, kPi}) {
      const indicial::CoefficientRow row = gust_row(reference_cascade(mach), ibpa, 0.0);
      INFO("mach " << mach << " ibpa " << ibpa);
      CHECK(std::abs(row.gust->lift + row.coefficients.lift_alpha) <
            1e-12 * std::abs(row.gust->lift));
      CHECK(std::abs(row.gust->moment + row.coefficients.moment_alpha) <
            1e-12 * std::abs(row.gust->lift));
    }
  }
}

TEST_CASE("the gust coefficients are mirror symmetric: C_w(xi, beta) = C_w(-xi, -beta)", "[gust]") {
  // Reflected about the chord line, the gust's upwash and the lift both change sign and blade m
  // becomes blade -m.
  for (double mach : {0.0, 0.7}) {
    const Cascade cascade = reference_cascade(mach);
    Cascade mirrored = cascade;
    mirrored.stagger = -cascade.stagger;
    const double k = mach > 0.0 ? 6.0 : 0.8;
    const double ibpa = 1.1;
    if (mach > 0.0) REQUIRE(indicial::cut_on_modes(cascade, ibpa, k).size() >= 2);
    const GustCoefficients direct = *gust_row(cascade, ibpa, k).gust;
    const GustCoefficients reflected = *gust_row(mirrored, -ibpa, k).gust;
    INFO("mach " << mach);
    CHECK(relative_difference(reflected, direct) < 1e-12);
  }
}

TEST_CASE("negative k gives the conjugate gust at the opposite phase angle", "[gust]") {
  const Cascade cascade = reference_cascade(0.0);
  const auto table =
      indicial::coefficient_table(cascade, {1.1, -1.1}, {-0.8, 0.8}, {.terms = {}, .gust = true});
  CHECK(table.rows[0].gust->lift == std::conj(table.rows[3].gust->lift));
  CHECK(table.rows[0].gust->moment == std::conj(table.rows[3].gust->moment));
  // At M > 0 the modes of (-k, beta) are the conjugate fields of those of (k, -beta): sigma and
  // gamma change sign, and each mode's order is that of sigma at the row's own phase angle.
  const Cascade compressible = reference_cascade(0.7);
  const auto rows = indicial::coefficient_table(compressible, {1.1, -1.1}, {-6.0, 6.0},
                                                {.terms = {}, .gust = true})
                        .rows;
  const auto& negative = rows[0].acoustic_modes;
  const auto& positive = rows[3].acoustic_modes;
  REQUIRE(negative.size() == positive.size());
  REQUIRE(negative.size() >= 2);
  for (std::size_t i = 0; i < negative.size(); ++i) {
    const RadiatedMode& mode = negative[i];
    const RadiatedMode& image = positive[positive.size() - 1 - i];
    CHECK(mode.circumferential_wavenumber ==
          Approx((1.1 + 2.0 * kPi * mode.order) / compressible.pitch_chord_ratio));
    CHECK(mode.circumferential_wavenumber == -image.circumferential_wavenumber);
    CHECK(mode.upstream_wavenumber == -image.upstream_wavenumber);
    CHECK(mode.upstream.gust == std::conj(image.upstream.gust));
    CHECK(mode.downstream.pitch == std::conj(image.downstream.pitch));
  }
}

TEST_CASE("the compressible gust at M -> 0 is the incompressible gust", "[gust]") {
  for (double ibpa : {0.0, 0.7, kPi}) {
    for (double k : {0.3, 0.79, 2.0}) {
      const GustCoefficients incompressible = *gust_row(reference_cascade(0.0), ibpa, k).gust;
      const GustCoefficients compressible =
          CompressibleSolver(reference_cascade(1e-6), ibpa, 32).gust(k);
      INFO("ibpa " << ibpa << " k " << k);
      CHECK(relative_difference(compressible, incompressible) < 2e-6);
    }
  }
}

TEST_CASE("asking for the gust leaves the motion coefficients unchanged", "[gust]") {
  for (double mach : {0.0, 0.5}) {
    const Cascade cascade = reference_cascade(mach);
    const auto plain = indicial::coefficient_table(cascade, {0.0, kPi}, {-1.0, 0.5});
    const auto with_gust =
        indicial::coefficient_table(cascade, {0.0, kPi}, {-1.0, 0.5}, {.terms = {}, .gust = true});
    REQUIRE(plain.rows.size() == with_gust.rows.size());
    for (std::size_t i = 0; i < plain.rows.size(); ++i) {
      CHECK(!plain.rows[i].gust);
      CHECK(plain.rows[i].acoustic_modes.empty());
      REQUIRE(with_gust.rows[i].gust);
      const double difference = indicial::testing::relative_difference(
          with_gust.rows[i].coefficients, plain.rows[i].coefficients);
      CHECK(difference <= (mach > 0.0 ? 1e-13 : 0.0));
    }
  }
}

TEST_CASE("no acoustic mode propagates at M = 0, the plane wave does at IBPA 0", "[gust]") {
  CHECK(gust_row(reference_cascade(0.0), 0.0, 5.0).acoustic_modes.empty());
  const Cascade cascade = reference_cascade(0.5);
  CHECK(gust_row(cascade, kPi, 0.5).acoustic_modes.empty());  // below every cut-on
  const auto plane = gust_row(cascade, 0.0, 0.5).acoustic_modes;
  REQUIRE(plane.size() == 1);
  CHECK(plane[0].order == 0);
  CHECK(plane[0].circumferential_wavenumber == 0.0);
  // exp(j (k s + gamma X)) travels at -k/gamma: upstream gamma > 0, downstream gamma < 0.
  CHECK(plane[0].upstream_wavenumber > 0.0);
  CHECK(plane[0].downstream_wavenumber < 0.0);
}

TEST_CASE("the Glauert basis' Fourier transform matches quadrature", "[gust]") {
  const int terms = 10;
  for (double a : {-17.3, -0.4, 0.0, 2.5, 31.0}) {
    const Eigen::RowVectorXcd closed = indicial::glauert_fourier_transform(terms, a);
    const int points = 4000;
    for (int n = 0; n < terms; ++n) {
      Complex sum(0.0);
      for (int i = 0; i < points; ++i) {
        const double phi = (i + 0.5) * kPi / points;
        const double basis = n == 0 ? 1.0 + std::cos(phi) : std::sin(n * phi) * std::sin(phi);
        sum += basis * std::exp(-kJ * a * 0.5 * (1.0 - std::cos(phi)));
      }
      sum *= kPi / points;
      INFO("a " << a << " n " << n);
      CHECK(std::abs(closed(n) - sum) < 1e-12);
    }
  }
}

TEST_CASE("each radiated mode's pressure gives the kernel's far-field upwash", "[gust]") {
  // Far from the row only the cut-on modes remain; the upwash a pressure jump induces on the
  // reference chord line there is, by the kernel's full mode sum, int K(x - xi) dp(xi) dxi, and
  // by the momentum equation j (k + a) v = -j n p of each mode, sum_r -n P_r exp(j a x)/(k + a).
  const Cascade cascade = reference_cascade(0.7);
  const double ibpa = 1.1;
  const double k = 6.0;
  const int terms = 6;
  Eigen::MatrixXcd jumps(terms, 3);  // three arbitrary pressure jumps (Glauert coefficients)
  for (int n = 0; n < terms; ++n) {
    jumps(n, 0) = Complex(1.0 / (n + 1), 0.3 * n);
    jumps(n, 1) = Complex(std::cos(n), -0.5);
    jumps(n, 2) = Complex(0.2 * n - 0.4, 1.0 / (n + 2));
  }
  const std::vector<RadiatedMode> modes = indicial::radiated_modes(cascade, ibpa, k, jumps);
  REQUIRE(modes.size() >= 2);
  // The slowest decay of the modes that do not propagate sets how far away the field is pure.
  double slowest = 1e300;
  for (int r = -30; r <= 30; ++r) {
    const auto mode = indicial::acoustic_mode(cascade, ibpa, k, r);
    if (mode.cut_on) continue;
    for (Complex gamma : {mode.upstream_wavenumber, mode.downstream_wavenumber}) {
      slowest = std::min(slowest, std::abs(gamma.imag()) * std::cos(cascade.stagger));
    }
  }
  const double distance = 40.0 / slowest;
  const indicial::CompressibleKernel kernel(cascade, ibpa, k, distance - 1.0);
  const double c = std::cos(cascade.stagger);
  const double s = std::sin(cascade.stagger);
  for (double x : {-distance, 1.0 + distance}) {
    const bool upstream = x < 0.0;
    const int points = 400;
    Eigen::RowVectorXcd direct = Eigen::RowVectorXcd::Zero(3);
    for (int i = 0; i < points; ++i) {
      const double phi = (i + 0.5) * kPi / points;
      const double xi = 0.5 * (1.0 - std::cos(phi));
      const Complex kernel_value = kernel.acoustic_sum(x - xi, false);
      for (int n = 0; n < terms; ++n) {
        const double basis = n == 0 ? 1.0 + std::cos(phi) : std::sin(n * phi) * std::sin(phi);
        direct += (kPi / points) * kernel_value * basis * jumps.row(n);
      }
    }
    Eigen::RowVectorXcd from_modes = Eigen::RowVectorXcd::Zero(3);
    for (const RadiatedMode& mode : modes) {
      const double gamma = upstream ? mode.upstream_wavenumber : mode.downstream_wavenumber;
      const auto& p = upstream ? mode.upstream : mode.downstream;
      const double sigma = mode.circumferential_wavenumber;
      const double a = gamma * c + sigma * s;
      const double n = sigma * c - gamma * s;
      const Complex factor = -n / (k + a) * std::exp(kJ * a * x);
      from_modes += factor * Eigen::RowVector3cd(p.bending, p.pitch, p.gust);
    }
    INFO("x " << x);
    CHECK((direct - from_modes).norm() < 1e-9 * from_modes.norm());
  }
}
