#include "indicial/march.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "blade_transform.h"
#include "indicial/cascade.h"
#include "lag_weights.h"
#include "rotor_structure.h"

namespace indicial {
namespace {

using Eigen::VectorXcd;

constexpr int kMaxMassIterations = 200;
constexpr double kMassTolerance = 1e-15;  // relative change of the accelerations

std::vector<double> blade_values(const std::vector<double>& values, int blades, double scale,
                                 const char* name) {
  if (values.empty()) return std::vector<double>(blades, 0.0);
  if (static_cast<int>(values.size()) != blades) {
    throw std::invalid_argument(std::string("initial ") + name + " needs " +
                                std::to_string(blades) + " entries, has " +
                                std::to_string(values.size()));
  }
  std::vector<double> scaled(values);
  for (double& value : scaled) value *= scale;
  return scaled;
}

void validate(const MarchSettings& settings) {
  if (settings.steps < 1) throw std::invalid_argument("steps must be at least 1");
  if (!(settings.end_time > 0.0) || !std::isfinite(settings.end_time)) {
    throw std::invalid_argument("end_time must be positive");
  }
  if (settings.output_every < 1) throw std::invalid_argument("output_every must be at least 1");
  if (settings.history_steps) {
    if (settings.convolution != MarchSettings::Convolution::direct) {
      throw std::invalid_argument("history_steps applies to the direct convolution only");
    }
    if (*settings.history_steps < 1) {
      throw std::invalid_argument("history_steps must be at least 1");
    }
  }
}

// RK4 march of the rotor in IBPA coordinates. State z (complex, half spectrum l = 0..nl-1):
// [H_l, A_l, H_l', A_l', y_c] with y_c the lag states (recursive convolution only).
class RotorMarcher {
 public:
  RotorMarcher(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
               const RotorAeroModel& model, const InitialConditions& initial,
               const MarchSettings& settings, const std::optional<EngineOrderForcing>& forcing);

  MarchResult run(const ProgressCallback& progress);

 private:
  enum class Stage { start, half, end };  // where in the step the stage sits (direct weights)

  bool direct() const { return settings_.convolution == MarchSettings::Convolution::direct; }
  void sum_history(int step);
  void derivative(double s, const VectorXcd& z, Stage stage, VectorXcd& dz, bool record);
  void lag_values(const VectorXcd& z, Stage stage);
  void external_forcing(double s);
  void solve_accelerations(const VectorXcd& z, VectorXcd& dz);
  void record(double s, const VectorXcd& z, const VectorXcd& dz);
  void store_inputs(int step, const VectorXcd& z);
  int check_interval() const;

  MarchSettings settings_;
  FlowConditions flow_;
  int blades_;
  int nl_;  // phase angles kept
  int nc_;  // lag channels
  double ds_;
  AeroStateSpace aero_;
  detail::RotorStructure structure_;
  detail::BladeTransform transform_;
  std::vector<Eigen::Matrix2cd> inverse_mass_;  // (M_mean - A_l)^-1
  std::vector<int> channel_input_;  // index into the per-IBPA inputs [H_l', A_l] = 2 l + dof

  // Direct convolution: stored inputs [input][step], exponential weights per channel.
  int history_length_ = 0;
  std::vector<Complex> input_history_;
  std::vector<double> decay_step_, decay_half_;
  std::vector<double> weight0_half_, weight1_half_, weight0_step_, weight1_step_;
  std::vector<Complex> history_sum_;
  std::vector<Complex> initial_pitch_;  // A_l(0), the steady state before the start

  // Engine-order forcing in IBPA coordinates.
  int forcing_ibpa_ = -1;
  int forcing_sign_ = 0;  // +1: (amp/2) exp(j w s); -1: (amp/2) exp(-j w s); 0: amp cos(w s)
  double forcing_frequency_ = 0.0;
  Complex forcing_amplitude_[2];

  VectorXcd z_, k1_, k2_, k3_, k4_, stage_state_;
  std::vector<Complex> lag_, force_lift_, force_moment_, external_lift_, external_moment_;
  std::vector<Complex> correction_h_, correction_a_, wave_force_;
  std::vector<double> blade_h_, blade_a_, blade_acc_h_, blade_acc_a_, blade_new_h_,
      blade_new_a_, blade_c_h_, blade_c_a_;
  long mass_iterations_ = 0;
  long mass_solves_ = 0;
  int mass_iterations_max_ = 0;

  MarchResult result_;
};

RotorMarcher::RotorMarcher(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
                           const RotorAeroModel& model, const InitialConditions& initial,
                           const MarchSettings& settings,
                           const std::optional<EngineOrderForcing>& forcing)
    : settings_(settings),
      flow_(flow),
      blades_(model.blades()),
      nl_(blades_ / 2 + 1),
      ds_(settings.end_time / settings.steps * flow.velocity / flow.chord),
      aero_(realise(model, settings.coupling, blades_ / 2 + 1)),
      structure_(blades, flow),
      transform_(blades_) {
  nc_ = static_cast<int>(aero_.channels.size());
  if (static_cast<int>(blades.size()) != blades_) {
    throw std::invalid_argument("the rotor has " + std::to_string(blades.size()) +
                                " blades but the aerodynamic model " + std::to_string(blades_) +
                                " phase angles");
  }
  for (int l = 0; l < nl_; ++l) {
    inverse_mass_.push_back((structure_.mean.mass.cast<Complex>() - aero_.added_mass[l]).inverse());
  }
  if (structure_.mass_mistuned) {
    double inverse_norm = 0.0;
    for (const auto& inverse : inverse_mass_) {
      inverse_norm = std::max(inverse_norm, inverse.operatorNorm());
    }
    const double contraction = inverse_norm * structure_.largest_mass_deviation;
    if (contraction >= 1.0) {
      throw std::invalid_argument(
          "the blades' mass matrices differ too much from their mean for the mass iteration "
          "(contraction bound " + std::to_string(contraction) + " >= 1)");
    }
  }
  for (const LagChannel& channel : aero_.channels) {
    channel_input_.push_back(2 * channel.ibpa + channel.dof);
  }

  // Initial state: displacements and impulsive velocities, lag states at the steady flow.
  const double c = flow.chord, u = flow.velocity;
  const auto h = blade_values(initial.h, blades_, 1.0 / c, "h");
  const auto alpha = blade_values(initial.alpha, blades_, 1.0, "alpha");
  const auto h_dot = blade_values(initial.h_dot, blades_, 1.0 / u, "h_dot");
  const auto alpha_dot = blade_values(initial.alpha_dot, blades_, c / u, "alpha_dot");
  const int size = 4 * nl_ + nc_;
  z_ = VectorXcd::Zero(size);
  transform_.forward(h.data(), z_.data());
  transform_.forward(alpha.data(), z_.data() + nl_);
  transform_.forward(h_dot.data(), z_.data() + 2 * nl_);
  transform_.forward(alpha_dot.data(), z_.data() + 3 * nl_);
  initial_pitch_.assign(z_.data() + nl_, z_.data() + 2 * nl_);
  for (int i = 0; i < nc_; ++i) {
    const LagChannel& channel = aero_.channels[i];
    if (channel.dof == 1) z_[4 * nl_ + i] = initial_pitch_[channel.ibpa] / channel.decay_rate;
  }
  k1_ = k2_ = k3_ = k4_ = stage_state_ = VectorXcd::Zero(size);

  lag_.assign(nc_, 0.0);
  force_lift_.assign(nl_, 0.0);
  force_moment_.assign(nl_, 0.0);
  external_lift_.assign(nl_, 0.0);
  external_moment_.assign(nl_, 0.0);
  correction_h_.assign(nl_, 0.0);
  correction_a_.assign(nl_, 0.0);
  wave_force_.assign(nl_, 0.0);
  for (auto* v : {&blade_h_, &blade_a_, &blade_acc_h_, &blade_acc_a_, &blade_new_h_,
                  &blade_new_a_, &blade_c_h_, &blade_c_a_}) {
    v->assign(blades_, 0.0);
  }

  if (direct()) {
    history_length_ = settings.steps + 1;
    input_history_.assign(static_cast<std::size_t>(2 * nl_) * history_length_, 0.0);
    history_sum_.assign(nc_, 0.0);
    for (const LagChannel& channel : aero_.channels) {
      const auto half = detail::exponential_weights(channel.decay_rate, 0.5 * ds_);
      const auto full = detail::exponential_weights(channel.decay_rate, ds_);
      decay_half_.push_back(half.decay);
      weight0_half_.push_back(half.start);
      weight1_half_.push_back(half.end);
      decay_step_.push_back(full.decay);
      weight0_step_.push_back(full.start);
      weight1_step_.push_back(full.end);
    }
    store_inputs(0, z_);
  }

  if (forcing) {
    const int b = blades_;
    const int wave = ((-forcing->engine_order) % b + b) % b;
    const int mirror = (b - wave) % b;
    forcing_sign_ = wave == mirror ? 0 : (wave < nl_ ? 1 : -1);
    forcing_ibpa_ = wave < nl_ ? wave : mirror;
    forcing_frequency_ = 2.0 * kPi * forcing->frequency_hz * c / u;
    const double q = flow.density * u * u * c;
    const double share = forcing_sign_ == 0 ? 1.0 : 0.5;
    forcing_amplitude_[0] = share * forcing->lift_amplitude / q;
    forcing_amplitude_[1] = share * forcing->moment_amplitude / (q * c);
  }

  const int every = settings.output_every;
  const int samples = settings.steps / every + 1 + (settings.steps % every != 0 ? 1 : 0);
  result_.t.reserve(samples);
  result_.blades.resize(blades_);
  for (BladeHistory& history : result_.blades) {
    for (auto* v : {&history.h, &history.alpha, &history.lift, &history.moment}) {
      v->reserve(samples);
    }
  }
}

void RotorMarcher::store_inputs(int step, const VectorXcd& z) {
  for (int l = 0; l < nl_; ++l) {
    input_history_[static_cast<std::size_t>(2 * l) * history_length_ + step] = z[2 * nl_ + l];
    input_history_[static_cast<std::size_t>(2 * l + 1) * history_length_ + step] = z[nl_ + l];
  }
}

// y_c(s_n) = int exp(-mu (s_n - sigma)) u(sigma) dsigma over the history window, u linear
// between samples, plus the steady state before s = 0 (pitching inputs only).
void RotorMarcher::sum_history(int step) {
  const int window = settings_.history_steps ? *settings_.history_steps : step;
  const int first = std::max(0, step - window);
  for (int i = 0; i < nc_; ++i) {
    const Complex* u = &input_history_[static_cast<std::size_t>(channel_input_[i]) *
                                       history_length_];
    const double decay = decay_step_[i], w0 = weight0_step_[i], w1 = weight1_step_[i];
    Complex sum = 0.0;
    for (int k = first; k < step; ++k) sum = sum * decay + (w0 * u[k] + w1 * u[k + 1]);
    const LagChannel& channel = aero_.channels[i];
    const bool bounded = settings_.history_steps.has_value();
    if (channel.dof == 1 && (!bounded || step < window)) {
      const double mu = channel.decay_rate;
      const double outside = bounded ? std::exp(-mu * window * ds_) : 0.0;
      sum += initial_pitch_[channel.ibpa] / mu * (std::exp(-mu * step * ds_) - outside);
    }
    history_sum_[i] = sum;
  }
}

void RotorMarcher::lag_values(const VectorXcd& z, Stage stage) {
  if (!direct()) {
    for (int i = 0; i < nc_; ++i) lag_[i] = z[4 * nl_ + i];
    return;
  }
  if (stage == Stage::start) {
    for (int i = 0; i < nc_; ++i) lag_[i] = history_sum_[i];
    return;
  }
  const bool half = stage == Stage::half;
  const auto& decay = half ? decay_half_ : decay_step_;
  const auto& w0 = half ? weight0_half_ : weight0_step_;
  const auto& w1 = half ? weight1_half_ : weight1_step_;
  const int step = static_cast<int>(result_.steps);
  for (int i = 0; i < nc_; ++i) {
    const LagChannel& channel = aero_.channels[i];
    const Complex now = channel.dof == 0 ? z[2 * nl_ + channel.ibpa] : z[nl_ + channel.ibpa];
    const Complex start = input_history_[static_cast<std::size_t>(channel_input_[i]) *
                                             history_length_ + step];
    lag_[i] = decay[i] * history_sum_[i] + w0[i] * start + w1[i] * now;
  }
}

void RotorMarcher::external_forcing(double s) {
  if (forcing_ibpa_ < 0) return;
  const double phase = forcing_frequency_ * s;
  const Complex wave = forcing_sign_ == 0 ? Complex(std::cos(phase), 0.0)
                                          : std::polar(1.0, forcing_sign_ * phase);
  external_lift_[forcing_ibpa_] = forcing_amplitude_[0] * wave;
  external_moment_[forcing_ibpa_] = forcing_amplitude_[1] * wave;
}

void RotorMarcher::derivative(double s, const VectorXcd& z, Stage stage, VectorXcd& dz,
                              bool record_sample) {
  lag_values(z, stage);
  const Complex* h = z.data();
  const Complex* a = h + nl_;
  const Complex* hv = a + nl_;
  const Complex* av = hv + nl_;
  // Quasi-steady and lag forces per IBPA (added mass excluded).
  for (int l = 0; l < nl_; ++l) {
    const auto& p = aero_.position_gain[l];
    const auto& v = aero_.velocity_gain[l];
    force_lift_[l] = p(0, 1) * a[l] + v(0, 0) * hv[l] + v(0, 1) * av[l];
    force_moment_[l] = p(1, 1) * a[l] + v(1, 0) * hv[l] + v(1, 1) * av[l];
  }
  for (int i = 0; i < nc_; ++i) {
    const LagChannel& channel = aero_.channels[i];
    auto& force = channel.force == 0 ? force_lift_ : force_moment_;
    force[channel.ibpa] += channel.gain * lag_[i];
  }
  external_forcing(s);
  solve_accelerations(z, dz);
  dz.segment(0, 2 * nl_) = z.segment(2 * nl_, 2 * nl_);
  if (!direct()) {
    for (int i = 0; i < nc_; ++i) {
      const LagChannel& channel = aero_.channels[i];
      const Complex input = channel.dof == 0 ? hv[channel.ibpa] : a[channel.ibpa];
      dz[4 * nl_ + i] = -channel.decay_rate * z[4 * nl_ + i] + input;
    }
  }
  if (record_sample) record(s, z, dz);
}

// (M_mean - A_l) X_l'' = F_l + E_l - K_mean X_l - FFT_l(dK x + dM x''), the last term iterated
// to round-off from the previous accelerations when the masses are mistuned.
void RotorMarcher::solve_accelerations(const VectorXcd& z, VectorXcd& dz) {
  const Complex* h = z.data();
  const Complex* a = h + nl_;
  Complex* acc_h = dz.data() + 2 * nl_;
  Complex* acc_a = acc_h + nl_;
  const Eigen::Matrix2d& k = structure_.mean.stiffness;
  if (structure_.mistuned()) {
    transform_.inverse(h, blade_h_.data());
    transform_.inverse(a, blade_a_.data());
  }
  auto solve = [&]() {
    for (int l = 0; l < nl_; ++l) {
      const Complex rl = force_lift_[l] + external_lift_[l] - k(0, 0) * h[l] - correction_h_[l];
      const Complex rm = force_moment_[l] + external_moment_[l] - k(1, 1) * a[l] -
                         correction_a_[l];
      const auto& inverse = inverse_mass_[l];
      acc_h[l] = inverse(0, 0) * rl + inverse(0, 1) * rm;
      acc_a[l] = inverse(1, 0) * rl + inverse(1, 1) * rm;
    }
  };
  auto correct = [&](const std::vector<double>& acc_blade_h,
                     const std::vector<double>& acc_blade_a) {
    for (int n = 0; n < blades_; ++n) {
      const auto& dk = structure_.stiffness_deviation[n];
      const auto& dm = structure_.mass_deviation[n];
      blade_c_h_[n] = dk(0, 0) * blade_h_[n] + dm(0, 0) * acc_blade_h[n] +
                      dm(0, 1) * acc_blade_a[n];
      blade_c_a_[n] = dk(1, 1) * blade_a_[n] + dm(1, 0) * acc_blade_h[n] +
                      dm(1, 1) * acc_blade_a[n];
    }
    transform_.forward(blade_c_h_.data(), correction_h_.data());
    transform_.forward(blade_c_a_.data(), correction_a_.data());
  };
  if (!structure_.mass_mistuned) {
    if (structure_.mistuned()) correct(blade_acc_h_, blade_acc_a_);
    solve();
    return;
  }
  int iterations = 0;
  double previous_change = std::numeric_limits<double>::infinity();
  while (true) {
    correct(blade_acc_h_, blade_acc_a_);
    solve();
    ++iterations;
    transform_.inverse(acc_h, blade_new_h_.data());
    transform_.inverse(acc_a, blade_new_a_.data());
    double change = 0.0, size = 0.0;
    for (int n = 0; n < blades_; ++n) {
      change = std::max({change, std::abs(blade_new_h_[n] - blade_acc_h_[n]),
                         std::abs(blade_new_a_[n] - blade_acc_a_[n])});
      size = std::max({size, std::abs(blade_new_h_[n]), std::abs(blade_new_a_[n])});
    }
    blade_acc_h_.swap(blade_new_h_);
    blade_acc_a_.swap(blade_new_a_);
    if (change <= kMassTolerance * size || change >= previous_change ||
        iterations == kMaxMassIterations) {
      break;
    }
    previous_change = change;
  }
  mass_iterations_ += iterations;
  ++mass_solves_;
  mass_iterations_max_ = std::max(mass_iterations_max_, iterations);
}

void RotorMarcher::record(double s, const VectorXcd& z, const VectorXcd& dz) {
  const double c = flow_.chord, u = flow_.velocity;
  const double q = flow_.density * u * u * c;
  result_.t.push_back(s * c / u);
  transform_.inverse(z.data(), blade_new_h_.data());
  transform_.inverse(z.data() + nl_, blade_new_a_.data());
  for (int n = 0; n < blades_; ++n) {
    result_.blades[n].h.push_back(blade_new_h_[n] * c);
    result_.blades[n].alpha.push_back(blade_new_a_[n]);
  }
  const Complex* acc_h = dz.data() + 2 * nl_;
  const Complex* acc_a = acc_h + nl_;
  for (int row = 0; row < 2; ++row) {
    const auto& force = row == 0 ? force_lift_ : force_moment_;
    for (int l = 0; l < nl_; ++l) {
      const auto& m = aero_.added_mass[l];
      wave_force_[l] = force[l] + m(row, 0) * acc_h[l] + m(row, 1) * acc_a[l];
    }
    transform_.inverse(wave_force_.data(), blade_new_h_.data());
    for (int n = 0; n < blades_; ++n) {
      auto& series = row == 0 ? result_.blades[n].lift : result_.blades[n].moment;
      series.push_back(blade_new_h_[n] * (row == 0 ? q : q * c));
    }
  }
}

int RotorMarcher::check_interval() const {
  // About 2e5 complex updates between checks (well under a millisecond), and 1% of the run.
  const long work = 4L * (4 * nl_ + nc_) + (direct() ? static_cast<long>(nc_) *
                                                          (settings_.history_steps
                                                               ? *settings_.history_steps
                                                               : settings_.steps / 2)
                                                    : 0L);
  const long by_work = std::max(1L, 200000L / std::max(1L, work));
  return static_cast<int>(std::clamp<long>(by_work, 1, std::max(1, settings_.steps / 100)));
}

MarchResult RotorMarcher::run(const ProgressCallback& progress) {
  const auto started = std::chrono::steady_clock::now();
  const int steps = settings_.steps;
  const int every = settings_.output_every;
  const int interval = check_interval();
  int step = 0;
  for (; step < steps; ++step) {
    if (progress && step % interval == 0 && !progress(static_cast<double>(step) / steps)) {
      result_.cancelled = true;
      break;
    }
    const double s = step * ds_;
    result_.steps = step;
    if (direct()) sum_history(step);
    derivative(s, z_, Stage::start, k1_, step % every == 0);
    stage_state_.noalias() = z_ + (0.5 * ds_) * k1_;
    derivative(s + 0.5 * ds_, stage_state_, Stage::half, k2_, false);
    stage_state_.noalias() = z_ + (0.5 * ds_) * k2_;
    derivative(s + 0.5 * ds_, stage_state_, Stage::half, k3_, false);
    stage_state_.noalias() = z_ + ds_ * k3_;
    derivative(s + ds_, stage_state_, Stage::end, k4_, false);
    z_ += (ds_ / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    if (direct()) store_inputs(step + 1, z_);
  }
  result_.steps = step;
  // The state reached (end of the run, or where it was cancelled) is always the last sample.
  if (direct()) sum_history(step);
  derivative(step * ds_, z_, Stage::start, k1_, true);
  result_.march_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  result_.mass_iterations_max = mass_iterations_max_;
  result_.mass_iterations_mean =
      mass_solves_ > 0 ? static_cast<double>(mass_iterations_) / mass_solves_ : 0.0;
  if (progress && !result_.cancelled) progress(1.0);
  return std::move(result_);
}

}  // namespace

MarchResult march(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
                  const RotorAeroModel& model, const InitialConditions& initial,
                  const MarchSettings& settings, const std::optional<EngineOrderForcing>& forcing,
                  const ProgressCallback& progress) {
  validate(settings);
  validate(flow);
  RotorMarcher marcher(blades, flow, model, initial, settings, forcing);
  return marcher.run(progress);
}

}  // namespace indicial
