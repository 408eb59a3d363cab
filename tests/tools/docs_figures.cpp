// Regenerates the figures in docs/figures/ and prints the result tables of docs/results.md:
//   build/tests/docs_figures docs/figures > docs/results-tables.md
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "fit_service.h"
#include "flutter_request.h"
#include "indicial/cascade_fit.h"
#include "indicial/stability.h"
#include "job_request.h"
#include "mode_plots.h"
#include "plots.h"
#include "stability_request.h"

using nlohmann::json;
namespace service = indicial::service;

namespace {

json example(const std::string& name) {
  std::ifstream file(std::string(INDICIAL_SOURCE_DIR) + "/clients/examples/" + name + ".json");
  return json::parse(file);
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  std::fprintf(stderr, "wrote %s\n", path.c_str());
}

std::string number(const json& value) {
  if (value.is_null()) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.5f", value.get<double>());
  return text;
}

void fit_figures_and_table(const std::string& folder) {
  const service::Limits limits;
  const json fit = service::fit_document(example("fit_reference"), limits, nullptr).document;
  write(folder + "/fit_reference.svg", service::fit_plot_svg(fit));
  std::printf("### Fitted decay rates and errors, reference cascade, 2 poles\n\n");
  std::printf("| IBPA | coefficient | mu_1 | mu_2 | max error | RMS error | condition |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& ibpa : fit["ibpas"]) {
    for (const char* name : {"C_Lh", "C_La", "C_Mh", "C_Ma"}) {
      const json& f = ibpa[name];
      std::printf("| %.0f | %s | %.4f | %.4f | %.2e | %.2e | %.1f |\n",
                  ibpa["ibpa_deg"].get<double>(), name, f["mu"][0].get<double>(),
                  f["mu"][1].get<double>(), f["max_error"].get<double>(),
                  f["rms_error"].get<double>(), f["condition_number"].get<double>());
    }
  }
  std::printf("\n");
}

void damping_table() {
  const service::Limits limits;
  std::printf("### Damping checks: decay time constants [s]\n\n");
  std::printf("Coupling off; marched (successive peaks) vs eigenvalues vs the first-order\n");
  std::printf("frequency-domain formula at the in-air frequency (p-k), blade 0.\n\n");
  std::printf(
      "| run | steps per 0.03 s | marched | eigenvalue | marched error | frequency domain |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const char* name : {"damping_bending_ibpa0", "damping_bending_ibpa180",
                           "damping_torsion_ibpa0", "damping_torsion_ibpa180"}) {
    const bool bending = std::string(name).find("bending") != std::string::npos;
    for (int steps : {100, 500, 1000, 4000}) {
      json request = example(name);
      request["time"]["steps"] = steps;
      const json summary = (*service::job_result_document(request, limits, nullptr,
                                                          nullptr))["summary"]["blades"][0];
      const json& marched = summary[bending ? "tau_h" : "tau_alpha"];
      const json& eigen = summary[bending ? "tau_h_eigen" : "tau_alpha_eigen"];
      const double error =
          (marched.is_null() || eigen.is_null())
              ? NAN
              : (marched.get<double>() - eigen.get<double>()) / eigen.get<double>();
      std::printf("| %s | %d | %s | %s | %+.3f%% | %s |\n", name, steps, number(marched).c_str(),
                  number(eigen).c_str(), 100.0 * error,
                  number(summary[bending ? "tau_h_frequency_domain" : "tau_alpha_frequency_domain"])
                      .c_str());
    }
  }
  std::printf("\n");
}

void reference_run_figures(const std::string& folder) {
  const service::Limits limits;
  for (const char* name :
       {"blade0_stagger30", "blade0_stagger0", "blade0_pitch2", "blade0_torsion_x4",
        "mistuned_rotor", "forced_response_eo1", "damping_bending_ibpa180",
        "damping_torsion_ibpa180", "friction_damped_rotor"}) {
    const auto result = service::job_result_document(example(name), limits, nullptr, nullptr);
    write(folder + "/" + name + ".svg", service::job_plot_svg(*result, example(name)));
  }
}

void damping_against_ibpa(const std::string& folder) {
  const indicial::Cascade cascade{30.0 * indicial::kPi / 180.0, 1.0, 0.5};
  const indicial::FlowConditions flow{1.225, 75.0, 0.1};
  const indicial::BladeProperties blade{0.8640, 0.000462, 0.0, 394600.0, 211.0};
  indicial::CascadeFitOptions settings;
  settings.rational.poles = 2;
  const service::Limits limits;
  json rotor36 = example("stability_reference");
  rotor36["blades"] = 36;
  write(
      folder + "/damping_against_ibpa.svg",
      service::stability_plot_svg(service::stability_document(rotor36, limits, nullptr), rotor36));

  std::printf("### Tuned reference rotor (B = 4): aeroelastic modes\n\n");
  std::printf("| IBPA | frequency [Hz] | damping ratio | decay time [s] |\n|---|---|---|---|\n");
  const auto four = indicial::fit_rotor(cascade, 4, settings);
  for (const auto& wave : indicial::tuned_rotor_modes(blade, flow, four, true)) {
    for (const auto& mode : wave.modes) {
      std::printf("| %.0f | %.3f | %.5f | %.5f |\n", wave.ibpa * 180.0 / indicial::kPi,
                  mode.frequency_hz, mode.damping_ratio, mode.decay_time.value_or(NAN));
    }
  }
  std::printf("\n");
}

// The V-g and V-f diagrams of the reference rotor's sweep (docs/flutter.md).
void flutter_figure(const std::string& folder) {
  const json request = example("flutter_reference");
  const json sweep = service::flutter_document(request, service::Limits(), nullptr);
  write(folder + "/flutter_reference.svg", service::flutter_plot_svg(sweep, request));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string folder = argc > 1 ? argv[1] : "docs/figures";
  fit_figures_and_table(folder);
  damping_table();
  damping_against_ibpa(folder);
  flutter_figure(folder);
  reference_run_figures(folder);
  return 0;
}
