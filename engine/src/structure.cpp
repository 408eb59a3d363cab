#include "indicial/structure.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "indicial/cascade.h"

namespace indicial {
namespace {

void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(name) + " must be positive and finite");
  }
}

}  // namespace

void validate(const BladeProperties& blade) {
  require_positive(blade.mass, "mass");
  require_positive(blade.inertia, "inertia");
  require_positive(blade.bending_stiffness, "bending_stiffness");
  require_positive(blade.torsion_stiffness, "torsion_stiffness");
  if (!std::isfinite(blade.cg_offset)) throw std::invalid_argument("cg_offset must be finite");
}

void validate(const FlowConditions& flow) {
  require_positive(flow.density, "density");
  require_positive(flow.velocity, "velocity");
  require_positive(flow.chord, "chord");
}

double inertia_about_elastic_axis(const BladeProperties& blade) {
  return blade.inertia + blade.mass * blade.cg_offset * blade.cg_offset;
}

InVacuumFrequencies in_vacuum_frequencies(const BladeProperties& blade) {
  // det(M) w^4 - (K_h M_aa + K_a m) w^2 + K_h K_a = 0 with det(M) = m I_G.
  const double a = blade.mass * blade.inertia;
  const double b = blade.bending_stiffness * inertia_about_elastic_axis(blade) +
                   blade.torsion_stiffness * blade.mass;
  const double c = blade.bending_stiffness * blade.torsion_stiffness;
  const double q = 0.5 * (b + std::sqrt(std::max(b * b - 4.0 * a * c, 0.0)));
  const double to_hz = 1.0 / (2.0 * kPi);
  return {std::sqrt(c / q) * to_hz, std::sqrt(q / a) * to_hz};
}

EngineUnits::EngineUnits(const FlowConditions& flow)
    : length(flow.chord),
      velocity(flow.velocity),
      rate(flow.velocity / flow.chord),
      lift(flow.density * flow.velocity * flow.velocity * flow.chord),
      moment(lift * flow.chord),
      density_(flow.density) {}

double EngineUnits::stiffness(int row, int column) const {
  double scale = density_ * velocity * velocity;
  for (int power = 0; power < row + column; ++power) scale *= length;
  return scale;
}

double EngineUnits::mass(int row, int column) const {
  double scale = density_ * length * length;
  for (int power = 0; power < row + column; ++power) scale *= length;
  return scale;
}

double EngineUnits::reduced_frequency(double frequency_hz) const {
  return 2.0 * kPi * frequency_hz / rate;
}

StructuralMatrices engine_matrices(const BladeProperties& blade, const FlowConditions& flow) {
  const EngineUnits units(flow);
  const double static_moment = blade.mass * blade.cg_offset / units.mass(0, 1);
  StructuralMatrices matrices;
  matrices.mass << blade.mass / units.mass(0, 0), static_moment, static_moment,
      inertia_about_elastic_axis(blade) / units.mass(1, 1);
  matrices.stiffness << blade.bending_stiffness / units.stiffness(0, 0), 0.0, 0.0,
      blade.torsion_stiffness / units.stiffness(1, 1);
  return matrices;
}

}  // namespace indicial
