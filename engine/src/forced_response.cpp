#include "indicial/forced_response.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

#include "aeroelastic_system.h"
#include "indicial/cascade.h"
#include "indicial/input_error.h"
#include "rotor_structure.h"

namespace indicial {
namespace {

using detail::AeroelasticSystem;
using Eigen::VectorXcd;

std::vector<int> waves_of(bool mistuned, int blades, int forced_wave) {
  if (!mistuned) return {forced_wave};
  std::vector<int> waves(blades);
  std::iota(waves.begin(), waves.end(), 0);
  return waves;
}

// The rotor's harmonic response: R(j k) X = -F on the forced wave (tuned) or on every wave.
class HarmonicSystem {
 public:
  HarmonicSystem(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
                 const RotorAeroModel& model, const EngineOrderForcing& forcing, bool coupling,
                 const InterbladeCoupling& interblade)
      : structure_(blades, flow, model.blades(), interblade),
        units_(flow),
        blades_(model.blades()),
        forced_wave_(((-forcing.engine_order) % blades_ + blades_) % blades_),
        system_(detail::assemble(structure_, realise(model, coupling, blades_),
                                 waves_of(structure_.mistuned(), blades_, forced_wave_))) {
    const int w = structure_.mistuned() ? forced_wave_ : 0;
    force_ = VectorXcd::Zero(2 * system_.waves());
    force_[2 * w] = forcing.lift_amplitude / units_.lift;
    force_[2 * w + 1] = forcing.moment_amplitude / units_.moment;
  }

  bool mistuned() const { return structure_.mistuned(); }
  int forced_wave() const { return forced_wave_; }

  // x_n = sum_w X_w exp(j n beta_w), h = c X_h.
  std::vector<BladeHarmonic> solve(double frequency_hz) const {
    const double k = units_.reduced_frequency(frequency_hz);
    const VectorXcd x =
        detail::reduced_dynamics(system_, Complex(0.0, k)).partialPivLu().solve(-force_);
    std::vector<BladeHarmonic> harmonics(blades_);
    for (int n = 0; n < blades_; ++n) {
      for (int w = 0; w < system_.waves(); ++w) {
        const Complex phase =
            std::polar(1.0, 2.0 * kPi * ((n * system_.ibpas[w]) % blades_) / blades_);
        harmonics[n].h += units_.length * x[2 * w] * phase;
        harmonics[n].alpha += x[2 * w + 1] * phase;
      }
      if (!std::isfinite(std::abs(harmonics[n].h)) ||
          !std::isfinite(std::abs(harmonics[n].alpha))) {
        throw InputError("frequency", "the steady response at " + std::to_string(frequency_hz) +
                                          " Hz is not finite: the forced system is singular there");
      }
    }
    return harmonics;
  }

 private:
  detail::RotorStructure structure_;
  EngineUnits units_;
  int blades_;
  int forced_wave_;
  AeroelasticSystem system_;
  VectorXcd force_;
};

double magnitude(const BladeHarmonic& harmonic, int dof) {
  return std::abs(dof == 0 ? harmonic.h : harmonic.alpha);
}

// The responses of the peak searches, each frequency solved once for every blade: searches of
// blades that share a resonance (a symmetric mistuning pattern) share their trial frequencies.
class SolvedFrequencies {
 public:
  explicit SolvedFrequencies(const HarmonicSystem& system) : system_(system) {}

  double amplitude(double frequency_hz, int blade, int dof) {
    auto found = solved_.find(frequency_hz);
    if (found == solved_.end()) {
      found = solved_.emplace(frequency_hz, system_.solve(frequency_hz)).first;
    }
    return magnitude(found->second[blade], dof);
  }

  long solves() const { return static_cast<long>(solved_.size()); }

 private:
  const HarmonicSystem& system_;
  std::map<double, std::vector<BladeHarmonic>> solved_;
};

// Golden-section search for the maximum of |x| on [low, high] (unimodal there).
AmplitudePeak refine_peak(SolvedFrequencies& solved, int blade, int dof, double low, double high,
                          double tolerance) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  const auto amplitude = [&](double f) { return solved.amplitude(f, blade, dof); };
  double a = low, b = high;
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = amplitude(c), fd = amplitude(d);
  while (b - a > tolerance * b) {
    if (fc > fd) {
      b = d, d = c, fd = fc;
      c = b - ratio * (b - a);
      fc = amplitude(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + ratio * (b - a);
      fd = amplitude(d);
    }
  }
  return fc > fd ? AmplitudePeak{fc, c, false} : AmplitudePeak{fd, d, false};
}

AmplitudePeak peak_of(SolvedFrequencies& solved, const ForcedResponse& sweep, int blade, int dof,
                      const ForcedResponseOptions& options) {
  const int points = static_cast<int>(sweep.frequencies_hz.size());
  int best = 0;
  for (int i = 1; i < points; ++i) {
    if (magnitude(sweep.harmonics[i][blade], dof) > magnitude(sweep.harmonics[best][blade], dof)) {
      best = i;
    }
  }
  const AmplitudePeak grid{magnitude(sweep.harmonics[best][blade], dof), sweep.frequencies_hz[best],
                           best == 0 || best == points - 1};
  if (grid.at_sweep_end || !options.refine_peaks) return grid;
  const AmplitudePeak refined = refine_peak(solved, blade, dof, sweep.frequencies_hz[best - 1],
                                            sweep.frequencies_hz[best + 1], options.peak_tolerance);
  return refined.amplitude > grid.amplitude ? refined : grid;
}

}  // namespace

std::vector<BladeHarmonic> steady_response(const std::vector<BladeProperties>& blades,
                                           const FlowConditions& flow, const RotorAeroModel& model,
                                           const EngineOrderForcing& forcing, double frequency_hz,
                                           bool coupling, const InterbladeCoupling& interblade) {
  return HarmonicSystem(blades, flow, model, forcing, coupling, interblade).solve(frequency_hz);
}

ForcedResponse forced_response(const std::vector<BladeProperties>& blades,
                               const FlowConditions& flow, const RotorAeroModel& model,
                               const EngineOrderForcing& forcing,
                               const ForcedResponseOptions& options,
                               const InterbladeCoupling& interblade) {
  const std::vector<double>& f = options.frequencies_hz;
  if (f.empty()) throw std::invalid_argument("the sweep has no frequencies");
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!(f[i] > 0.0) || !std::isfinite(f[i]) || (i > 0 && !(f[i] > f[i - 1]))) {
      throw std::invalid_argument("the sweep's frequencies must be positive and ascending");
    }
  }
  if (!(options.peak_tolerance > 0.0)) {
    throw std::invalid_argument("the peak tolerance must be positive");
  }
  const HarmonicSystem system(blades, flow, model, forcing, options.coupling, interblade);
  ForcedResponse response;
  response.frequencies_hz = f;
  response.mistuned = system.mistuned();
  response.forced_wave = system.forced_wave();
  for (double frequency : f) response.harmonics.push_back(system.solve(frequency));
  // A tuned rotor's blades move alike, only the phase differs: one blade's peaks serve all.
  SolvedFrequencies solved(system);
  const int searched = response.mistuned ? static_cast<int>(blades.size()) : 1;
  for (int n = 0; n < searched; ++n) {
    response.peaks.push_back(
        {peak_of(solved, response, n, 0, options), peak_of(solved, response, n, 1, options)});
  }
  response.peaks.resize(blades.size(), response.peaks.front());
  response.solves = static_cast<long>(f.size()) + solved.solves();
  return response;
}

AmplitudeMagnification amplitude_magnification(const ForcedResponse& mistuned,
                                               const ForcedResponse& tuned) {
  const auto largest = [](const ForcedResponse& response, int dof, int* blade) {
    double peak = 0.0;
    for (std::size_t n = 0; n < response.peaks.size(); ++n) {
      const AmplitudePeak& p = dof == 0 ? response.peaks[n].h : response.peaks[n].alpha;
      if (p.amplitude > peak) {
        peak = p.amplitude;
        if (blade) *blade = static_cast<int>(n);
      }
    }
    return peak;
  };
  AmplitudeMagnification magnification;
  const double tuned_h = largest(tuned, 0, nullptr), tuned_alpha = largest(tuned, 1, nullptr);
  const double h = largest(mistuned, 0, &magnification.h_blade);
  const double alpha = largest(mistuned, 1, &magnification.alpha_blade);
  magnification.h = tuned_h > 0.0 ? h / tuned_h : 0.0;
  magnification.alpha = tuned_alpha > 0.0 ? alpha / tuned_alpha : 0.0;
  return magnification;
}

}  // namespace indicial
