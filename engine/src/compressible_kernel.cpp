#include "compressible_kernel.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <sstream>

#include "indicial/acoustic_modes.h"
#include "indicial/input_error.h"
#include "quadrature.h"

namespace indicial {
namespace {

using Complex = std::complex<double>;
const Complex kI(0.0, 1.0);

// exp(j a x0) is below exp(-kNegligible) relative to 1: the term is dropped.
constexpr double kNegligible = 45.0;
// Modes summed directly beyond the cut-on band on each side.
constexpr int kMarginModes = 12;
constexpr int kTailRulePoints = 8;

// Steady flow: y stretched by b = sqrt(1 - M^2) maps the cascade onto an incompressible one
// with offset s (sin xi, b cos xi) between neighbours.
Cascade equivalent_cascade(const Cascade& cascade) {
  const double b = std::sqrt(1.0 - cascade.mach * cascade.mach);
  const double along = cascade.pitch_chord_ratio * std::sin(cascade.stagger);
  const double across = cascade.pitch_chord_ratio * std::cos(cascade.stagger) * b;
  Cascade equivalent = cascade;
  equivalent.stagger = std::atan2(along, across);
  equivalent.pitch_chord_ratio = std::hypot(along, across);
  equivalent.mach = 0.0;
  return equivalent;
}

std::string text(double value) {
  std::ostringstream out;
  out.precision(8);
  out << value;
  return out.str();
}

Complex cot(Complex z) { return 1.0 / std::tan(z); }

}  // namespace

CompressibleKernel::CompressibleKernel(const Cascade& cascade, double ibpa,
                                       double reduced_frequency, double closest)
    : mach_(cascade.mach),
      cos_(std::cos(cascade.stagger)),
      sin_(std::sin(cascade.stagger)),
      pitch_(cascade.pitch_chord_ratio),
      b_(std::sqrt(1.0 - cascade.mach * cascade.mach)),
      b2_axial_(1.0 - std::pow(cascade.mach * std::cos(cascade.stagger), 2)),
      k_(reduced_frequency),
      ibpa_(centred_ibpa(ibpa)),
      steady_(equivalent_cascade(cascade), ibpa) {
  const double k = k_;
  const double h = 2.0 * kPi / pitch_;
  const double reach = mach_ * k / (std::sqrt(b2_axial_) - mach_ * std::abs(sin_));
  const int half_width = static_cast<int>(std::ceil(reach / h)) + kMarginModes;
  const double edge = (half_width + 0.5) * h * (1.0 + 1e-12);
  double lowest = 0.0;
  double highest = 0.0;
  for (int r = -half_width - 1; r <= half_width + 1; ++r) {
    const double sigma = (ibpa_ + 2.0 * kPi * r) / pitch_;
    if (std::abs(sigma) > edge) continue;
    const double w = k + sigma * sin_;
    const double discriminant = b2_axial_ * sigma * sigma - mach_ * mach_ * w * w;
    const bool resonant =
        std::abs(discriminant) <= 1e-10 * (b2_axial_ * sigma * sigma + mach_ * mach_ * w * w);
    if (resonant && !(sigma == 0.0 && k == 0.0)) {
      throw InputError(
          "reduced_frequencies",
          "k = " + text(k) + " is the cut-on frequency of acoustic mode r = " + std::to_string(r) +
              " (an acoustic resonance of the cascade): the coefficients are "
              "evaluated off it only (|lambda_r^2| > 1e-10 of its terms); move k slightly");
    }
    direct_.push_back(node(sigma, k, 1.0));
    lowest = std::min(lowest, sigma);
    highest = std::max(highest, sigma);
  }
  add_tail(highest + 0.5 * h, 1.0, k, closest, tails_[0]);
  add_tail(lowest - 0.5 * h, -1.0, k, closest, tails_[1]);

  // Wake: -(c k^2/s) sum_r 1/((sigma_r - z1)(sigma_r - z2)), z = -k sin xi +- j k cos xi, with
  // sum_r 1/(sigma_r - z) = (s/2) cot((beta - s z)/2).
  if (k == 0.0) {
    wake_ = ibpa_ == 0.0 ? Complex(-cos_ / pitch_) : Complex(0.0);  // the limit k -> 0+
  } else {
    const Complex z1(-k * sin_, k * cos_);
    const Complex z2(-k * sin_, -k * cos_);
    wake_ = 0.25 * kI * k * (cot(0.5 * (ibpa_ - pitch_ * z1)) - cot(0.5 * (ibpa_ - pitch_ * z2)));
  }
  log_ = kI * k / (2.0 * kPi * b_);
  const double m2 = mach_ * mach_;
  x_log_ = k * k * (b_ + m2 / b_ - m2 / (2.0 * b_ * b_ * b_)) / (2.0 * kPi);
}

// The acoustic roots at sigma: A and a of the downstream and upstream waves. At sigma = 0 and
// k = 0 (beta = 0, the plane wave exactly at cut-on) the steady kernel takes the principal-value
// (symmetric) limit and the unsteady one the limit k -> 0+.
CompressibleKernel::Roots CompressibleKernel::roots(double sigma, double k) const {
  const double m2 = mach_ * mach_;
  if (sigma == 0.0 && k == 0.0) return {};
  const double w = k + sigma * sin_;
  const double discriminant = b2_axial_ * sigma * sigma - m2 * w * w;
  const Complex lambda = discriminant >= 0.0 ? Complex(std::sqrt(discriminant))
                                             : kI * std::copysign(std::sqrt(-discriminant), w);
  Roots result;
  auto wave = [&](Complex gamma, Complex& wavenumber, Complex& amplitude) {
    wavenumber = gamma * cos_ + sigma * sin_;
    const Complex normal = sigma * cos_ - gamma * sin_;
    amplitude = normal * normal / (2.0 * lambda * (k + wavenumber));
  };
  wave((m2 * cos_ * w + kI * lambda) / b2_axial_, result.down_wavenumber, result.down_amplitude);
  wave((m2 * cos_ * w - kI * lambda) / b2_axial_, result.up_wavenumber, result.up_amplitude);
  return result;
}

CompressibleKernel::Node CompressibleKernel::node(double sigma, double k, double weight) const {
  const Roots unsteady = roots(sigma, k);
  const Roots steady = roots(sigma, 0.0);
  Node n{weight,
         unsteady.down_wavenumber,
         unsteady.down_amplitude,
         unsteady.up_wavenumber,
         unsteady.up_amplitude,
         steady.down_wavenumber,
         steady.down_amplitude,
         steady.up_wavenumber,
         steady.up_amplitude};
  if (sigma == 0.0) {
    // beta = 0, r = 0 at k = 0: the steady principal value -j c b^2 sign(x0) / (2 B^2).
    const double plane = cos_ * b_ * b_ / (2.0 * b2_axial_);
    n.steady_down_wavenumber = n.steady_up_wavenumber = 0.0;
    n.steady_down_amplitude = -kI * plane;
    n.steady_up_amplitude = kI * plane;
    if (k == 0.0) {
      // The limit k -> 0+ of the plane wave: A = M sin^2 xi / (2 j (1 +- M cos xi)).
      const double s2 = sin_ * sin_;
      n.down_wavenumber = n.up_wavenumber = 0.0;
      n.down_amplitude = mach_ * s2 / (2.0 * kI * (1.0 + mach_ * cos_));
      n.up_amplitude = mach_ * s2 / (2.0 * kI * (1.0 - mach_ * cos_));
    }
  }
  return n;
}

// The terms beyond |sigma| = |start| in `direction`: the midpoint Euler-Maclaurin formula
//   sum_r g(sigma_r) = (1/h) int g d sigma + direction (h/24) g'(start),
// the integral on sigma = start e^v with Gauss-Legendre panels in v up to where
// exp(-Im(a) closest) is negligible.
void CompressibleKernel::add_tail(double start, double direction, double k, double closest,
                                  std::vector<Node>& tail) {
  const double h = 2.0 * kPi / pitch_;
  const double decay = b_ * cos_ / b2_axial_;  // Im(a)/|sigma| for large |sigma|
  const double farthest = kNegligible / (decay * closest);
  const double from = std::abs(start);
  if (farthest <= from) return;
  const double span = std::log(farthest / from);
  const double oscillation = std::abs(sin_) / (b_ * cos_);  // Re(a)/Im(a)
  const double panel = 0.5 / (1.0 + oscillation);
  const int panels = std::max(1, static_cast<int>(std::ceil(span / panel)));
  const QuadratureRule rule = composite_gauss_legendre(kTailRulePoints, panels, 0.0, span);
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double magnitude = from * std::exp(rule.nodes[i]);
    tail.push_back(node(direction * magnitude, k, rule.weights[i] * magnitude / h));
  }
  const double step = 1e-3 * h;
  const double slope_weight = direction * h / 24.0 / (2.0 * step);
  direct_.push_back(node(start + step, k, slope_weight));
  direct_.push_back(node(start - step, k, -slope_weight));
}

CompressibleKernel::Complex CompressibleKernel::steady_others(double x0) const {
  return -b_ / (2.0 * kPi) * steady_.others(x0);
}

CompressibleKernel::Complex CompressibleKernel::sum(std::span<const Node> nodes, double x0,
                                                    bool unsteady_minus_steady,
                                                    bool ordered) const {
  Complex total(0.0);
  const bool downstream = x0 > 0.0;
  for (const Node& n : nodes) {
    const Complex a = downstream ? n.down_wavenumber : n.up_wavenumber;
    const Complex a0 = downstream ? n.steady_down_wavenumber : n.steady_up_wavenumber;
    if (std::min(a.imag() * x0, a0.imag() * x0) > kNegligible) {
      if (ordered) break;
      continue;
    }
    Complex term = (downstream ? n.down_amplitude : n.up_amplitude) * std::exp(kI * a * x0);
    if (unsteady_minus_steady) {
      term -=
          (downstream ? n.steady_down_amplitude : n.steady_up_amplitude) * std::exp(kI * a0 * x0);
    }
    total += n.weight * term;
  }
  return total;
}

CompressibleKernel::Complex CompressibleKernel::acoustic_sum(double x0,
                                                             bool unsteady_minus_steady) const {
  const Complex total = sum(direct_, x0, unsteady_minus_steady, false) +
                        sum(tails_[0], x0, unsteady_minus_steady, true) +
                        sum(tails_[1], x0, unsteady_minus_steady, true);
  return -kI / pitch_ * total;
}

CompressibleKernel::Complex CompressibleKernel::local_terms(double x0) const {
  const double logarithm = std::log(std::abs(x0));
  const Complex wake = x0 > 0.0 ? wake_ * std::exp(-kI * k_ * x0) : Complex(0.0);
  return wake - log_ * logarithm - x_log_ * x0 * logarithm;
}

CompressibleKernel::Complex CompressibleKernel::remainder(double x0) const {
  return acoustic_sum(x0, true) + local_terms(x0);
}

Eigen::MatrixXcd CompressibleKernel::remainder_matrix(const std::vector<double>& field,
                                                      const std::vector<double>& source) const {
  // exp(-j a xi) stays far from overflow while |Im a| <= kSeparable on the unit chord.
  constexpr double kSeparable = 300.0;
  auto rate = [](const Node& n) {
    return std::max({std::abs(n.down_wavenumber.imag()), std::abs(n.up_wavenumber.imag()),
                     std::abs(n.steady_down_wavenumber.imag()),
                     std::abs(n.steady_up_wavenumber.imag())});
  };
  // The nodes of moderate decay rate: the direct ones and the first of each tail (ordered by
  // growing rate); the others are summed per pair.
  std::vector<const Node*> separable;
  std::vector<Node> per_pair;
  for (const Node& n : direct_) {
    if (rate(n) > kSeparable) {
      per_pair.push_back(n);
    } else {
      separable.push_back(&n);
    }
  }
  std::span<const Node> tails[2];
  for (int side = 0; side < 2; ++side) {
    std::size_t first = 0;
    while (first < tails_[side].size() && rate(tails_[side][first]) <= kSeparable) {
      separable.push_back(&tails_[side][first++]);
    }
    tails[side] = std::span<const Node>(tails_[side]).subspan(first);
  }

  // sum_n w_n [A_n exp(j a_n (x_a - xi_b)) - A0_n exp(j a0_n (x_a - xi_b))] on each side as
  // one matrix product: the field factors w A exp(j a x_a) times the source factors exp(-j a xi_b).
  const Eigen::Index rows = static_cast<Eigen::Index>(field.size());
  const Eigen::Index columns = static_cast<Eigen::Index>(source.size());
  const Eigen::Index count = static_cast<Eigen::Index>(separable.size());
  auto exponentials = [](Complex a, const std::vector<double>& points, double sign) {
    Eigen::VectorXcd e(static_cast<Eigen::Index>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) e(i) = std::exp(sign * kI * a * points[i]);
    return e;
  };
  // In blocks of nodes, so that the factors stay small (no fresh pages per call).
  constexpr Eigen::Index kBlock = 16;
  Eigen::MatrixXcd down = Eigen::MatrixXcd::Zero(rows, columns);
  Eigen::MatrixXcd up = Eigen::MatrixXcd::Zero(rows, columns);
  Eigen::MatrixXcd down_field(rows, 2 * kBlock), down_source(columns, 2 * kBlock);
  Eigen::MatrixXcd up_field(rows, 2 * kBlock), up_source(columns, 2 * kBlock);
  for (Eigen::Index begin = 0; begin < count; begin += kBlock) {
    const Eigen::Index size = std::min(kBlock, count - begin);
    for (Eigen::Index i = 0; i < size; ++i) {
      const Node& n = *separable[static_cast<std::size_t>(begin + i)];
      down_field.col(i) = n.weight * n.down_amplitude * exponentials(n.down_wavenumber, field, 1.0);
      down_field.col(size + i) =
          -n.weight * n.steady_down_amplitude * exponentials(n.steady_down_wavenumber, field, 1.0);
      down_source.col(i) = exponentials(n.down_wavenumber, source, -1.0);
      down_source.col(size + i) = exponentials(n.steady_down_wavenumber, source, -1.0);
      up_field.col(i) = n.weight * n.up_amplitude * exponentials(n.up_wavenumber, field, 1.0);
      up_field.col(size + i) =
          -n.weight * n.steady_up_amplitude * exponentials(n.steady_up_wavenumber, field, 1.0);
      up_source.col(i) = exponentials(n.up_wavenumber, source, -1.0);
      up_source.col(size + i) = exponentials(n.steady_up_wavenumber, source, -1.0);
    }
    down.noalias() += down_field.leftCols(2 * size) * down_source.leftCols(2 * size).transpose();
    up.noalias() += up_field.leftCols(2 * size) * up_source.leftCols(2 * size).transpose();
  }

  Eigen::MatrixXcd result(rows, columns);
  for (Eigen::Index j = 0; j < columns; ++j) {
    for (Eigen::Index a = 0; a < rows; ++a) {
      const double x0 = field[a] - source[j];
      const Complex total = (x0 > 0.0 ? down(a, j) : up(a, j)) + sum(per_pair, x0, true, false) +
                            sum(tails[0], x0, true, true) + sum(tails[1], x0, true, true);
      result(a, j) = -kI / pitch_ * total + local_terms(x0);
    }
  }
  return result;
}

}  // namespace indicial
