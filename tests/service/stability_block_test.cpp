// The stability block and the damping summary of job results.
#include "stability_block.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../engine/aero_test_models.h"
#include "coefficients_request.h"
#include "fit_service.h"
#include "forces_request.h"
#include "indicial/march.h"
#include "indicial/stability.h"
#include "job_request.h"
#include "schema_validator.h"
#include "stability_request.h"

using nlohmann::json;

namespace {

json example(const std::string& name) {
  std::ifstream file(std::string(INDICIAL_SOURCE_DIR) + "/clients/examples/" + name + ".json");
  return json::parse(file);
}

json job_result(const json& request) {
  const auto result = indicial::service::job_result_document(request, indicial::service::Limits{},
                                                             nullptr, nullptr);
  REQUIRE(result);
  // Every result, stability block included, is a JobResult of the published schema.
  CHECK(indicial::service::SchemaValidator::published().validate("JobResult", *result).empty());
  return *result;
}

}  // namespace

TEST_CASE("the mistuned rotor example is reported unstable, as the dense eigen-analysis says",
          "[stability_block][reference]") {
  json request = example("mistuned_rotor");
  const json result = job_result(request);
  const json& stability = result["stability"];
  CHECK(stability["stable"] == false);
  CHECK(stability["method"] == "rotor_shift_invert");
  json altered = result;
  altered["stability"]["least_damped_mode"]["ibpa"] = 0.0;  // not a field of the schema
  CHECK(!indicial::service::SchemaValidator::published().validate("JobResult", altered).empty());
  const json& mode = stability["least_damped_mode"];
  // The independent reference: every mode of the whole rotor from the dense eigen-solve.
  for (const char* key : {"initial", "time", "output"}) request.erase(key);
  request["aero"].erase("convolution");
  request["aero"].erase("history_steps");
  const json dense =
      indicial::service::stability_document(request, indicial::service::Limits{}, nullptr);
  double least = 1.0, frequency = 0.0;
  for (const json& m : dense["mistuned"]["modes"]) {
    if (m["damping_ratio"].get<double>() < least) {
      least = m["damping_ratio"];
      frequency = m["frequency_hz"];
    }
  }
  CHECK(least < 0.0);
  CHECK(mode["damping_ratio"].get<double>() == Approx(least).epsilon(1e-9));
  // The shift-invert search and the dense solve label the same mode alike.
  for (const json& m : dense["mistuned"]["modes"]) {
    if (m["damping_ratio"].get<double>() != least) continue;
    CHECK(mode["bending_share"].get<double>() ==
          Approx(m["bending_share"].get<double>()).margin(1e-9));
    CHECK(mode["label"] == m["label"]);
  }
  CHECK(mode["frequency_hz"].get<double>() == Approx(frequency).epsilon(1e-12));
  CHECK(mode["decay_time"].is_null());  // it grows
  CHECK(mode["participation"].size() == 4);
  CHECK(mode["dominant_blade"].is_number_integer());
  // No single IBPA describes a mistuned rotor's motion.
  CHECK(result["summary"]["frequency_domain"]["bending"].is_null());
  for (const json& blade : result["summary"]["blades"]) {
    CHECK(blade["tau_h_frequency_domain"].is_null());
  }
}

TEST_CASE("the frequency-domain decay time names its IBPA and is null for a mixed-IBPA start",
          "[stability_block][pk]") {
  json request = example("damping_bending_ibpa180");
  const json antiphase = job_result(request);
  const json& which = antiphase["summary"]["frequency_domain"]["bending"];
  REQUIRE(which.is_object());
  CHECK(which["ibpa_deg"] == 180.0);
  // The aero-loaded frequency lies near the in-vacuum 107.6 Hz, not on it.
  CHECK(which["frequency_hz"].get<double>() == Approx(107.6).epsilon(0.05));
  CHECK(std::abs(which["frequency_hz"].get<double>() - 107.6) > 0.01);
  CHECK(antiphase["summary"]["frequency_domain"]["torsion"].is_null());  // at rest
  for (const json& blade : antiphase["summary"]["blades"]) {
    CHECK(blade["tau_h_frequency_domain"].is_number());
    CHECK(blade["tau_alpha_frequency_domain"].is_null());
  }
  // The self-checks: marched and frequency-domain bending decay against the eigenvalue's.
  const json& checks = antiphase["stability"]["checks"];
  REQUIRE(checks.size() == 2);
  for (const json& check : checks) {
    CHECK(check["dof"] == "bending");
    CHECK(check["pass"] == true);
    CHECK(check["relative_difference"].get<double>() <= check["tolerance"].get<double>());
  }
  CHECK(antiphase["stability"]["stable"] == true);
  CHECK(antiphase["stability"]["diverging"] == false);
  CHECK(antiphase["stability"]["least_damped_mode"].contains("ibpa_deg"));

  // Blade 0 alone displaced: the waves beta and -beta of every phase angle are excited.
  request["initial"]["h"] = {0.002, 0.0, 0.0, 0.0};
  const json single_blade = job_result(request);
  CHECK(single_blade["summary"]["frequency_domain"]["bending"].is_null());
  CHECK(single_blade["stability"]["checks"].empty());  // the waves beat: nothing to check
  for (const json& blade : single_blade["summary"]["blades"]) {
    CHECK(blade["tau_h_frequency_domain"].is_null());
    CHECK(blade["tau_h_eigen"].is_number());
  }
  // Coupling on: the blade is no longer a single-DOF oscillator.
  request["initial"]["h"] = {0.002, -0.002, 0.002, -0.002};
  request["aero"]["coupling"] = true;
  CHECK(job_result(request)["summary"]["frequency_domain"]["bending"].is_null());
}

TEST_CASE("a fluttering march is flagged diverging and a decaying one is not",
          "[stability_block]") {
  using namespace indicial;
  using namespace indicial::test;
  auto destabilised = [](double beta) {
    IbpaModel model = jones_model(beta);
    model.lift_h.a[0] = -model.lift_h.a[0];              // negative bending damping
    model.moment_alpha.a[3] = -model.moment_alpha.a[3];  // negative pitch damping
    return model;
  };
  MarchOptions settings;
  settings.end_time = 0.1;
  settings.steps = 2000;
  settings.coupling = false;
  const InitialConditions start{{0.002}, {0.01}, {}, {}};
  for (bool fluttering : {false, true}) {
    const RotorAeroModel model = rotor_model(1, fluttering ? destabilised : jones_model);
    const MarchResult result = march({reference_blade()}, reference_flow(), model, start, settings);
    CHECK(service::marched_envelope_diverges(result.histories) == fluttering);
    CHECK(rotor_stability({reference_blade()}, reference_flow(), model, false).stable ==
          !fluttering);
  }
  // A forced response building up to its amplitude grows, but ever more slowly: not diverging.
  MarchHistories forced;
  forced.h = BladeSeries::Zero(4001, 1);
  forced.alpha = BladeSeries::Zero(4001, 1);
  for (int i = 0; i <= 4000; ++i) {
    const double t = 1e-4 * i;
    forced.t.push_back(t);
    forced.h(i, 0) = (1.0 - std::exp(-t / 0.05)) * std::sin(2 * kPi * 100.0 * t);
  }
  CHECK(!service::marched_envelope_diverges(forced));
}

TEST_CASE("the tuned table of a mistuned stability request is that of the nominal blade",
          "[stability_block]") {
  json tuned = example("stability_reference");
  json mistuned = tuned;
  // Blade 0 itself is mistuned: the tuned rotor is still the "structure" blade's.
  mistuned["mistuning"] = {{{"blade", 0}, {"bending_stiffness", 1.1 * 394600.0}}};
  const indicial::service::Limits limits;
  const json nominal = indicial::service::stability_document(tuned, limits, nullptr);
  const json with_mistuning = indicial::service::stability_document(mistuned, limits, nullptr);
  CHECK(nominal["mistuned"].is_null());
  REQUIRE(with_mistuning["mistuned"].is_object());
  CHECK(with_mistuning["tuned"] == nominal["tuned"]);
}
