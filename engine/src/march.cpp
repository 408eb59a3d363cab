#include "indicial/march.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "blade_transform.h"
#include "coupling_waves.h"
#include "effective_mass.h"
#include "exponential_rk4.h"
#include "indicial/cascade.h"
#include "indicial/input_error.h"
#include "lag_layout.h"
#include "lag_weights.h"
#include "march_initial_state.h"
#include "march_step_control.h"
#include "rotor_friction.h"
#include "rotor_structure.h"
#include "wave_forcing.h"

namespace indicial {
namespace {

using detail::LagKind;
using Eigen::ArrayXcd;
using Eigen::ArrayXd;
using Eigen::VectorXcd;

// a * b without the NaN recovery of std::complex's operator* (keeps the loops vectorisable).
inline Complex multiply(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

void validate(const MarchOptions& options) {
  if (options.steps < 1) throw std::invalid_argument("steps must be at least 1");
  if (!(options.end_time > 0.0) || !std::isfinite(options.end_time)) {
    throw std::invalid_argument("end_time must be positive");
  }
  if (options.output_every < 1) throw std::invalid_argument("output_every must be at least 1");
  if (options.history_steps) {
    if (options.convolution != MarchOptions::Convolution::direct) {
      throw std::invalid_argument("history_steps applies to the direct convolution only");
    }
    if (*options.history_steps < 1) {
      throw std::invalid_argument("history_steps must be at least 1");
    }
  }
}

// The march of the rotor in IBPA coordinates. State z (complex, half spectrum l = 0..nl-1):
// [H_l, A_l, H_l', A_l', lag states] with the lag states (recursive only) laid out by LagLayout.
class RotorMarcher {
 public:
  RotorMarcher(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
               const RotorAeroModel& model, const InitialConditions& initial,
               const MarchOptions& options, const std::optional<EngineOrderForcing>& forcing,
               const InterbladeCoupling& interblade, const FrictionDampers& friction);

  MarchResult run(const ProgressCallback& progress);

 private:
  enum class Stage { start, half, end };  // where in the step the stage sits (direct weights)

  bool direct() const { return options_.convolution == MarchOptions::Convolution::direct; }
  auto segment(const VectorXcd& z, int i) const { return z.segment(i * nl_, nl_).array(); }
  // The lag states inside a state vector (none for the direct convolution).
  auto lag_part(VectorXcd& z) const { return z.tail(state_lags_).array(); }
  // The lag values of one kind as an nl x poles array, inside a flat lag array.
  auto kind_of(Complex* lag, const LagKind& kind) const {
    return Eigen::Map<Eigen::ArrayXXcd>(lag + kind.first, nl_, kind.poles);
  }
  auto kind_of(const ArrayXd& values, const LagKind& kind) const {
    return Eigen::Map<const Eigen::ArrayXXd>(values.data() + kind.first, nl_, kind.poles);
  }
  auto force(int f) { return forces_.segment(f * nl_, nl_); }
  int choose_substeps(const std::optional<EngineOrderForcing>& forcing) const;
  void size_record();
  void index_lag_inputs();
  void add_lag_forces(const Complex* lag);
  void lag_inputs(const Complex* z, Complex* rate) const;
  void sum_history(long step);
  void derivative(double s, const VectorXcd& z, Stage stage, VectorXcd& dz, bool record);
  void subtract_stiffness_mistuning(const VectorXcd& z);
  void wave_coupling();
  void subtract_coupling(const VectorXcd& z);
  void add_friction(const VectorXcd& z);
  void advance_friction();
  void internal_step(bool record_first_stage);
  void record(double s, const VectorXcd& z, const VectorXcd& dz);
  void store_inputs(long step, const VectorXcd& z);
  void check_finite() const;
  int check_interval() const;

  MarchOptions options_;
  FlowConditions flow_;
  int blades_;
  int nl_;  // phase angles kept
  detail::RotorStructure structure_;
  detail::BladeTransform transform_;
  AeroStateSpace aero_;
  detail::LagLayout lags_;
  detail::EffectiveMass mass_;
  detail::WaveForcing forcing_;
  std::optional<detail::RotorFriction> friction_;
  int state_lags_;  // lag states in the state vector
  int substeps_;
  double ds_;       // internal step (engine time)
  long step_ = 0;   // internal steps taken
  int sample_ = 0;  // rows recorded

  // Per-IBPA gains (arrays over l): velocity_[force][dof], position on alpha, added mass.
  ArrayXcd position_[2], velocity_[2][2], added_mass_[2][2];

  // Recursive convolution: the exponential RK4 weights of the lag states.
  detail::ExponentialRk4Weights exponential_;
  // Direct convolution: inputs [dof] (nl x (internal steps + 1)), history sums, exponential
  // weights over half a step and a full step (flat lag arrays).
  std::vector<Eigen::MatrixXcd> input_history_;
  ArrayXcd history_sum_;
  detail::ExponentialWeightArrays half_, full_;
  ArrayXcd initial_pitch_;  // A_l(0), the steady state before the start

  VectorXcd z_, k1_, k2_, k3_, k4_, stage_state_;
  ArrayXcd first_stage_lags_;  // the lag part of the first stage state (exponential RK4)
  ArrayXcd lag_, forces_, residual_, correction_, wave_force_;  // 2 nl: [lift, moment]
  std::vector<int> lag_input_;  // per lag state: its input's index in the state z (H' or A)
  std::vector<int> lag_force_;  // per lag state: the force it adds to, index in forces_
  std::vector<double> blade_h_, blade_a_, blade_c_h_, blade_c_a_;
  // Uniform coupling between blades: its eigenvalue per wave, [DOF] over l (stiffness, damping).
  ArrayXcd coupling_stiffness_[2], coupling_damping_[2];
  // Mistuned coupling: blade states [h, alpha, h', alpha'] (4 B) and coupling forces (2 B).
  Eigen::VectorXd blade_states_, coupling_forces_;
  long amplitude_from_ = 0;  // friction: the first internal step of the amplitude window

  MarchResult result_;
};

RotorMarcher::RotorMarcher(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
                           const RotorAeroModel& model, const InitialConditions& initial,
                           const MarchOptions& options,
                           const std::optional<EngineOrderForcing>& forcing,
                           const InterbladeCoupling& interblade, const FrictionDampers& friction)
    : options_(options),
      flow_(flow),
      blades_(model.blades()),
      nl_(blades_ / 2 + 1),
      structure_(blades, flow, model.blades(), interblade),
      transform_(blades_),
      aero_(realise(model, options.coupling, nl_)),
      lags_(detail::lag_layout(aero_)),
      mass_(structure_, aero_, transform_),
      forcing_(forcing, flow, blades_),
      friction_(friction.none()
                    ? std::nullopt
                    : std::make_optional<detail::RotorFriction>(friction, blades_, flow)),
      state_lags_(direct() ? 0 : lags_.size()),
      substeps_(choose_substeps(forcing)),
      ds_(options.end_time / options.steps * EngineUnits(flow).rate / substeps_) {
  for (int f = 0; f < 2; ++f) {
    position_[f].resize(nl_);
    for (int d = 0; d < 2; ++d) {
      velocity_[f][d].resize(nl_);
      added_mass_[f][d].resize(nl_);
    }
    for (int l = 0; l < nl_; ++l) {
      position_[f][l] = aero_.position_gain[l](f, 1);
      for (int d = 0; d < 2; ++d) {
        velocity_[f][d][l] = aero_.velocity_gain[l](f, d);
        added_mass_[f][d][l] = aero_.added_mass[l](f, d);
      }
    }
  }
  z_ = detail::initial_state(initial, flow, transform_, direct() ? nullptr : &lags_);
  initial_pitch_ = segment(z_, 1);
  k1_ = k2_ = k3_ = k4_ = stage_state_ = VectorXcd::Zero(z_.size());
  lag_ = ArrayXcd::Zero(lags_.size());
  for (auto* v : {&forces_, &residual_, &correction_, &wave_force_}) *v = ArrayXcd::Zero(2 * nl_);
  index_lag_inputs();
  for (auto* v : {&blade_h_, &blade_a_, &blade_c_h_, &blade_c_a_}) v->assign(blades_, 0.0);
  if (structure_.coupled) wave_coupling();
  const long internal = static_cast<long>(options.steps) * substeps_;
  amplitude_from_ = internal - static_cast<long>(friction.amplitude_window * internal);
  if (direct()) {
    if (!lags_.all_real()) {
      throw InputError("march/convolution",
                       "the direct convolution takes real lags only; damped-harmonic "
                       "aerodynamics march with the recursive convolution");
    }
    input_history_.assign(
        2, Eigen::MatrixXcd::Zero(nl_, static_cast<long>(options.steps) * substeps_ + 1));
    history_sum_ = ArrayXcd::Zero(lags_.size());
    half_ = detail::exponential_weights(lags_.decay_rate, 0.5 * ds_);
    full_ = detail::exponential_weights(lags_.decay_rate, ds_);
    store_inputs(0, z_);
  } else {
    exponential_ = detail::exponential_rk4_weights(lags_.rate(), ds_);
  }
  size_record();
}

int RotorMarcher::choose_substeps(const std::optional<EngineOrderForcing>& forcing) const {
  const Eigen::MatrixXd none;
  const Eigen::MatrixXd& contacts = friction_ ? friction_->stuck_stiffness() : none;
  return detail::budgeted_substeps(detail::fastest_rate(structure_, aero_, contacts), flow_,
                                   options_, forcing);
}

void RotorMarcher::size_record() {
  const int every = options_.output_every, steps = options_.steps;
  const int samples = steps / every + 1 + (steps % every != 0 ? 1 : 0);
  MarchHistories& h = result_.histories;
  h.t.resize(samples);
  for (BladeSeries* series : {&h.h, &h.alpha, &h.lift, &h.moment}) {
    series->resize(samples, blades_);
  }
  if (friction_) {
    for (BladeSeries* series : {&h.friction_lift, &h.friction_moment}) {
      series->resize(samples, blades_);
    }
  }
}

void RotorMarcher::index_lag_inputs() {
  lag_input_.resize(lags_.size());
  lag_force_.resize(lags_.size());
  for (const LagKind& kind : lags_.kinds) {
    for (int i = kind.first; i < kind.first + kind.poles * nl_; ++i) {
      const int l = (i - kind.first) % nl_;
      lag_input_[i] = (kind.dof == 0 ? 2 : 1) * nl_ + l;
      lag_force_[i] = kind.force * nl_ + l;
    }
  }
}

void RotorMarcher::store_inputs(long step, const VectorXcd& z) {
  input_history_[0].col(step) = z.segment(2 * nl_, nl_);  // H'
  input_history_[1].col(step) = z.segment(nl_, nl_);      // A
}

// y(s_n) = int exp(-mu (s_n - sigma)) u(sigma) dsigma over the history window, u linear between
// samples, plus the steady state before s = 0 (pitching inputs only).
void RotorMarcher::sum_history(long step) {
  const bool bounded = options_.history_steps.has_value();
  const long window = bounded ? static_cast<long>(*options_.history_steps) * substeps_ : step;
  const long first = std::max(0L, step - window);
  for (const LagKind& kind : lags_.kinds) {
    const Eigen::MatrixXcd& u = input_history_[kind.dof];
    auto sum = kind_of(history_sum_.data(), kind);
    const auto decay = kind_of(full_.decay, kind);
    const auto start = kind_of(full_.start, kind);
    const auto end = kind_of(full_.end, kind);
    sum.setZero();
    for (long k = first; k < step; ++k) {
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
  for (int i = 0; i < lags_.size(); ++i) forces[lag_force_[i]] += multiply(gain[i], lag[i]);
}

// The input u of y' = -mu y + u, h' (bending) or alpha (pitching) of the same IBPA; the decay
// -mu y is integrated exactly by the exponential weights.
void RotorMarcher::lag_inputs(const Complex* z, Complex* rate) const {
  for (int i = 0; i < lags_.size(); ++i) rate[i] = z[lag_input_[i]];
}

// residual -= FFT_l(dK x), the stiffness mistuning, from the blade displacements.
void RotorMarcher::subtract_stiffness_mistuning(const VectorXcd& z) {
  transform_.inverse(z.data(), blade_h_.data());
  transform_.inverse(z.data() + nl_, blade_a_.data());
  for (int n = 0; n < blades_; ++n) {
    const auto& dk = structure_.stiffness_deviation[n];
    blade_c_h_[n] = dk(0, 0) * blade_h_[n];
    blade_c_a_[n] = dk(1, 1) * blade_a_[n];
  }
  transform_.forward(blade_c_h_.data(), correction_.data());
  transform_.forward(blade_c_a_.data(), correction_.data() + nl_);
  residual_ -= correction_;
}

// Per wave l the eigenvalues of uniform coupling (diagonal in waves and DOFs); buffers otherwise.
void RotorMarcher::wave_coupling() {
  if (structure_.coupling_mistuned) {
    blade_states_ = Eigen::VectorXd::Zero(4 * blades_);
    coupling_forces_ = Eigen::VectorXd::Zero(2 * blades_);
    return;
  }
  std::vector<int> waves(nl_);
  for (int l = 0; l < nl_; ++l) waves[l] = l;
  const Eigen::MatrixXcd k = detail::coupling_in_waves(structure_.coupling.stiffness, waves);
  const Eigen::MatrixXcd c = detail::coupling_in_waves(structure_.coupling.damping, waves);
  for (int d = 0; d < 2; ++d) {
    coupling_stiffness_[d].resize(nl_);
    coupling_damping_[d].resize(nl_);
    for (int l = 0; l < nl_; ++l) {
      coupling_stiffness_[d][l] = k(2 * l + d, 2 * l + d);
      coupling_damping_[d][l] = c(2 * l + d, 2 * l + d);
    }
  }
}

// residual -= K_c x + C_c x' (theory.md (5.17), (5.20)): per wave when uniform, else in blade
// space.
void RotorMarcher::subtract_coupling(const VectorXcd& z) {
  if (!structure_.coupling_mistuned) {
    for (int d = 0; d < 2; ++d) {
      residual_.segment(d * nl_, nl_) -=
          coupling_stiffness_[d] * segment(z, d) + coupling_damping_[d] * segment(z, 2 + d);
    }
    return;
  }
  for (int i = 0; i < 4; ++i) transform_.inverse(z.data() + i * nl_, &blade_states_[i * blades_]);
  coupling_forces_.noalias() = structure_.coupling.stiffness * blade_states_.head(2 * blades_);
  coupling_forces_.noalias() += structure_.coupling.damping * blade_states_.tail(2 * blades_);
  transform_.forward(coupling_forces_.data(), correction_.data());
  transform_.forward(coupling_forces_.data() + blades_, correction_.data() + nl_);
  residual_ -= correction_;
}

// residual += FFT_l(f), the friction forces on the blades at the stage's displacements with the
// sliders held (theory.md (5.25)): the rotor is nonlinear, so they are evaluated in blade space.
void RotorMarcher::add_friction(const VectorXcd& z) {
  transform_.inverse(z.data(), blade_h_.data());
  transform_.inverse(z.data() + nl_, blade_a_.data());
  friction_->evaluate(blade_h_.data(), blade_a_.data());
  transform_.forward(friction_->force_h().data(), correction_.data());
  transform_.forward(friction_->force_a().data(), correction_.data() + nl_);
  residual_ += correction_;
}

// The return map of every contact at the end of an internal step (theory.md (5.23)).
void RotorMarcher::advance_friction() {
  transform_.inverse(z_.data(), blade_h_.data());
  transform_.inverse(z_.data() + nl_, blade_a_.data());
  friction_->advance(blade_h_.data(), blade_a_.data(), step_ >= amplitude_from_);
}

// dz = [H', A', effective mass^-1 (forces - stiffness), lag inputs] at engine time s.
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
    lag_inputs(z.data(), dz.data() + 4 * nl_);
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
  residual_ = forces_;
  forcing_.add(s, residual_.data());
  residual_.head(nl_) -= structure_.mean.stiffness(0, 0) * segment(z, 0);
  residual_.tail(nl_) -= structure_.mean.stiffness(1, 1) * a;
  if (structure_.stiffness_mistuned) subtract_stiffness_mistuning(z);
  if (structure_.coupled) subtract_coupling(z);
  if (friction_) add_friction(z);
  dz.head(2 * nl_) = z.segment(2 * nl_, 2 * nl_);
  mass_.solve(residual_.data(), dz.data() + 2 * nl_);
  if (record_sample) record(s, z, dz);
}

// One exponential RK4 step (exponential_rk4.h); the blade states take the classical RK4 stages.
// The direct convolution has no lag states: its step is classical RK4.
void RotorMarcher::internal_step(bool record_first_stage) {
  const double s = step_ * ds_, h = ds_;
  const auto& w = exponential_;
  const int structural = 4 * nl_;
  const auto y = lag_part(z_);
  auto stage_lags = lag_part(stage_state_);
  const bool record_sample = false;
  derivative(s, z_, Stage::start, k1_, record_first_stage);
  stage_state_.head(structural) = z_.head(structural) + (0.5 * h) * k1_.head(structural);
  if (!direct()) stage_lags = w.e2 * y + w.q * lag_part(k1_);
  derivative(s + 0.5 * h, stage_state_, Stage::half, k2_, record_sample);
  if (!direct()) first_stage_lags_ = stage_lags;
  stage_state_.head(structural) = z_.head(structural) + (0.5 * h) * k2_.head(structural);
  if (!direct()) stage_lags = w.e2 * y + w.q * lag_part(k2_);
  derivative(s + 0.5 * h, stage_state_, Stage::half, k3_, record_sample);
  stage_state_.head(structural) = z_.head(structural) + h * k3_.head(structural);
  if (!direct()) {
    stage_lags = w.e2 * first_stage_lags_ + w.q * (2.0 * lag_part(k3_) - lag_part(k1_));
  }
  derivative(s + h, stage_state_, Stage::end, k4_, record_sample);
  z_.head(structural) += (h / 6.0) * (k1_.head(structural) + 2.0 * k2_.head(structural) +
                                      2.0 * k3_.head(structural) + k4_.head(structural));
  if (!direct()) {
    lag_part(z_) = w.e * y + w.f1 * lag_part(k1_) + 2.0 * w.f2 * (lag_part(k2_) + lag_part(k3_)) +
                   w.f3 * lag_part(k4_);
  }
}

void RotorMarcher::record(double s, const VectorXcd& z, const VectorXcd& dz) {
  const EngineUnits units(flow_);
  MarchHistories& out = result_.histories;
  const int row = sample_++;
  out.t[row] = s / units.rate;
  transform_.inverse(z.data(), out.h.row(row).data());
  out.h.row(row) *= units.length;
  transform_.inverse(z.data() + nl_, out.alpha.row(row).data());
  for (int f = 0; f < 2; ++f) {
    wave_force_.head(nl_) =
        force(f) + added_mass_[f][0] * segment(dz, 2) + added_mass_[f][1] * segment(dz, 3);
    BladeSeries& series = f == 0 ? out.lift : out.moment;
    transform_.inverse(wave_force_.data(), series.row(row).data());
    series.row(row) *= f == 0 ? units.lift : units.moment;
  }
  if (friction_) {
    for (int n = 0; n < blades_; ++n) {
      out.friction_lift(row, n) = units.lift * friction_->force_h()[n];
      out.friction_moment(row, n) = units.moment * friction_->force_a()[n];
    }
  }
}

// A non-finite record means the motion outgrew floating point: an unstable rotor marched over too
// long a time (the dynamic pressure was checked finite at the start).
void RotorMarcher::check_finite() const {
  const MarchHistories& out = result_.histories;
  if (out.h.allFinite() && out.alpha.allFinite() && out.lift.allFinite() &&
      out.moment.allFinite()) {
    return;
  }
  throw InputError("time/end",
                   "the response grows beyond the range of floating-point numbers before the end "
                   "time (the rotor is unstable): shorten time/end");
}

int RotorMarcher::check_interval() const {
  // About 2e5 complex updates between checks (well under a millisecond), and 1% of the run.
  const long steps = options_.steps;
  const long history = options_.history_steps ? *options_.history_steps : steps / 2;
  const long work = substeps_ * (4L * z_.size() + (direct() ? lags_.size() * history : 0L));
  const long by_work = std::max(1L, 200000L / std::max(1L, work));
  return static_cast<int>(std::clamp<long>(by_work, 1, std::max(1L, steps / 100)));
}

MarchResult RotorMarcher::run(const ProgressCallback& progress) {
  const auto started = std::chrono::steady_clock::now();
  const int steps = options_.steps, every = options_.output_every;
  const int interval = check_interval();
  MarchSummary& summary = result_.summary;
  summary.substeps = substeps_;
  int step = 0;
  for (; step < steps; ++step) {
    if (progress && step % interval == 0 && !progress(static_cast<double>(step) / steps)) {
      summary.cancelled = true;
      break;
    }
    for (int sub = 0; sub < substeps_; ++sub) {
      if (direct()) sum_history(step_);
      internal_step(sub == 0 && step % every == 0);
      ++step_;
      if (friction_) advance_friction();
      if (direct()) store_inputs(step_, z_);
    }
  }
  summary.steps = step;
  summary.internal_steps = step_;
  // The state reached (end of the run, or where it was cancelled) is always the last sample.
  if (direct()) sum_history(step_);
  derivative(step_ * ds_, z_, Stage::start, k1_, true);
  MarchHistories& out = result_.histories;
  out.t.resize(sample_);
  for (BladeSeries* series : {&out.h, &out.alpha, &out.lift, &out.moment}) {
    series->conservativeResize(sample_, blades_);
  }
  if (friction_) {
    for (BladeSeries* series : {&out.friction_lift, &out.friction_moment}) {
      series->conservativeResize(sample_, blades_);
    }
    result_.friction = friction_->summary(flow_);
  }
  check_finite();
  summary.march_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (progress && !summary.cancelled) progress(1.0);
  return std::move(result_);
}

}  // namespace

std::vector<double> MarchHistories::of_blade(const BladeSeries& series, int blade) {
  std::vector<double> values(series.rows());
  for (Eigen::Index i = 0; i < series.rows(); ++i) values[i] = series(i, blade);
  return values;
}

long march_internal_steps(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
                          const RotorAeroModel* model, const MarchOptions& options,
                          const std::optional<EngineOrderForcing>& forcing,
                          const InterbladeCoupling& interblade, const FrictionDampers& friction) {
  validate(flow);
  double rate = 0.0;
  if (model != nullptr) {
    const int b = model->blades();
    const Eigen::MatrixXd contacts =
        friction.none() ? Eigen::MatrixXd()
                        : detail::RotorFriction(friction, b, flow).stuck_stiffness();
    rate = detail::fastest_rate(detail::RotorStructure(blades, flow, b, interblade),
                                realise(*model, options.coupling, b / 2 + 1), contacts);
  }
  return static_cast<long>(options.steps) * detail::budgeted_substeps(rate, flow, options, forcing);
}

MarchResult march(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
                  const RotorAeroModel& model, const InitialConditions& initial,
                  const MarchOptions& options, const std::optional<EngineOrderForcing>& forcing,
                  const ProgressCallback& progress, const InterbladeCoupling& interblade,
                  const FrictionDampers& friction) {
  validate(options);
  RotorMarcher marcher(blades, flow, model, initial, options, forcing, interblade, friction);
  return marcher.run(progress);
}

}  // namespace indicial
