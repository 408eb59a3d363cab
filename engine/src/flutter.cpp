#include "indicial/flutter.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "aeroelastic_system.h"
#include "bracketed_root.h"
#include "indicial/input_error.h"
#include "mode_shape.h"
#include "rotor_structure.h"

namespace indicial {
namespace {

// A mode's motion in the traveling waves it lives in (mode_shape.h): its squared entries are the
// strain energies of bending and torsion.
using Motion = detail::StrainMotion;
using detail::bending_share;

// An eigenvalue is static (zero frequency) when |Im| is below this share of its modulus.
constexpr double kStaticShare = 1e-8;

struct WaveMode {
  AeroelasticMode mode;
  Motion motion;
};

// The structural modes of positive frequency of one wave at one velocity, and the sign of the
// wave's determinant (product of all eigenvalues; for a real wave it changes sign exactly when
// a real eigenvalue passes through zero).
struct WaveSolution {
  std::vector<WaveMode> modes;  // ascending frequency
  double determinant_sign = 1.0;
  bool static_unstable = false;  // a real eigenvalue with Re > 0
};

// The traveling waves solved as one system: one wave of a tuned rotor, or all of a mistuned one
// (its mistuning couples them). `real`: the system is similar to a real one (beta = 0 or pi of a
// tuned rotor, or the whole rotor), so its determinant is real.
struct WaveGroup {
  std::vector<int> waves;
  bool real = false;
};

std::vector<WaveGroup> wave_groups(int blades, bool mistuned) {
  std::vector<WaveGroup> groups;
  if (mistuned) {
    WaveGroup rotor{std::vector<int>(blades), true};
    for (int l = 0; l < blades; ++l) rotor.waves[l] = l;
    return {rotor};
  }
  for (int l = 0; l < blades; ++l) groups.push_back({{l}, l == 0 || 2 * l == blades});
  return groups;
}

class WaveSolver {
 public:
  WaveSolver(const std::vector<BladeProperties>& blades, const RotorAeroModel& model,
             const FlutterOptions& options)
      : blades_(blades),
        options_(options),
        aero_(realise(model, options.coupling, model.blades())),
        energy_scale_(detail::strain_scale(blades, options.chord)) {}

  FlowConditions flow_at(double velocity) const {
    return {options_.density, velocity, options_.chord};
  }

  WaveSolution solve(const WaveGroup& group, double velocity) {
    const FlowConditions flow = flow_at(velocity);
    const detail::RotorStructure structure(blades_, flow, aero_.blades);
    const detail::AeroelasticSystem system = detail::assemble(structure, aero_, group.waves);
    const detail::Eigensystem eigen = detail::solve(system);
    ++solves_;
    WaveSolution solution;
    Complex phase = 1.0;
    for (int k = 0; k < eigen.eigenvalues.size(); ++k) {
      const Complex lambda = eigen.eigenvalues[k];
      phase *= lambda / std::abs(lambda);
      const bool is_static = std::abs(lambda.imag()) <= kStaticShare * std::abs(lambda);
      if (is_static && lambda.real() > 0.0) solution.static_unstable = true;
      if (!eigen.structural[k] || is_static || lambda.imag() < 0.0) continue;
      const Motion motion = detail::strain_motion(system, eigen.eigenvectors.col(k), energy_scale_);
      WaveMode mode{detail::mode_of(lambda, eigen.share[k], flow), motion};
      if (!std::isfinite(mode.mode.damping_ratio) || !std::isfinite(mode.mode.frequency_hz)) {
        throw InputError("structure", "a mode of this structure and flow is not a finite number");
      }
      solution.modes.push_back(mode);
    }
    solution.determinant_sign = phase.real() >= 0.0 ? 1.0 : -1.0;
    std::sort(solution.modes.begin(), solution.modes.end(),
              [](const WaveMode& a, const WaveMode& b) {
                return a.mode.frequency_hz < b.mode.frequency_hz;
              });
    return solution;
  }

  int solves() const { return solves_; }

 private:
  std::vector<BladeProperties> blades_;
  const FlutterOptions& options_;
  AeroStateSpace aero_;
  Eigen::Vector2d energy_scale_;  // from the engine's (H / c, A) to Motion
  int solves_ = 0;
};

// The wave of `group` that carries the largest share of the motion's strain energy.
int dominant_wave(const WaveGroup& group, const Motion& motion) {
  int best = 0;
  for (int w = 1; w < static_cast<int>(group.waves.size()); ++w) {
    if (motion.segment<2>(2 * w).squaredNorm() > motion.segment<2>(2 * best).squaredNorm()) {
      best = w;
    }
  }
  return group.waves[best];
}

// The modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2): 1 for the same motion.
double assurance(const Motion& a, const Motion& b) {
  const double norms = a.squaredNorm() * b.squaredNorm();
  return norms > 0.0 ? std::norm(a.dot(b)) / norms : 0.0;
}

// The index of the mode whose motion is most like `motion` (-1 when there is none).
int most_like(const std::vector<WaveMode>& modes, const Motion& motion) {
  int best = -1;
  double best_assurance = -1.0;
  for (std::size_t m = 0; m < modes.size(); ++m) {
    const double a = assurance(modes[m].motion, motion);
    if (a > best_assurance) {
      best_assurance = a;
      best = static_cast<int>(m);
    }
  }
  return best;
}

// Assigns the wave's modes to its curves by motion, the most alike pairs first; returns per curve
// the mode index or -1.
std::vector<int> assign(const std::vector<WaveMode>& modes, const std::vector<Motion>& curves) {
  struct Pair {
    double assurance;
    int curve, mode;
  };
  std::vector<Pair> pairs;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    for (std::size_t m = 0; m < modes.size(); ++m) {
      pairs.push_back(
          {assurance(curves[c], modes[m].motion), static_cast<int>(c), static_cast<int>(m)});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& a, const Pair& b) { return a.assurance > b.assurance; });
  std::vector<int> mode_of_curve(curves.size(), -1);
  std::vector<bool> taken(modes.size(), false);
  for (const Pair& pair : pairs) {
    if (mode_of_curve[pair.curve] < 0 && !taken[pair.mode]) {
      mode_of_curve[pair.curve] = pair.mode;
      taken[pair.mode] = true;
    }
  }
  return mode_of_curve;
}

double reduced_frequency(const AeroelasticMode& mode, double velocity, double chord) {
  return 2.0 * kPi * mode.frequency_hz * chord / velocity;
}

void validate_sweep(const std::vector<double>& velocities) {
  if (velocities.empty()) throw InputError("velocity", "the sweep needs at least one velocity");
  for (std::size_t i = 0; i < velocities.size(); ++i) {
    if (!std::isfinite(velocities[i]) || velocities[i] <= 0.0) {
      throw InputError("velocity", "every velocity must be a positive finite number");
    }
    if (i > 0 && !(velocities[i] > velocities[i - 1])) {
      throw InputError("velocity", "the velocities must be strictly ascending");
    }
  }
}

std::string degrees_text(double radians) {
  std::ostringstream text;
  text << radians * 180.0 / kPi;
  return text.str();
}

// "IBPA 90 deg, mode 1" of a tuned rotor, "rotor mode 3 (mostly IBPA 90 deg)" of a mistuned one.
std::string curve_name(const FlutterAnalysis& analysis, const FlutterCurve& curve) {
  if (analysis.mistuned) {
    return "rotor mode " + std::to_string(curve.mode) + " (mostly IBPA " +
           degrees_text(curve.ibpa) + " deg)";
  }
  return "IBPA " + degrees_text(curve.ibpa) + " deg, mode " + std::to_string(curve.mode);
}

// Per curve, the velocities where its reduced frequency exceeds the fit's k_max, as one warning.
void warn_outside_fit(const FlutterAnalysis& analysis, double k_max,
                      std::vector<std::string>& warnings) {
  if (k_max <= 0.0) return;
  for (const FlutterCurve& curve : analysis.curves) {
    int outside = 0;
    double low = 0.0, high = 0.0;
    for (std::size_t i = 0; i < analysis.velocities.size(); ++i) {
      if (!curve.reduced_frequency[i] || *curve.reduced_frequency[i] <= k_max) continue;
      if (outside++ == 0) low = analysis.velocities[i];
      high = analysis.velocities[i];
    }
    if (outside == 0) continue;
    std::ostringstream text;
    text << curve_name(analysis, curve)
         << ": the reduced frequency exceeds the fit's k_max = " << k_max << " at " << outside
         << " of " << analysis.velocities.size() << " velocities (" << low << " to " << high
         << " m/s); the fitted model extrapolates there";
    warnings.push_back(text.str());
  }
}

// The tracked curves of every wave group over the sweep, and per group the solutions.
struct Sweep {
  std::vector<WaveGroup> groups;
  std::vector<std::vector<WaveSolution>> solutions;  // [group][i]
  std::vector<int> group_of_curve;                   // [curve]
  std::vector<std::vector<int>> mode_index;          // [curve][i], -1 where absent
};

Sweep sweep(WaveSolver& solver, std::vector<WaveGroup> groups, int blades,
            FlutterAnalysis& analysis, double chord) {
  Sweep result;
  result.groups = std::move(groups);
  const std::vector<double>& u = analysis.velocities;
  for (std::size_t g = 0; g < result.groups.size(); ++g) {
    const WaveGroup& group = result.groups[g];
    std::vector<WaveSolution> solutions;
    for (double velocity : u) solutions.push_back(solver.solve(group, velocity));
    const int first_curve = static_cast<int>(analysis.curves.size());
    std::vector<Motion> last;
    for (std::size_t m = 0; m < solutions.front().modes.size(); ++m) {
      const Motion& motion = solutions.front().modes[m].motion;
      FlutterCurve curve;
      curve.ibpa_index = dominant_wave(group, motion);
      curve.ibpa = 2.0 * kPi * curve.ibpa_index / blades;
      curve.mode = static_cast<int>(m);
      curve.bending_share = bending_share(motion);
      analysis.curves.push_back(curve);
      result.group_of_curve.push_back(static_cast<int>(g));
      result.mode_index.emplace_back();
      last.push_back(solutions.front().modes[m].motion);
    }
    for (std::size_t i = 0; i < u.size(); ++i) {
      const std::vector<int> chosen = assign(solutions[i].modes, last);
      for (std::size_t c = 0; c < last.size(); ++c) {
        FlutterCurve& curve = analysis.curves[first_curve + c];
        result.mode_index[first_curve + c].push_back(chosen[c]);
        if (chosen[c] < 0) {
          curve.frequency_hz.emplace_back();
          curve.damping_ratio.emplace_back();
          curve.reduced_frequency.emplace_back();
          continue;
        }
        const WaveMode& mode = solutions[i].modes[chosen[c]];
        last[c] = mode.motion;
        curve.frequency_hz.push_back(mode.mode.frequency_hz);
        curve.damping_ratio.push_back(mode.mode.damping_ratio);
        curve.reduced_frequency.push_back(reduced_frequency(mode.mode, u[i], chord));
      }
    }
    result.solutions.push_back(std::move(solutions));
  }
  return result;
}

// The flutter point of curve c between sweep points i and i + 1 (damping > 0 at i, <= 0 at i + 1).
FlutterPoint refine_flutter(WaveSolver& solver, const FlutterAnalysis& analysis, const Sweep& sweep,
                            int c, std::size_t i, const FlutterOptions& options) {
  const FlutterCurve& curve = analysis.curves[c];
  const int g = sweep.group_of_curve[c];
  const Motion reference = sweep.solutions[g][i].modes[sweep.mode_index[c][i]].motion;
  const auto mode_at = [&](double velocity) {
    const WaveSolution solution = solver.solve(sweep.groups[g], velocity);
    const int m = most_like(solution.modes, reference);
    // A mode that turns static inside the bracket has no damping ratio: treat it as unstable.
    return m < 0 ? WaveMode{AeroelasticMode{Complex(1.0, 0.0), 0.0, -1.0, {}, 0.0}, reference}
                 : solution.modes[m];
  };
  const double low = analysis.velocities[i], high = analysis.velocities[i + 1];
  const int before = solver.solves();
  const detail::BracketedRoot root = detail::find_bracketed_root(
      [&](double velocity) { return mode_at(velocity).mode.damping_ratio; }, low,
      *curve.damping_ratio[i], high, *curve.damping_ratio[i + 1], options.damping_tolerance,
      options.velocity_tolerance * high, options.max_refinement_iterations);
  const WaveMode critical = mode_at(root.root);
  FlutterPoint point;
  point.velocity = root.root;
  point.eigenvalue = critical.mode.eigenvalue;
  point.frequency_hz = critical.mode.frequency_hz;
  point.damping_ratio = critical.mode.damping_ratio;
  point.reduced_frequency = reduced_frequency(critical.mode, root.root, options.chord);
  point.curve = c;
  point.ibpa_index = dominant_wave(sweep.groups[g], critical.motion);
  point.ibpa = 2.0 * kPi * point.ibpa_index / static_cast<double>(analysis.blades);
  point.bending_share = bending_share(critical.motion);
  point.within_fit_range = options.fit_k_max <= 0.0 || point.reduced_frequency <= options.fit_k_max;
  point.bracket_low = root.low;
  point.bracket_high = root.high;
  point.iterations = solver.solves() - before;
  return point;
}

std::optional<FlutterPoint> find_flutter(WaveSolver& solver, FlutterAnalysis& analysis,
                                         const Sweep& sweep, const FlutterOptions& options) {
  const std::size_t n = analysis.velocities.size();
  for (const FlutterCurve& curve : analysis.curves) {
    if (curve.damping_ratio.front() && *curve.damping_ratio.front() <= 0.0) {
      analysis.warnings.push_back(curve_name(analysis, curve) +
                                  ": unstable already at the first velocity; the flutter "
                                  "velocity is below the range");
      return std::nullopt;
    }
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    std::optional<FlutterPoint> first;
    for (std::size_t c = 0; c < analysis.curves.size(); ++c) {
      const FlutterCurve& curve = analysis.curves[c];
      if (!curve.damping_ratio[i] || !curve.damping_ratio[i + 1]) continue;
      if (!(*curve.damping_ratio[i] > 0.0 && *curve.damping_ratio[i + 1] <= 0.0)) continue;
      FlutterPoint point = refine_flutter(solver, analysis, sweep, static_cast<int>(c), i, options);
      if (!first || point.velocity < first->velocity) first = point;
    }
    if (first) return first;
  }
  return std::nullopt;
}

// The first velocity where a real system's real eigenvalue passes through zero to Re > 0.
std::optional<DivergencePoint> find_divergence(WaveSolver& solver, FlutterAnalysis& analysis,
                                               const Sweep& sweep, int blades,
                                               const FlutterOptions& options) {
  const std::size_t n = analysis.velocities.size();
  std::optional<DivergencePoint> first;
  for (std::size_t g = 0; g < sweep.groups.size(); ++g) {
    const WaveGroup& group = sweep.groups[g];
    if (!group.real) continue;
    const int l = group.waves.size() == 1 ? group.waves.front() : 0;
    const std::string where = group.waves.size() == 1
                                  ? "IBPA " + degrees_text(2.0 * kPi * l / blades) + " deg"
                                  : std::string("the mistuned rotor");
    const std::vector<WaveSolution>& solutions = sweep.solutions[g];
    if (solutions.front().static_unstable) {
      analysis.warnings.push_back(where + ": a static mode diverges already at the first velocity");
      continue;
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (solutions[i].determinant_sign == solutions[i + 1].determinant_sign ||
          !solutions[i + 1].static_unstable) {
        continue;
      }
      const double low = analysis.velocities[i], high = analysis.velocities[i + 1];
      const int before = solver.solves();
      const double sign_low = solutions[i].determinant_sign;
      const detail::BracketedRoot root = detail::find_bracketed_root(
          [&](double velocity) {
            return solver.solve(group, velocity).determinant_sign * sign_low;
          },
          low, 1.0, high, -1.0, 0.0, options.velocity_tolerance * high,
          options.max_refinement_iterations);
      DivergencePoint point{
          0.5 * (root.low + root.high), l, 2.0 * kPi * l / blades, root.low, root.high,
          solver.solves() - before};
      if (!first || point.velocity < first->velocity) first = point;
      break;
    }
  }
  return first;
}

// The sweep, its flutter and divergence points and their warnings, for tuned or mistuned blades.
FlutterAnalysis analyse(WaveSolver& solver, const RotorAeroModel& model,
                        const FlutterOptions& options, bool mistuned) {
  validate_sweep(options.velocities);
  validate(model);
  FlutterAnalysis analysis;
  analysis.velocities = options.velocities;
  analysis.blades = model.blades();
  analysis.mistuned = mistuned;
  const Sweep tracked =
      sweep(solver, wave_groups(model.blades(), mistuned), model.blades(), analysis, options.chord);
  warn_outside_fit(analysis, options.fit_k_max, analysis.warnings);
  analysis.flutter = find_flutter(solver, analysis, tracked, options);
  analysis.divergence = find_divergence(solver, analysis, tracked, model.blades(), options);
  if (analysis.flutter && !analysis.flutter->within_fit_range) {
    std::ostringstream text;
    text << "the flutter point's reduced frequency k = " << analysis.flutter->reduced_frequency
         << " is above the fit's k_max = " << options.fit_k_max
         << ": the flutter velocity rests on extrapolated aerodynamics; refit with a larger k_max";
    analysis.warnings.push_back(text.str());
  }
  return analysis;
}

}  // namespace

FlutterAnalysis flutter_analysis(const BladeProperties& blade, const RotorAeroModel& model,
                                 const FlutterOptions& options,
                                 const std::optional<FlutterCheckInput>& check) {
  const std::vector<BladeProperties> blades(std::max(model.blades(), 1), blade);
  WaveSolver solver(blades, model, options);
  FlutterAnalysis analysis = analyse(solver, model, options, false);
  if (analysis.flutter && check && check->cascade.mach > 0.0) {
    analysis.warnings.push_back(
        "the fit-free determinant check solves at complex frequency, which the compressible "
        "solver does not: no check at mach > 0");
  } else if (analysis.flutter && check) {
    FlutterPoint& point = *analysis.flutter;
    const FlutterDeterminantCheck result =
        flutter_determinant_check(blade, solver.flow_at(point.velocity), model, point.ibpa_index,
                                  point.eigenvalue, options.coupling, *check);
    if (std::isfinite(result.relative_singular_value) && std::isfinite(result.fit_error_bound) &&
        std::isfinite(result.damping_ratio) && std::isfinite(result.frequency_hz)) {
      point.determinant_check = result;
    } else {
      analysis.warnings.push_back(
          "the fit-free determinant check did not converge at the flutter point: no check");
    }
  }
  analysis.eigen_solves = solver.solves();
  return analysis;
}

FlutterAnalysis mistuned_flutter_analysis(const std::vector<BladeProperties>& blades,
                                          const RotorAeroModel& model,
                                          const FlutterOptions& options) {
  if (static_cast<int>(blades.size()) != model.blades()) {
    throw InputError("blades", "one blade per phase angle of the aerodynamic model is needed");
  }
  WaveSolver solver(blades, model, options);
  FlutterAnalysis analysis = analyse(solver, model, options, true);
  analysis.eigen_solves = solver.solves();
  return analysis;
}

}  // namespace indicial
