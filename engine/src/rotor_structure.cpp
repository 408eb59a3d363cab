#include "rotor_structure.h"

#include <stdexcept>
#include <string>

#include "indicial/nondimensional_range.h"

namespace indicial::detail {

RotorStructure::RotorStructure(const std::vector<BladeProperties>& properties,
                               const FlowConditions& flow, int phase_angles,
                               const InterbladeCoupling& interblade) {
  validate(flow);
  if (properties.empty()) throw std::invalid_argument("the rotor has no blades");
  if (static_cast<int>(properties.size()) != phase_angles) {
    throw std::invalid_argument("the rotor has " + std::to_string(properties.size()) +
                                " blades but the aerodynamic model " +
                                std::to_string(phase_angles) + " phase angles");
  }
  mean.mass.setZero();
  mean.stiffness.setZero();
  for (const BladeProperties& blade : properties) {
    validate_nondimensional(blade, flow);
    blades.push_back(engine_matrices(blade, flow));
    mean.mass += blades.back().mass / properties.size();
    mean.stiffness += blades.back().stiffness / properties.size();
  }
  for (std::size_t n = 0; n < properties.size(); ++n) {
    mass_deviation.push_back(blades[n].mass - mean.mass);
    stiffness_deviation.push_back(blades[n].stiffness - mean.stiffness);
    mass_mistuned = mass_mistuned || !(properties[n].mass == properties[0].mass &&
                                       properties[n].inertia == properties[0].inertia &&
                                       properties[n].cg_offset == properties[0].cg_offset);
    stiffness_mistuned = stiffness_mistuned ||
                         !(properties[n].bending_stiffness == properties[0].bending_stiffness &&
                           properties[n].torsion_stiffness == properties[0].torsion_stiffness);
  }
  // A tuned rotor's mean is its blade exactly (no round-off deviation).
  if (!mass_mistuned) {
    mean.mass = blades[0].mass;
    for (auto& deviation : mass_deviation) deviation.setZero();
  }
  if (!stiffness_mistuned) {
    mean.stiffness = blades[0].stiffness;
    for (auto& deviation : stiffness_deviation) deviation.setZero();
  }
  if (!interblade.none()) {
    coupling = engine_coupling(interblade, phase_angles, flow);
    coupled = true;
    coupling_mistuned = !coupling.uniform;
  }
}

}  // namespace indicial::detail
