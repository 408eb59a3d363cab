#include "march_initial_state.h"

#include <string>
#include <vector>

#include "indicial/input_error.h"

namespace indicial::detail {
namespace {

// The per-blade values of one initial list in engine units (zeros when empty).
std::vector<double> blade_values(const std::vector<double>& values, int blades, double scale,
                                 const char* name, const char* field) {
  if (values.empty()) return std::vector<double>(blades, 0.0);
  if (static_cast<int>(values.size()) != blades) {
    throw InputError(std::string("initial/") + field,
                     std::string("initial ") + name + " needs " + std::to_string(blades) +
                         " entries, has " + std::to_string(values.size()));
  }
  std::vector<double> scaled(values);
  for (double& value : scaled) value *= scale;
  return scaled;
}

}  // namespace

Eigen::VectorXcd initial_state(const InitialConditions& initial, const FlowConditions& flow,
                               BladeTransform& transform, const LagLayout* lags) {
  const int blades = transform.blades(), nl = transform.ibpa_count();
  const EngineUnits units(flow);
  const auto h = blade_values(initial.h, blades, 1.0 / units.length, "h", "h");
  const auto alpha = blade_values(initial.alpha, blades, 1.0, "alpha", "alpha_deg");
  const auto h_dot = blade_values(initial.h_dot, blades, 1.0 / units.velocity, "h_dot", "h_dot");
  const auto alpha_dot =
      blade_values(initial.alpha_dot, blades, 1.0 / units.rate, "alpha_dot", "alpha_dot_deg");
  Eigen::VectorXcd z = Eigen::VectorXcd::Zero(4 * nl + (lags ? lags->size() : 0));
  transform.forward(h.data(), z.data());
  transform.forward(alpha.data(), z.data() + nl);
  transform.forward(h_dot.data(), z.data() + 2 * nl);
  transform.forward(alpha_dot.data(), z.data() + 3 * nl);
  if (lags) {
    const Eigen::ArrayXcd pitch = z.segment(nl, nl).array();
    for (const LagKind& kind : lags->kinds) {
      if (kind.dof != 1) continue;
      for (int p = 0; p < kind.poles; ++p) {
        const int first = 4 * nl + kind.first + p * nl;
        z.segment(first, nl).array() = pitch / lags->rate().segment(kind.first + p * nl, nl);
      }
    }
  }
  return z;
}

}  // namespace indicial::detail
