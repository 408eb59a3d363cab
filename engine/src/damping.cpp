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
  // Heights of the peaks that have a trough on either side, the last two of them.
  std::optional<Peak> earlier, later;
  for (std::size_t i = 1; i + 1 < extrema.size(); ++i) {
    if (!is_peak[i] || is_peak[i - 1] || is_peak[i + 1]) continue;
    earlier = later;
    later = Peak{extrema[i].t, extrema[i].x - 0.5 * (extrema[i - 1].x + extrema[i + 1].x)};
  }
  if (!earlier || !later || !(later->x > 0.0)) return std::nullopt;
  return positive_or_empty((later->t - earlier->t) / std::log(earlier->x / later->x));
}

std::optional<double> bending_decay_time(Complex lift_h, double mass, const FlowConditions& flow) {
  return positive_or_empty(-2.0 * mass / (flow.density * flow.velocity * flow.chord *
                                          lift_h.real()));
}

std::optional<double> torsion_decay_time(Complex moment_alpha, double inertia_elastic_axis,
                                         double omega, const FlowConditions& flow) {
  const double u = flow.velocity, c = flow.chord;
  return positive_or_empty(-2.0 * inertia_elastic_axis * omega /
                           (flow.density * u * u * c * c * moment_alpha.imag()));
}

}  // namespace indicial
