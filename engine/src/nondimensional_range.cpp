#include "indicial/nondimensional_range.h"

#include <cmath>
#include <sstream>
#include <string>

#include "indicial/input_error.h"

namespace indicial {
namespace {

using Range = NondimensionalRange;

// Throws InputError at `field` unless lo <= value <= hi (NaN and infinities are outside).
void require_within(double value, double lo, double hi, const char* field, const char* quantity) {
  if (value >= lo && value <= hi) return;
  std::ostringstream message;
  message << quantity << " is " << value << ", outside the range [" << lo << ", " << hi
          << "] the method represents";
  throw InputError(field, message.str());
}

}  // namespace

void validate_scales(const FlowConditions& flow) {
  validate(flow);
  require_within(EngineUnits(flow).rate, Range::kMinTimeScale, Range::kMaxTimeScale,
                 "flow/velocity", "the time scale U / c [1/s]");
  require_within(flow.density * flow.velocity * flow.velocity, Range::kMinDynamicPressure,
                 Range::kMaxDynamicPressure, "flow/density", "the dynamic pressure rho U^2 [Pa]");
}

void validate_nondimensional(const BladeProperties& blade, const FlowConditions& flow) {
  validate(blade);
  validate_scales(flow);
  const double c = flow.chord, time_scale = EngineUnits(flow).rate;
  const double mass_ratio = blade.mass / flow.density / c / c;
  require_within(mass_ratio, Range::kMinMassRatio, Range::kMaxMassRatio, "structure/mass",
                 "the mass ratio m / (rho c^2)");
  require_within(blade.inertia / blade.mass / c / c, Range::kMinGyrationRatio,
                 Range::kMaxGyrationRatio, "structure/inertia",
                 "the radius of gyration ratio I_G / (m c^2)");
  require_within(std::abs(blade.cg_offset) / c, 0.0, Range::kMaxOffsetRatio, "structure/cg_offset",
                 "the offset ratio |d| / c");
  // Reduced frequency k = omega c / U of each uncoupled DOF in vacuum.
  const double inertia_ea = inertia_about_elastic_axis(blade);
  require_within(std::sqrt(blade.bending_stiffness / blade.mass) / time_scale,
                 Range::kMinReducedFrequency, Range::kMaxReducedFrequency,
                 "structure/bending_stiffness",
                 "the bending reduced frequency sqrt(K_h / m) c / U");
  require_within(std::sqrt(blade.torsion_stiffness / inertia_ea) / time_scale,
                 Range::kMinReducedFrequency, Range::kMaxReducedFrequency,
                 "structure/torsion_stiffness",
                 "the torsion reduced frequency sqrt(K_a / I_ea) c / U");
}

}  // namespace indicial
