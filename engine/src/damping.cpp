#include "indicial/damping.h"

#include <cmath>
#include <stdexcept>

namespace indicial {
namespace {

struct Peak {
  double t = 0.0;
  double x = 0.0;
};

// The vertex of the parabola through (t[i-1], x[i-1]), (t[i], x[i]), (t[i+1], x[i+1]).
Peak refine(const std::vector<double>& t, const std::vector<double>& x, std::size_t i) {
  const double t0 = t[i - 1] - t[i], t2 = t[i + 1] - t[i];
  const double d0 = (x[i - 1] - x[i]) / t0, d2 = (x[i + 1] - x[i]) / t2;
  const double curvature = (d2 - d0) / (t2 - t0);  // x = x_i + b (t - t_i) + curvature (t - t_i)^2
  const double slope = d0 - curvature * t0;
  if (curvature == 0.0) return {t[i], x[i]};
  const double offset = -slope / (2.0 * curvature);
  return {t[i] + offset, x[i] + 0.5 * slope * offset};
}

std::optional<double> positive_or_empty(double value) {
  if (value > 0.0 && std::isfinite(value)) return value;
  return std::nullopt;
}

}  // namespace

std::optional<double> decay_time_from_peaks(const std::vector<double>& t,
                                            const std::vector<double>& x) {
  if (t.size() != x.size()) throw std::invalid_argument("t and x must have the same length");
  // Alternating refined extrema; troughs stored with their sign.
  std::vector<Peak> extrema;
  std::vector<bool> is_peak;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const bool peak = x[i] > x[i - 1] && x[i] >= x[i + 1];
    const bool trough = x[i] < x[i - 1] && x[i] <= x[i + 1];
    if (peak || trough) {
      extrema.push_back(refine(t, x, i));
      is_peak.push_back(peak);
    }
  }
  // Heights of the peaks that have a trough on either side (and of the troughs between peaks,
  // measured downwards), the last two of each kind; the kind whose pair ends later is used, so
  // a record and its mirror image give the same answer.
  std::optional<Peak> pair[2][2];  // [kind: peak, trough][earlier, later]
  for (std::size_t i = 1; i + 1 < extrema.size(); ++i) {
    if (is_peak[i - 1] == is_peak[i] || is_peak[i + 1] == is_peak[i]) continue;
    const int kind = is_peak[i] ? 0 : 1;
    const double height = extrema[i].x - 0.5 * (extrema[i - 1].x + extrema[i + 1].x);
    pair[kind][0] = pair[kind][1];
    pair[kind][1] = Peak{extrema[i].t, kind == 0 ? height : -height};
  }
  const bool troughs_later =
      pair[1][1] && (!pair[0][0] || !pair[0][1] || (pair[1][0] && pair[1][1]->t > pair[0][1]->t));
  const std::optional<Peak>& earlier = pair[troughs_later ? 1 : 0][0];
  const std::optional<Peak>& later = pair[troughs_later ? 1 : 0][1];
  if (!earlier || !later || !(later->x > 0.0)) return std::nullopt;
  return positive_or_empty((later->t - earlier->t) / std::log(earlier->x / later->x));
}

std::optional<double> bending_decay_time(Complex lift_h, double mass, const FlowConditions& flow) {
  return positive_or_empty(-2.0 * mass /
                           (flow.density * flow.velocity * flow.chord * lift_h.real()));
}

std::optional<double> torsion_decay_time(Complex moment_alpha, double inertia_elastic_axis,
                                         double omega, const FlowConditions& flow) {
  const double u = flow.velocity, c = flow.chord;
  return positive_or_empty(-2.0 * inertia_elastic_axis * omega /
                           (flow.density * u * u * c * c * moment_alpha.imag()));
}

namespace {

// The single-DOF flutter equation of section 9 with the coefficient value C given:
//   bending: m p^2 - rho U c C p + K_h = 0,   torsion: I p^2 + K_a - rho U^2 c^2 C = 0.
struct SingleDofEquation {
  bool bending;
  double inertia, stiffness;  // m or I about the elastic axis; K_h or K_a
  double rho, u, c;

  SingleDofEquation(SingleDof dof, const BladeProperties& blade, const FlowConditions& flow)
      : bending(dof == SingleDof::bending),
        inertia(bending ? blade.mass : inertia_about_elastic_axis(blade)),
        stiffness(bending ? blade.bending_stiffness : blade.torsion_stiffness),
        rho(flow.density),
        u(flow.velocity),
        c(flow.chord) {}

  // The root of positive frequency of a p^2 + b p + k = 0.
  Complex root(Complex coefficient) const {
    const Complex b = bending ? -rho * u * c * coefficient : Complex(0.0);
    const Complex k = bending ? Complex(stiffness) : stiffness - rho * u * u * c * c * coefficient;
    const Complex root = std::sqrt(b * b - 4.0 * inertia * k);
    return std::max((-b + root) / (2.0 * inertia), (-b - root) / (2.0 * inertia),
                    [](Complex x, Complex y) { return x.imag() < y.imag(); });
  }
};

constexpr int kMaxIterations = 100;
// The continued root settles to the round-off of the second differences (about 1e-14 / step^2
// of C, times g^2), not to 1e-12: p is taken when it changes by at most this, relatively.
constexpr double kContinuedSettling = 1e-9;

}  // namespace

InAirDecay in_air_decay_time(SingleDof dof, const std::function<Complex(double k)>& coefficient,
                             const BladeProperties& blade, const FlowConditions& flow) {
  validate(blade);
  validate(flow);
  const SingleDofEquation equation(dof, blade, flow);
  InAirDecay result;
  result.omega = std::sqrt(equation.stiffness / equation.inertia);
  Complex coefficient_at_omega;
  while (result.iterations < kMaxIterations) {
    coefficient_at_omega = coefficient(result.omega * equation.c / equation.u);
    ++result.iterations;
    const double next = equation.root(coefficient_at_omega).imag();
    if (!(next > 0.0) || !std::isfinite(next)) return result;
    const bool settled = std::abs(next - result.omega) <= 1e-12 * next;
    result.omega = next;
    if (settled) {
      result.converged = true;
      break;
    }
  }
  if (!result.converged) return result;
  result.decay_time = equation.bending ? bending_decay_time(coefficient_at_omega, blade.mass, flow)
                                       : torsion_decay_time(coefficient_at_omega, equation.inertia,
                                                            result.omega, flow);
  return result;
}

InAirDecay complex_frequency_decay_time(SingleDof dof,
                                        const std::function<Complex(double k)>& coefficient,
                                        const BladeProperties& blade, const FlowConditions& flow,
                                        double step) {
  validate(blade);
  validate(flow);
  if (!(step > 0.0)) throw std::invalid_argument("the difference step must be > 0");
  const SingleDofEquation equation(dof, blade, flow);
  InAirDecay result;
  Complex p(0.0, std::sqrt(equation.stiffness / equation.inertia));
  while (result.iterations < kMaxIterations) {
    // k + j g = -j p c / U: the reduced frequency of the decaying motion exp(p t), reached from
    // the centre m of the difference stencil (m = k, or m = step near k = 0) by delta.
    const double k = p.imag() * equation.c / equation.u;
    const double centre_k = std::max(k, step);
    const Complex delta(k - centre_k, -p.real() * equation.c / equation.u);
    const Complex lower = coefficient(centre_k - step), centre = coefficient(centre_k),
                  upper = coefficient(centre_k + step);
    result.iterations += 3;
    // C(m + delta) = C(m) + delta C'(m) + delta^2 C''(m) / 2.
    const Complex slope = (upper - lower) / (2.0 * step);
    const Complex curvature = (upper - 2.0 * centre + lower) / (step * step);
    const Complex continued = centre + delta * slope + 0.5 * delta * delta * curvature;
    const Complex next = equation.root(continued);
    if (!(next.imag() > 0.0) || !std::isfinite(std::abs(next))) return result;
    const bool settled = std::abs(next - p) <= kContinuedSettling * std::abs(next);
    p = next;
    if (settled) {
      result.converged = true;
      break;
    }
  }
  result.omega = p.imag();
  if (result.converged && p.real() < 0.0) result.decay_time = -1.0 / p.real();
  return result;
}

}  // namespace indicial
