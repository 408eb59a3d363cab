#include "damping_summary.h"

#include <cmath>
#include <complex>
#include <optional>

#include "indicial/coefficients.h"
#include "indicial/damping.h"
#include "indicial/stability.h"
#include "stability_block.h"

namespace indicial::service {
namespace {

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

// The one traveling wave a single-DOF start excites, if there is one: the positive-frequency
// content of wave l is P_l = (X_l + X'_l / (j omega)) / 2 with X_l = (1/B) sum_n x_n exp(-j n
// beta_l) (omega the in-vacuum frequency). A displacement start alone excites beta_l and -beta_l
// equally, so it is a single IBPA only at beta = 0 or pi. Empty when the DOF is at rest or more
// than one wave carries content above 1e-9 of the largest.
std::optional<int> single_wave(const std::vector<double>& x, const std::vector<double>& x_dot,
                               double omega, int blades) {
  std::vector<double> content(blades, 0.0);
  for (int l = 0; l < blades; ++l) {
    Complex wave = 0.0;
    for (int n = 0; n < blades; ++n) {
      const Complex phase = std::polar(1.0 / blades, -2.0 * kPi * ((n * l) % blades) / blades);
      if (!x.empty()) wave += 0.5 * x[n] * phase;
      if (!x_dot.empty()) wave += 0.5 * x_dot[n] / Complex(0.0, omega) * phase;
    }
    content[l] = std::abs(wave);
  }
  const double largest = *std::max_element(content.begin(), content.end());
  if (!(largest > 0.0)) return std::nullopt;
  std::optional<int> only;
  for (int l = 0; l < blades; ++l) {
    if (content[l] <= 1e-9 * largest) continue;
    if (only) return std::nullopt;
    only = l;
  }
  return only;
}

// The frequency-domain decay time of one DOF, in air (p-k), where a single IBPA describes
// the motion: a tuned rotor, coupling off, centre of gravity on the elastic axis, and a start
// that excites one traveling wave. `which` says the IBPA and in-air frequency used, or is null.
struct FrequencyDomainDecay {
  std::optional<double> decay_time;
  nlohmann::json which = nullptr;
};

FrequencyDomainDecay frequency_domain_decay(const JobRequest& job, SingleDof dof) {
  const BladeProperties& blade = job.structure.front();
  // Of one free blade: none for mistuned or structurally coupled blades.
  if (is_mistuned(job.structure) || job.settings.coupling || blade.cg_offset != 0.0 ||
      !job.interblade.none()) {
    return {};
  }
  const bool bending = dof == SingleDof::bending;
  const double omega = bending
                           ? std::sqrt(blade.bending_stiffness / blade.mass)
                           : std::sqrt(blade.torsion_stiffness / inertia_about_elastic_axis(blade));
  const int blades = job.rotor.blades;
  const std::optional<int> wave =
      bending ? single_wave(job.initial.h, job.initial.h_dot, omega, blades)
              : single_wave(job.initial.alpha, job.initial.alpha_dot, omega, blades);
  if (!wave) return {};
  const double ibpa = 2.0 * kPi * *wave / blades;
  const Cascade& cascade = job.rotor.cascade.geometry;
  const double k_vacuum = omega * job.flow.chord / job.flow.velocity;
  // The incompressible solver is set up once for every k; at mach > 0 each k is a table row.
  const std::optional<CoefficientSolver> solver =
      cascade.mach == 0.0
          ? std::make_optional<CoefficientSolver>(cascade, ibpa, 2.0 * k_vacuum + 1.0)
          : std::nullopt;
  const InAirDecay decay = in_air_decay_time(
      dof,
      [&](double k) {
        const UnsteadyCoefficients c =
            solver ? solver->at(k) : cascade_coefficients(cascade, ibpa, k);
        return bending ? c.lift_h : c.moment_alpha;
      },
      blade, job.flow);
  if (!decay.converged) return {};
  return {decay.decay_time,
          {{"ibpa_deg", ibpa * 180.0 / kPi},
           {"frequency_hz", decay.omega / (2.0 * kPi)},
           {"iterations", decay.iterations}}};
}

// Per blade and DOF the eigenvalue decay time: for a tuned rotor that of the mode that dominates
// the blade's response to the start (per IBPA); for a mistuned one, whose modes beat, that of the
// rotor's least-damped mode, which governs the late record, for every DOF the march moves.
std::vector<BladeDecayTimes> eigen_decay(const JobRequest& job, const MarchHistories& result,
                                         const RotorStability& stability) {
  if (!stability.mistuned) {
    return eigen_decay_times(job.structure, job.flow, job.rotor.aerodynamics, job.initial,
                             job.settings.coupling, job.interblade);
  }
  const double largest_h = result.h.size() ? result.h.cwiseAbs().maxCoeff() / job.flow.chord : 0.0;
  const double largest_alpha = result.alpha.size() ? result.alpha.cwiseAbs().maxCoeff() : 0.0;
  const double threshold = 1e-10 * std::max(largest_h, largest_alpha);
  std::vector<BladeDecayTimes> times(result.h.cols());
  for (std::size_t n = 0; n < times.size(); ++n) {
    if (largest_h > threshold) times[n].bending = stability.least_damped.mode.decay_time;
    if (largest_alpha > threshold) times[n].torsion = stability.least_damped.mode.decay_time;
  }
  return times;
}

}  // namespace

DampingReport damping_report(const JobRequest& job, const MarchHistories& result) {
  // Friction makes the rotor nonlinear: no eigenvalue or frequency-domain decay describes it.
  const bool linear = job.friction.none();
  std::optional<RotorStability> stability;
  if (linear) {
    stability = rotor_stability(job.structure, job.flow, job.rotor.aerodynamics,
                                job.settings.coupling, job.interblade);
  }
  const FrequencyDomainDecay bending =
      linear ? frequency_domain_decay(job, SingleDof::bending) : FrequencyDomainDecay{};
  const FrequencyDomainDecay torsion =
      linear ? frequency_domain_decay(job, SingleDof::torsion) : FrequencyDomainDecay{};
  const std::vector<BladeDecayTimes> eigen =
      linear ? eigen_decay(job, result, *stability) : std::vector<BladeDecayTimes>(result.h.cols());
  nlohmann::json blades = nlohmann::json::array();
  for (int n = 0; n < static_cast<int>(result.h.cols()); ++n) {
    blades.push_back({{"blade", n},
                      {"tau_h", optional_json(decay_time_from_peaks(
                                    result.t, MarchHistories::of_blade(result.h, n)))},
                      {"tau_alpha", optional_json(decay_time_from_peaks(
                                        result.t, MarchHistories::of_blade(result.alpha, n)))},
                      {"tau_h_frequency_domain", optional_json(bending.decay_time)},
                      {"tau_alpha_frequency_domain", optional_json(torsion.decay_time)},
                      {"tau_h_eigen", optional_json(eigen[n].bending)},
                      {"tau_alpha_eigen", optional_json(eigen[n].torsion)}});
  }
  DampingReport report;
  report.summary = {{"blades", std::move(blades)},
                    {"frequency_domain", {{"bending", bending.which}, {"torsion", torsion.which}}}};
  if (stability) report.stability = stability_block(*stability, result, report.summary);
  return report;
}

}  // namespace indicial::service
