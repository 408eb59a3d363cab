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

using Eigen::ArrayXcd;
using Eigen::ArrayXd;
using Eigen::VectorXcd;

constexpr int kMaxMassIterations = 200;

// a * b without the NaN recovery of std::complex's operator* (keeps the loops vectorisable).
inline Complex multiply(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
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

// The lag states of one kind (force, dof): `poles` columns of nl IBPAs each, stored column
// after column from `first` in the flat lag arrays, so that every operation runs over all
// phase angles and poles of a kind at once. IBPAs with fewer poles carry zero gain.
struct LagKind {
  int force = 0;  // 0 lift, 1 moment
  int dof = 0;    // 0 bending (input h'), 1 pitching (input alpha)
  int first = 0;
  int poles = 0;
};

struct LagLayout {
  std::vector<LagKind> kinds;
  ArrayXd decay_rate;
  ArrayXcd gain;
};

LagLayout lag_layout(const AeroStateSpace& aero) {
  const int nl = aero.ibpa_count;
  LagLayout layout;
  std::vector<double> decay;
  std::vector<Complex> gain;
  for (int force = 0; force < 2; ++force) {
    for (int dof = 0; dof < 2; ++dof) {
      std::vector<std::vector<const LagChannel*>> per_ibpa(nl);
      int poles = 0;
      for (const LagChannel& channel : aero.channels) {
        if (channel.force != force || channel.dof != dof) continue;
        per_ibpa[channel.ibpa].push_back(&channel);
        poles = std::max(poles, static_cast<int>(per_ibpa[channel.ibpa].size()));
      }
      if (poles == 0) continue;
      layout.kinds.push_back({force, dof, static_cast<int>(decay.size()), poles});
      for (int p = 0; p < poles; ++p) {
        for (int l = 0; l < nl; ++l) {
          const bool present = p < static_cast<int>(per_ibpa[l].size());
          decay.push_back(present ? per_ibpa[l][p]->decay_rate : 1.0);
          gain.push_back(present ? per_ibpa[l][p]->gain : Complex(0.0));
        }
      }
    }
  }
  layout.decay_rate = Eigen::Map<const ArrayXd>(decay.data(), decay.size());
  layout.gain = Eigen::Map<const ArrayXcd>(gain.data(), gain.size());
  return layout;
}

// RK4 march of the rotor in IBPA coordinates. State z (complex, half spectrum l = 0..nl-1):
// [H_l, A_l, H_l', A_l', lag states] with the lag states (recursive only) kind after kind,
// pole after pole, the IBPA fastest.
class RotorMarcher {
 public:
  RotorMarcher(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
               const RotorAeroModel& model, const InitialConditions& initial,
               const MarchSettings& settings, const std::optional<EngineOrderForcing>& forcing);

  MarchResult run(const ProgressCallback& progress);

 private:
  enum class Stage { start, half, end };  // where in the step the stage sits (direct weights)

  bool direct() const { return settings_.convolution == MarchSettings::Convolution::direct; }
  auto segment(VectorXcd& z, int i) { return z.segment(i * nl_, nl_).array(); }
  auto segment(const VectorXcd& z, int i) const { return z.segment(i * nl_, nl_).array(); }
  // The lag values of one kind as an nl x poles array, inside a flat lag array.
  auto kind_of(Complex* lag, const LagKind& kind) const {
    return Eigen::Map<Eigen::ArrayXXcd>(lag + kind.first, nl_, kind.poles);
  }
  auto kind_of(const ArrayXd& values, const LagKind& kind) const {
    return Eigen::Map<const Eigen::ArrayXXd>(values.data() + kind.first, nl_, kind.poles);
  }
  void add_lag_forces(const Complex* lag);
  void lag_derivative(const Complex* z, Complex* rate) const;
  auto force(int f) { return forces_.segment(f * nl_, nl_); }
  void sum_history(int step);
  void derivative(double s, const VectorXcd& z, Stage stage, VectorXcd& dz, bool record);
  void solve_accelerations(const VectorXcd& z, VectorXcd& dz);
  void apply_mistuning();
  void record(double s, const VectorXcd& z, const VectorXcd& dz);
  void store_inputs(int step, const VectorXcd& z);
  int check_interval() const;

  MarchSettings settings_;
  FlowConditions flow_;
  int blades_;
  int nl_;  // phase angles kept
  double ds_;
  int step_ = 0;
  detail::RotorStructure structure_;
  detail::BladeTransform transform_;
  LagLayout lags_;
  int lag_count_ = 0;  // nl x total poles

  // Per-IBPA gains (arrays over l): velocity_[force][dof], position on alpha, added mass, and
  // the inverse of the tuned mass matrix M_mean - A_l.
  ArrayXcd position_[2], velocity_[2][2], added_mass_[2][2], inverse_mass_[2][2];

  // Direct convolution: inputs [dof] (nl x (steps + 1)), history sums, exponential weights over
  // half a step and a full step (flat lag arrays).
  std::vector<Eigen::MatrixXcd> input_history_;
  ArrayXcd history_sum_;
  detail::ExponentialWeightArrays half_, full_;
  ArrayXcd initial_pitch_;  // A_l(0), the steady state before the start

  // Engine-order forcing in IBPA coordinates.
  int forcing_ibpa_ = -1;
  int forcing_sign_ = 0;  // +1: (amp/2) exp(j w s); -1: (amp/2) exp(-j w s); 0: amp cos(w s)
  double forcing_frequency_ = 0.0;
  Complex forcing_amplitude_[2];

  VectorXcd z_, k1_, k2_, k3_, k4_, stage_state_;
  ArrayXcd lag_, forces_, residual_[2], correction_[2], wave_force_;  // forces_: [lift, moment]
  std::vector<int> lag_input_;  // per lag state: its input's index in the state z (H' or A)
  std::vector<int> lag_force_;  // per lag state: the force it adds to, index in forces_
  std::vector<double> blade_h_, blade_a_, blade_acc_h_, blade_acc_a_, blade_new_h_, blade_new_a_,
      blade_c_h_, blade_c_a_;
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
      structure_(blades, flow),
      transform_(blades_) {
  if (static_cast<int>(blades.size()) != blades_) {
    throw std::invalid_argument("the rotor has " + std::to_string(blades.size()) +
                                " blades but the aerodynamic model " + std::to_string(blades_) +
                                " phase angles");
  }
  const AeroStateSpace aero = realise(model, settings.coupling, nl_);
  lags_ = lag_layout(aero);
  lag_count_ = static_cast<int>(lags_.gain.size());
  for (int f = 0; f < 2; ++f) {
    position_[f].resize(nl_);
    for (int d = 0; d < 2; ++d) {
      velocity_[f][d].resize(nl_);
      added_mass_[f][d].resize(nl_);
      inverse_mass_[f][d].resize(nl_);
    }
  }
  double inverse_norm = 0.0;
  for (int l = 0; l < nl_; ++l) {
    const Eigen::Matrix2cd inverse =
        (structure_.mean.mass.cast<Complex>() - aero.added_mass[l]).inverse();
    inverse_norm = std::max(inverse_norm, inverse.operatorNorm());
    for (int f = 0; f < 2; ++f) {
      position_[f][l] = aero.position_gain[l](f, 1);
      for (int d = 0; d < 2; ++d) {
        velocity_[f][d][l] = aero.velocity_gain[l](f, d);
        added_mass_[f][d][l] = aero.added_mass[l](f, d);
        inverse_mass_[f][d][l] = inverse(f, d);
      }
    }
  }
  const double contraction = inverse_norm * structure_.largest_mass_deviation;
  if (contraction >= 1.0) {
    throw std::invalid_argument(
        "the blades' mass matrices differ too much from their mean for the mass iteration "
        "(contraction bound " +
        std::to_string(contraction) + " >= 1)");
  }

  // Initial state: displacements and impulsive velocities, lag states at the steady flow.
  const double c = flow.chord, u = flow.velocity;
  const auto h = blade_values(initial.h, blades_, 1.0 / c, "h");
  const auto alpha = blade_values(initial.alpha, blades_, 1.0, "alpha");
  const auto h_dot = blade_values(initial.h_dot, blades_, 1.0 / u, "h_dot");
  const auto alpha_dot = blade_values(initial.alpha_dot, blades_, c / u, "alpha_dot");
  z_ = VectorXcd::Zero(4 * nl_ + (direct() ? 0 : lag_count_));
  transform_.forward(h.data(), z_.data());
  transform_.forward(alpha.data(), z_.data() + nl_);
  transform_.forward(h_dot.data(), z_.data() + 2 * nl_);
  transform_.forward(alpha_dot.data(), z_.data() + 3 * nl_);
  initial_pitch_ = segment(z_, 1);
  if (!direct()) {
    for (const LagKind& kind : lags_.kinds) {
      if (kind.dof == 1) {
        kind_of(z_.data() + 4 * nl_, kind) =
            initial_pitch_.replicate(1, kind.poles) / kind_of(lags_.decay_rate, kind);
      }
    }
  }
  k1_ = k2_ = k3_ = k4_ = stage_state_ = VectorXcd::Zero(z_.size());

  lag_ = ArrayXcd::Zero(lag_count_);
  wave_force_ = ArrayXcd::Zero(nl_);
  forces_ = ArrayXcd::Zero(2 * nl_);
  for (int f = 0; f < 2; ++f) residual_[f] = correction_[f] = ArrayXcd::Zero(nl_);
  lag_input_.resize(lag_count_);
  lag_force_.resize(lag_count_);
  for (const LagKind& kind : lags_.kinds) {
    for (int i = kind.first; i < kind.first + kind.poles * nl_; ++i) {
      const int l = (i - kind.first) % nl_;
      lag_input_[i] = (kind.dof == 0 ? 2 : 1) * nl_ + l;
      lag_force_[i] = kind.force * nl_ + l;
    }
  }
  for (auto* v : {&blade_h_, &blade_a_, &blade_acc_h_, &blade_acc_a_, &blade_new_h_, &blade_new_a_,
                  &blade_c_h_, &blade_c_a_}) {
    v->assign(blades_, 0.0);
  }

  if (direct()) {
    input_history_.assign(2, Eigen::MatrixXcd::Zero(nl_, settings.steps + 1));
    history_sum_ = ArrayXcd::Zero(lag_count_);
    half_ = detail::exponential_weights(lags_.decay_rate, 0.5 * ds_);
    full_ = detail::exponential_weights(lags_.decay_rate, ds_);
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
  input_history_[0].col(step) = z.segment(2 * nl_, nl_);  // H'
  input_history_[1].col(step) = z.segment(nl_, nl_);      // A
}

// y(s_n) = int exp(-mu (s_n - sigma)) u(sigma) dsigma over the history window, u linear between
// samples, plus the steady state before s = 0 (pitching inputs only).
void RotorMarcher::sum_history(int step) {
  const bool bounded = settings_.history_steps.has_value();
  const int window = bounded ? *settings_.history_steps : step;
  const int first = std::max(0, step - window);
  for (const LagKind& kind : lags_.kinds) {
    const Eigen::MatrixXcd& u = input_history_[kind.dof];
    auto sum = kind_of(history_sum_.data(), kind);
    const auto decay = kind_of(full_.decay, kind);
    const auto start = kind_of(full_.start, kind);
    const auto end = kind_of(full_.end, kind);
    sum.setZero();
    for (int k = first; k < step; ++k) {
      sum = sum * decay + start * u.col(k).array().replicate(1, kind.poles) +
            end * u.col(k + 1).array().replicate(1, kind.poles);
    }
    if (kind.dof == 1 && (!bounded || step < window)) {
      const auto mu = kind_of(lags_.decay_rate, kind);
      const Eigen::ArrayXXd outside = bounded ? Eigen::ArrayXXd((-mu * (window * ds_)).exp())
                                              : Eigen::ArrayXXd::Zero(nl_, kind.poles);
      sum += initial_pitch_.replicate(1, kind.poles) / mu * ((-mu * (step * ds_)).exp() - outside);
    }
  }
}

// Adds sum_i gain_i y_i to the lift and moment of every IBPA. One flat loop: with a few phase
// angles the set-up cost of short loops or array expressions would dominate.
void RotorMarcher::add_lag_forces(const Complex* lag) {
  const Complex* gain = lags_.gain.data();
  Complex* forces = forces_.data();
  for (int i = 0; i < lag_count_; ++i) forces[lag_force_[i]] += multiply(gain[i], lag[i]);
}

// y' = -mu y + input, the input h' (bending) or alpha (pitching) of the same IBPA.
void RotorMarcher::lag_derivative(const Complex* z, Complex* rate) const {
  const double* decay = lags_.decay_rate.data();
  const Complex* lag = z + 4 * nl_;
  for (int i = 0; i < lag_count_; ++i) rate[i] = z[lag_input_[i]] - decay[i] * lag[i];
}

void RotorMarcher::derivative(double s, const VectorXcd& z, Stage stage, VectorXcd& dz,
                              bool record_sample) {
  const auto h_velocity = segment(z, 2);
  const auto a = segment(z, 1);
  const auto a_velocity = segment(z, 3);
  // Quasi-steady and lag forces per IBPA (added mass excluded).
  for (int f = 0; f < 2; ++f) {
    force(f) = position_[f] * a + velocity_[f][0] * h_velocity + velocity_[f][1] * a_velocity;
  }
  if (!direct()) {
    add_lag_forces(z.data() + 4 * nl_);
    lag_derivative(z.data(), dz.data() + 4 * nl_);
  } else if (stage == Stage::start) {
    add_lag_forces(history_sum_.data());
  } else {
    const auto& w = stage == Stage::half ? half_ : full_;
    for (const LagKind& kind : lags_.kinds) {
      const auto input = kind.dof == 0 ? h_velocity : a;
      kind_of(lag_.data(), kind) =
          kind_of(w.decay, kind) * kind_of(history_sum_.data(), kind) +
          kind_of(w.start, kind) *
              input_history_[kind.dof].col(step_).array().replicate(1, kind.poles) +
          kind_of(w.end, kind) * input.replicate(1, kind.poles);
    }
    add_lag_forces(lag_.data());
  }
  for (int f = 0; f < 2; ++f) residual_[f] = force(f);
  if (forcing_ibpa_ >= 0) {
    const double phase = forcing_frequency_ * s;
    const Complex wave =
        forcing_sign_ == 0 ? Complex(std::cos(phase), 0.0) : std::polar(1.0, forcing_sign_ * phase);
    for (int f = 0; f < 2; ++f) residual_[f][forcing_ibpa_] += forcing_amplitude_[f] * wave;
  }
  residual_[0] -= structure_.mean.stiffness(0, 0) * segment(z, 0);
  residual_[1] -= structure_.mean.stiffness(1, 1) * a;
  dz.head(2 * nl_) = z.segment(2 * nl_, 2 * nl_);
  solve_accelerations(z, dz);
  if (record_sample) record(s, z, dz);
}

// FFT_l(dK x + dM x'') from the blade displacements and the accelerations in blade_acc_*.
void RotorMarcher::apply_mistuning() {
  for (int n = 0; n < blades_; ++n) {
    const auto& dk = structure_.stiffness_deviation[n];
    const auto& dm = structure_.mass_deviation[n];
    blade_c_h_[n] =
        dk(0, 0) * blade_h_[n] + dm(0, 0) * blade_acc_h_[n] + dm(0, 1) * blade_acc_a_[n];
    blade_c_a_[n] =
        dk(1, 1) * blade_a_[n] + dm(1, 0) * blade_acc_h_[n] + dm(1, 1) * blade_acc_a_[n];
  }
  transform_.forward(blade_c_h_.data(), correction_[0].data());
  transform_.forward(blade_c_a_.data(), correction_[1].data());
}

// (M_mean - A_l) X_l'' = residual_l - FFT_l(dK x + dM x''), the mistuning term iterated to
// round-off from the previous accelerations when the masses are mistuned.
void RotorMarcher::solve_accelerations(const VectorXcd& z, VectorXcd& dz) {
  auto acc_h = segment(dz, 2);
  auto acc_a = segment(dz, 3);
  auto solve = [&](bool corrected) {
    if (corrected) {
      acc_h = inverse_mass_[0][0] * (residual_[0] - correction_[0]) +
              inverse_mass_[0][1] * (residual_[1] - correction_[1]);
      acc_a = inverse_mass_[1][0] * (residual_[0] - correction_[0]) +
              inverse_mass_[1][1] * (residual_[1] - correction_[1]);
    } else {
      acc_h = inverse_mass_[0][0] * residual_[0] + inverse_mass_[0][1] * residual_[1];
      acc_a = inverse_mass_[1][0] * residual_[0] + inverse_mass_[1][1] * residual_[1];
    }
  };
  if (!structure_.mistuned()) {
    solve(false);
    return;
  }
  transform_.inverse(z.data(), blade_h_.data());
  transform_.inverse(z.data() + nl_, blade_a_.data());
  if (!structure_.mass_mistuned) {
    apply_mistuning();
    solve(true);
    return;
  }
  int iterations = 0;
  double previous_change = std::numeric_limits<double>::infinity();
  while (true) {
    apply_mistuning();
    solve(true);
    ++iterations;
    transform_.inverse(acc_h.data(), blade_new_h_.data());
    transform_.inverse(acc_a.data(), blade_new_a_.data());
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
  for (int f = 0; f < 2; ++f) {
    wave_force_ =
        force(f) + added_mass_[f][0] * segment(dz, 2) + added_mass_[f][1] * segment(dz, 3);
    transform_.inverse(wave_force_.data(), blade_new_h_.data());
    for (int n = 0; n < blades_; ++n) {
      auto& series = f == 0 ? result_.blades[n].lift : result_.blades[n].moment;
      series.push_back(blade_new_h_[n] * (f == 0 ? q : q * c));
    }
  }
}

int RotorMarcher::check_interval() const {
  // About 2e5 complex updates between checks (well under a millisecond), and 1% of the run.
  const long history = settings_.history_steps ? *settings_.history_steps : settings_.steps / 2;
  const long work = 4L * z_.size() + (direct() ? lag_count_ * history : 0L);
  const long by_work = std::max(1L, 200000L / std::max(1L, work));
  return static_cast<int>(std::clamp<long>(by_work, 1, std::max(1, settings_.steps / 100)));
}

MarchResult RotorMarcher::run(const ProgressCallback& progress) {
  const auto started = std::chrono::steady_clock::now();
  const int steps = settings_.steps;
  const int every = settings_.output_every;
  const int interval = check_interval();
  for (step_ = 0; step_ < steps; ++step_) {
    if (progress && step_ % interval == 0 && !progress(static_cast<double>(step_) / steps)) {
      result_.cancelled = true;
      break;
    }
    const double s = step_ * ds_;
    if (direct()) sum_history(step_);
    derivative(s, z_, Stage::start, k1_, step_ % every == 0);
    stage_state_.noalias() = z_ + (0.5 * ds_) * k1_;
    derivative(s + 0.5 * ds_, stage_state_, Stage::half, k2_, false);
    stage_state_.noalias() = z_ + (0.5 * ds_) * k2_;
    derivative(s + 0.5 * ds_, stage_state_, Stage::half, k3_, false);
    stage_state_.noalias() = z_ + ds_ * k3_;
    derivative(s + ds_, stage_state_, Stage::end, k4_, false);
    z_ += (ds_ / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    if (direct()) store_inputs(step_ + 1, z_);
  }
  result_.steps = step_;
  // The state reached (end of the run, or where it was cancelled) is always the last sample.
  if (direct()) sum_history(step_);
  derivative(step_ * ds_, z_, Stage::start, k1_, true);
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
