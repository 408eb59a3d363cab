// Times the damped-harmonic (complex-pole) model of a compressible rotor: the fits of the
// reference cascade's coefficients at M = 0.5 and 0.7 (4 blades: IBPA 0, 90, 180 deg; 101
// samples on |k| <= 10, the coefficient table computed once and not timed here, see
// bench_compressible_coefficients), and a 0.1 s march of the rotor with those fits against the
// same march with the incompressible real-lag fits. Prints medians of CPU time.
#include <cstdio>
#include <vector>

#include "cpu_time.h"
#include "indicial/cascade_fit.h"
#include "indicial/coefficients.h"
#include "indicial/frequency_grid.h"
#include "indicial/march.h"

namespace {

using namespace indicial;

const Cascade kReference{30.0 * kPi / 180.0, 1.0, 0.0, 0.0};  // s/c 1, stagger 30, pivot at LE

struct Samples {
  std::vector<double> k;
  std::vector<std::vector<Complex>> values;  // per folded IBPA and coefficient
};

Samples sample(double mach, const std::vector<double>& ibpas) {
  Cascade cascade = kReference;
  cascade.mach = mach;
  Samples samples{evenly_spaced(-10.0, 10.0, 101), {}};
  for (double ibpa : ibpas) {
    const CoefficientTable table = coefficient_table(cascade, {ibpa}, samples.k);
    std::vector<Complex> columns[4];
    for (const CoefficientRow& row : table.rows) {
      columns[0].push_back(row.coefficients.lift_h);
      columns[1].push_back(row.coefficients.lift_alpha);
      columns[2].push_back(row.coefficients.moment_h);
      columns[3].push_back(row.coefficients.moment_alpha);
    }
    for (auto& column : columns) samples.values.push_back(column);
  }
  return samples;
}

double march_ms(const RotorAeroModel& model) {
  const std::vector<BladeProperties> blades(
      4, BladeProperties{0.8640, 0.000462, 0.0, 394600.0, 211.0});
  const FlowConditions flow{1.225, 75.0, 0.10};
  InitialConditions initial;
  initial.h = {0.002, 0.0, 0.0, 0.0};
  initial.alpha = {0.0, 0.01, 0.0, 0.0};
  MarchOptions options;
  options.steps = 1700;
  options.end_time = 0.1;
  return 1e3 * median_cpu_seconds(5, [&] { march(blades, flow, model, initial, options); });
}

}  // namespace

int main() {
  const std::vector<double> folded{0.0, kPi / 2.0, kPi};
  for (double mach : {0.5, 0.7}) {
    const Samples samples = sample(mach, folded);
    RationalFitOptions options;
    options.damped_harmonic = true;
    double worst = 0.0;
    int largest = 0;
    const double fit_ms = 1e3 * median_cpu_seconds(3, [&] {
                            for (std::size_t f = 0; f < samples.values.size(); ++f) {
                              RationalFitOptions own = options;
                              own.real_coefficients = f / 4 != 1;  // IBPA 0 and 180
                              const RationalFit fit = fit_rational(
                                  f % 2 == 0 ? CoefficientForm::bending : CoefficientForm::pitching,
                                  samples.k, samples.values[f], own);
                              worst = std::max(worst, fit.max_error);
                              largest = std::max(largest, fit.poles() + fit.damped_terms());
                            }
                          });
    std::printf(
        "M = %.1f: 12 damped-harmonic fits %8.1f ms cpu (%.1f ms per fit), worst max "
        "error %.4f, most poles %d\n",
        mach, fit_ms, fit_ms / 12.0, worst, largest);
  }
  CascadeFitOptions compressible;
  compressible.rational.damped_harmonic = true;
  Cascade cascade = kReference;
  cascade.mach = 0.5;
  const RotorAeroModel damped = fit_rotor(cascade, 4, compressible);
  const RotorAeroModel real_lags = fit_rotor(kReference, 4, CascadeFitOptions{});
  int states = 0;
  for (const IbpaModel& ibpa : damped.ibpas) {
    for (const RationalFit* fit :
         {&ibpa.lift_h, &ibpa.lift_alpha, &ibpa.moment_h, &ibpa.moment_alpha}) {
      states += fit->poles() + fit->damped_terms();
    }
  }
  std::printf(
      "march 4 blades, 1700 steps: M = 0.5 damped-harmonic (%d lag terms in the fits) %.1f ms cpu, "
      "M = 0 two real lags (32 lag terms) %.1f ms cpu\n",
      states, march_ms(damped), march_ms(real_lags));
  return 0;
}
