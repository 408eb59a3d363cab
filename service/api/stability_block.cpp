#include "stability_block.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "indicial/cascade.h"
#include "mode_label.h"

namespace indicial::service {
namespace {

nlohmann::json least_damped_json(const RotorStability& stability) {
  const RotorMode& least = stability.least_damped;
  nlohmann::json mode = {
      {"frequency_hz", least.mode.frequency_hz},
      {"damping_ratio", least.mode.damping_ratio},
      {"decay_time", least.mode.decay_time ? nlohmann::json(*least.mode.decay_time) : nullptr},
      {"label", mode_label(least.mode.bending_share)},
      {"bending_share", least.mode.bending_share}};
  if (stability.mistuned) {
    mode["dominant_blade"] = least.dominant_blade;
    mode["participation"] = least.blade_participation;
  } else {
    const int blades = static_cast<int>(least.ibpa_content.size());
    const auto l = std::max_element(least.ibpa_content.begin(), least.ibpa_content.end()) -
                   least.ibpa_content.begin();
    mode["ibpa_deg"] = 360.0 * static_cast<double>(l) / blades;
  }
  return mode;
}

// The worst blade of one comparison of decay times, as a check; null when no blade has both.
nlohmann::json decay_check(const nlohmann::json& summary, const char* name, const char* dof,
                           const char* value_key, const char* reference_key, double tolerance) {
  nlohmann::json worst = nullptr;
  double largest = -1.0;
  for (const nlohmann::json& blade : summary["blades"]) {
    if (!blade[value_key].is_number() || !blade[reference_key].is_number()) continue;
    const double value = blade[value_key], reference = blade[reference_key];
    const double difference = std::abs(value - reference) / reference;
    if (difference <= largest) continue;
    largest = difference;
    worst = {{"name", name},
             {"dof", dof},
             {"blade", blade["blade"]},
             {"value", value},
             {"reference", reference},
             {"relative_difference", difference},
             {"tolerance", tolerance},
             {"pass", difference <= tolerance}};
  }
  return worst;
}

}  // namespace

bool marched_envelope_diverges(const MarchHistories& result) {
  if (result.t.size() < 32) return false;
  const double start = result.t.front(), span = result.t.back() - start;
  for (int dof = 0; dof < 2; ++dof) {
    double envelope[4] = {0.0, 0.0, 0.0, 0.0};
    const BladeSeries& x = dof == 0 ? result.h : result.alpha;
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const int quarter = std::min(3, static_cast<int>(4.0 * (result.t[i] - start) / span));
      envelope[quarter] = std::max(envelope[quarter], x.row(i).cwiseAbs().maxCoeff());
    }
    if (!(envelope[1] > 0.0)) continue;
    const double first = envelope[2] / envelope[1], second = envelope[3] / envelope[2];
    if (first > 1.0 && second > 1.0 && std::log(second) >= 0.9 * std::log(first)) return true;
  }
  return false;
}

nlohmann::json stability_block(const RotorStability& stability, const MarchHistories& result,
                               const nlohmann::json& summary) {
  nlohmann::json checks = nlohmann::json::array();
  const char* dofs[][3] = {{"bending", "tau_h", "tau_h_eigen"},
                           {"torsion", "tau_alpha", "tau_alpha_eigen"}};
  for (const auto& [dof, marched, eigen] : dofs) {
    // Only where one mode describes the motion: the conditions of the frequency-domain decay
    // time (a tuned rotor, one traveling wave, a single DOF). Elsewhere the modes beat and no
    // single decay time describes a blade's record.
    if (summary["frequency_domain"][dof].is_null()) continue;
    checks.push_back(
        decay_check(summary, "marched_vs_eigen", dof, marched, eigen, kMarchedDecayTolerance));
    checks.push_back(decay_check(summary, "frequency_domain_vs_eigen", dof,
                                 (std::string(marched) + "_frequency_domain").c_str(), eigen,
                                 kFrequencyDomainDecayTolerance));
  }
  checks.erase(std::remove(checks.begin(), checks.end(), nullptr), checks.end());
  return {{"stable", stability.stable},
          {"method", stability.mistuned ? "rotor_shift_invert" : "per_ibpa"},
          {"modes_examined", stability.modes_examined},
          {"least_damped_mode", least_damped_json(stability)},
          {"diverging", marched_envelope_diverges(result)},
          {"checks", std::move(checks)}};
}

}  // namespace indicial::service
