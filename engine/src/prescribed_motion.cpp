#include "indicial/prescribed_motion.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "blade_transform.h"
#include "indicial/input_error.h"
#include "indicial/nondimensional_range.h"
#include "lag_weights.h"

namespace indicial {
namespace {

// A not-a-knot cubic spline through samples y_i at spacing h, at the samples: its slope, its
// second derivative, and the second derivative corrected to fourth order (for the added mass).
struct Spline {
  std::vector<double> first, second, corrected_second;
};

Spline not_a_knot_spline(const std::vector<double>& y, double h) {
  const int n = static_cast<int>(y.size());
  // M_{i-1} + 4 M_i + M_{i+1} = 6 (y_{i-1} - 2 y_i + y_{i+1}) / h^2 for i = 1..n-2; not-a-knot
  // (M_0 = 2 M_1 - M_2 and its mirror) turns rows 1 and n-2 into 6 M = rhs.
  std::vector<double> m(n, 0.0), rhs(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) rhs[i] = 6.0 * (y[i - 1] - 2.0 * y[i] + y[i + 1]) / (h * h);
  m[1] = rhs[1] / 6.0;
  m[n - 2] = rhs[n - 2] / 6.0;
  if (n > 4) {  // tridiagonal (1, 4, 1) for rows 2..n-3 (Thomas algorithm)
    rhs[2] -= m[1];
    rhs[n - 3] -= m[n - 2];
    std::vector<double> diagonal(n, 4.0);
    for (int i = 3; i <= n - 3; ++i) {
      const double factor = 1.0 / diagonal[i - 1];
      diagonal[i] -= factor;
      rhs[i] -= factor * rhs[i - 1];
    }
    m[n - 3] = rhs[n - 3] / diagonal[n - 3];
    for (int i = n - 4; i >= 2; --i) m[i] = (rhs[i] - m[i + 1]) / diagonal[i];
  }
  m[0] = 2.0 * m[1] - m[2];
  m[n - 1] = 2.0 * m[n - 2] - m[n - 3];

  Spline spline;
  // On a uniform grid M_i = y"_i - h^2/12 y""_i + O(h^4): correct with the second difference.
  spline.second = m;
  spline.corrected_second = m;
  for (int i = 1; i + 1 < n; ++i) {
    spline.corrected_second[i] += (m[i - 1] - 2.0 * m[i] + m[i + 1]) / 12.0;
  }
  spline.first.resize(n);
  for (int i = 0; i + 1 < n; ++i) {
    spline.first[i] = (y[i + 1] - y[i]) / h - h * (2.0 * m[i] + m[i + 1]) / 6.0;
  }
  spline.first[n - 1] = (y[n - 1] - y[n - 2]) / h + h * (m[n - 2] + 2.0 * m[n - 1]) / 6.0;
  return spline;
}

// Per blade and sample the transformed quantities of one DOF.
struct WaveSeries {
  std::vector<Complex> value, first, second, corrected_second;  // [sample * nl + l]
};

WaveSeries wave_series(const std::vector<std::vector<double>>& motion, double scale, double ds,
                       detail::BladeTransform& transform) {
  const int blades = transform.blades(), nl = transform.ibpa_count();
  const int samples = static_cast<int>(motion[0].size());
  std::vector<Spline> splines;
  std::vector<std::vector<double>> scaled(blades);
  for (int n = 0; n < blades; ++n) {
    for (double value : motion[n]) scaled[n].push_back(value * scale);
    splines.push_back(not_a_knot_spline(scaled[n], ds));
  }
  WaveSeries series;
  for (auto* v : {&series.value, &series.first, &series.second, &series.corrected_second}) {
    v->assign(static_cast<std::size_t>(samples) * nl, 0.0);
  }
  std::vector<double> across(blades);
  auto transform_at = [&](int i, std::vector<Complex>& out, auto&& pick) {
    for (int n = 0; n < blades; ++n) across[n] = pick(n);
    transform.forward(across.data(), &out[static_cast<std::size_t>(i) * nl]);
  };
  for (int i = 0; i < samples; ++i) {
    transform_at(i, series.value, [&](int n) { return scaled[n][i]; });
    transform_at(i, series.first, [&](int n) { return splines[n].first[i]; });
    transform_at(i, series.second, [&](int n) { return splines[n].second[i]; });
    transform_at(i, series.corrected_second, [&](int n) { return splines[n].corrected_second[i]; });
  }
  return series;
}

void validate(const PrescribedMotion& motion, int blades) {
  if (!(motion.time_step > 0.0)) throw std::invalid_argument("time_step must be positive");
  if (static_cast<int>(motion.h.size()) != blades ||
      static_cast<int>(motion.alpha.size()) != blades) {
    throw std::invalid_argument("h and alpha need one history per blade (" +
                                std::to_string(blades) + ")");
  }
  const std::size_t samples = motion.h[0].size();
  if (samples < 4) throw std::invalid_argument("a motion history needs at least 4 samples");
  for (int n = 0; n < blades; ++n) {
    if (motion.h[n].size() != samples || motion.alpha[n].size() != samples) {
      throw std::invalid_argument("every h and alpha history needs the same number of samples");
    }
  }
}

// Forces that outgrow floating point come from a dynamic pressure or from sample derivatives
// (differences over the time step) beyond its range.
void check_finite(const PrescribedMotionForces& forces, const FlowConditions& flow) {
  for (const BladeForces& blade : forces.blades) {
    for (const auto* series : {&blade.lift, &blade.moment}) {
      for (double value : *series) {
        if (std::isfinite(value)) continue;
        const double u = flow.velocity;
        if (!std::isfinite(EngineUnits(flow).moment)) {
          throw InputError("flow/velocity",
                           "the dynamic pressure rho U^2 is not a finite number "
                           "at " +
                               std::to_string(u) + " m/s: lower flow/velocity");
        }
        throw InputError("motion/time_step",
                         "the motion's rates (sample differences over the time step) exceed the "
                         "range of floating-point numbers: raise motion/time_step");
      }
    }
  }
}

}  // namespace

PrescribedMotionForces prescribed_motion_forces(const RotorAeroModel& model,
                                                const FlowConditions& flow,
                                                const PrescribedMotion& motion, bool coupling) {
  validate_scales(flow);
  const int blades = model.blades();
  validate(motion, blades);
  const int samples = static_cast<int>(motion.h[0].size());
  const EngineUnits units(flow);
  const double ds = motion.time_step * units.rate;
  detail::BladeTransform transform(blades);
  const int nl = transform.ibpa_count();
  const AeroStateSpace aero = realise(model, coupling, nl);
  const WaveSeries h = wave_series(motion.h, 1.0 / units.length, ds, transform);
  const WaveSeries alpha = wave_series(motion.alpha, 1.0, ds, transform);

  // Lag inputs u and their slopes u': (h', h'') for bending channels, (alpha, alpha') for
  // pitching ones; on each interval the spline makes u the cubic of these end values and slopes.
  auto input = [&](const LagChannel& channel, int i) {
    const auto& series = channel.dof == 0 ? h.first : alpha.value;
    return series[static_cast<std::size_t>(i) * nl + channel.ibpa];
  };
  auto slope = [&](const LagChannel& channel, int i) {
    const auto& series = channel.dof == 0 ? h.second : alpha.first;
    return series[static_cast<std::size_t>(i) * nl + channel.ibpa];
  };
  std::vector<Complex> lag(aero.channels.size(), 0.0);
  std::vector<detail::CubicInputWeights> weights;
  for (std::size_t k = 0; k < lag.size(); ++k) {
    const LagChannel& channel = aero.channels[k];
    if (channel.decay_rate.imag() != 0.0) {
      throw InputError("fit",
                       "prescribed motion takes real-lag aerodynamics only, not "
                       "damped-harmonic terms");
    }
    const double mu = channel.decay_rate.real();
    if (channel.dof == 1) lag[k] = alpha.value[channel.ibpa] / mu;
    weights.push_back(detail::cubic_input_weights(mu, ds));
  }

  PrescribedMotionForces result;
  result.blades.resize(blades);
  std::vector<Complex> lift(nl), moment(nl);
  std::vector<double> blade_force(blades);
  for (int i = 0; i < samples; ++i) {
    result.t.push_back(i * motion.time_step);
    const std::size_t at = static_cast<std::size_t>(i) * nl;
    for (int l = 0; l < nl; ++l) {
      const Eigen::Vector2cd x(h.value[at + l], alpha.value[at + l]);
      const Eigen::Vector2cd v(h.first[at + l], alpha.first[at + l]);
      const Eigen::Vector2cd a(h.corrected_second[at + l], alpha.corrected_second[at + l]);
      const Eigen::Vector2cd f =
          aero.position_gain[l] * x + aero.velocity_gain[l] * v + aero.added_mass[l] * a;
      lift[l] = f[0];
      moment[l] = f[1];
    }
    for (std::size_t k = 0; k < lag.size(); ++k) {
      const LagChannel& channel = aero.channels[k];
      (channel.force == 0 ? lift : moment)[channel.ibpa] += channel.gain * lag[k];
    }
    transform.inverse(lift.data(), blade_force.data());
    for (int n = 0; n < blades; ++n) result.blades[n].lift.push_back(blade_force[n] * units.lift);
    transform.inverse(moment.data(), blade_force.data());
    for (int n = 0; n < blades; ++n)
      result.blades[n].moment.push_back(blade_force[n] * units.moment);
    if (i + 1 == samples) break;
    for (std::size_t k = 0; k < lag.size(); ++k) {
      const LagChannel& channel = aero.channels[k];
      const detail::CubicInputWeights& w = weights[k];
      lag[k] = w.decay * lag[k] + w.start * input(channel, i) + w.end * input(channel, i + 1) +
               w.start_slope * slope(channel, i) + w.end_slope * slope(channel, i + 1);
    }
  }
  check_finite(result, flow);
  return result;
}

}  // namespace indicial
