// Cost of friction dampers in the march: a fluttering B = 24 rotor (the Jones aerodynamics, the
// centre of gravity 5 % of the chord behind the elastic axis, 125 m/s) with shroud friction in
// bending, marched 1e5 steps from an antiphase start into its limit cycle, against the same march
// without friction and with the contacts as linear springs (coupling). Prints medians of process
// CPU time (not a test).
#include <cstdio>
#include <vector>

#include "../engine/aero_test_models.h"
#include "cpu_time.h"
#include "indicial/friction_damper.h"
#include "indicial/march.h"

using namespace indicial;
using namespace indicial::test;

int main() {
  const int blades = 24;
  const RotorAeroModel model = rotor_model(blades, jones_model);
  BladeProperties blade = reference_blade();
  blade.cg_offset = 0.005;
  const std::vector<BladeProperties> rotor(blades, blade);
  const FlowConditions flow{1.225, 125.0, 0.10};
  const double k_t = 0.015 * blade.bending_stiffness, f_s = k_t * 1e-3;
  FrictionDampers friction;
  friction.contacts = {
      {FrictionContacts::Place::shroud, FrictionContacts::Dof::bending, {f_s}, {k_t}}};
  InterbladeCoupling springs;
  springs.bending_stiffness = {k_t};
  InitialConditions start;
  for (int n = 0; n < blades; ++n) start.h.push_back(n % 2 == 0 ? 4.5e-4 : -4.5e-4);
  MarchOptions options;
  options.steps = 100000;
  options.end_time = 1.0;  // about 100 periods
  options.output_every = 100;
  std::printf("B = %d, %d steps over %.0f s\n", blades, options.steps, options.end_time);
  std::printf("%-24s %10s %10s %12s %14s\n", "march", "substeps", "CPU[ms]", "peak h[mm]",
              "energy[J/m]");
  MarchResult result;
  const struct {
    const char* name;
    InterbladeCoupling coupling;
    FrictionDampers friction;
  } cases[] = {{"no friction", {}, {}},
               {"stuck shroud (springs)", springs, {}},
               {"shroud friction", {}, friction}};
  for (const auto& c : cases) {
    const double seconds = median_cpu_seconds(3, [&] {
      result = march(rotor, flow, model, start, options, {}, nullptr, c.coupling, c.friction);
    });
    const double peak = result.friction ? result.friction->peak_h[0] : 0.0;
    const double energy = result.friction ? result.friction->dissipated_energy[0] : 0.0;
    std::printf("%-24s %10d %10.1f %12.4f %14.4e\n", c.name, result.summary.substeps, 1e3 * seconds,
                1e3 * peak, energy);
  }
}
