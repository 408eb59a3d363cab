// Fits that miss their tolerance are reported wherever they are used; fits that cannot be made
// are 422 naming the field and never reach the cache.
#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <utility>

#include "app_fixture.h"
#include "coefficients_request.h"
#include "fit_service.h"
#include "forces_request.h"
#include "job_request.h"
#include "request_error.h"
#include "stability_request.h"
#include "store.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

// (coefficient, ibpa_deg) of every fit in the document that misses its tolerance.
std::set<std::pair<std::string, double>> misses(const Json& fit_document) {
  std::set<std::pair<std::string, double>> found;
  for (const Json& entry : fit_document.at("ibpas")) {
    for (const char* name : {"C_Lh", "C_La", "C_Mh", "C_Ma"}) {
      const Json& fit = entry.at(name);
      CHECK(fit.at("meets_tolerance").get<bool>() ==
            (fit.at("max_error").get<double>() <= fit_document["fit"]["tolerance"].get<double>()));
      if (!fit.at("meets_tolerance").get<bool>()) found.insert({name, entry["ibpa_deg"]});
    }
  }
  return found;
}

std::set<std::pair<std::string, double>> warned(const Json& warnings) {
  std::set<std::pair<std::string, double>> found;
  for (const Json& warning : warnings) {
    CHECK(warning.at("max_error").get<double>() > warning.at("tolerance").get<double>());
    found.insert({warning.at("coefficient").get<std::string>(), warning.at("ibpa_deg")});
  }
  return found;
}

// The pointer of the RequestError `operation` throws; "none" when it succeeds.
template <typename Operation>
std::string refused_pointer(Operation operation) {
  try {
    operation();
  } catch (const RequestError& error) {
    REQUIRE(error.status() == 422);
    REQUIRE_FALSE(error.errors().empty());
    return error.errors().front().pointer;
  }
  return "none";
}

}  // namespace

TEST_CASE("the reference fit's misses at 90 and 270 deg are warnings in every document using it",
          "[fit][warnings]") {
  const Limits limits;
  const Json fit = fit_document(fit_request(), limits, nullptr).document;
  const auto missed = misses(fit);
  CHECK(missed.count({"C_Lh", 90.0}) == 1);
  CHECK(missed.count({"C_Lh", 270.0}) == 1);
  CHECK(missed.count({"C_Lh", 0.0}) == 0);
  CHECK(warned(fit.at("warnings")) == missed);
  CHECK(fit.at("accuracy_estimate").get<double>() <= 1e-10);

  const Json stability = stability_document(stability_request(), limits, nullptr);
  CHECK(warned(stability.at("warnings")) == missed);
  Json forces_on_four = forces_request();
  forces_on_four["blades"] = 4;
  forces_on_four["motion"]["h"] =
      Json::array({{0.0, 0.001, 0.0, 0.0}, {0.0, 0.0, 0.0, 0.0}, {0, 0, 0, 0}, {0, 0, 0, 0}});
  forces_on_four["motion"]["alpha_deg"] =
      Json::array({{0, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}});
  CHECK(warned(forces_document(forces_on_four, limits, nullptr).at("warnings")) == missed);
  Json job = job_request();
  job["time"] = {{"end", 0.01}, {"steps", 40}};
  const auto result =
      job_result_document(job, limits, nullptr, [](JobPhase, double) { return true; });
  REQUIRE(result);
  CHECK(warned(result->at("warnings")) == missed);

  // Four poles meet the tolerance everywhere: no warnings.
  Json four = fit_request();
  four["fit"]["poles"] = 4;
  CHECK(fit_document(four, limits, nullptr).document.at("warnings").empty());
}

TEST_CASE("a fit with fewer samples than coefficients is 422 naming fit/samples and not stored",
          "[fit][warnings]") {
  TemporaryFolder folder;
  auto store = Store::open((folder.path() / "fits.db").string());
  const Limits limits;
  Json few = fit_request();
  few["fit"]["poles"] = 4;
  few["fit"]["samples"] = 5;
  CHECK(refused_pointer([&] { fit_document(few, limits, store.get()); }) == "/fit/samples");
  few["fit"]["poles"] = "auto";
  few["fit"]["samples"] = 6;
  CHECK(refused_pointer([&] { fit_document(few, limits, store.get()); }) == "/fit/samples");
  Json tiny = fit_request();
  tiny["fit"]["k_max"] = 1e-300;
  CHECK(refused_pointer([&] { fit_document(tiny, limits, store.get()); }) == "/fit/k_max");
  Json tight = fit_request();
  tight["cascade"]["pitch_chord_ratio"] = 1e-300;
  CHECK(refused_pointer([&] { fit_document(tight, limits, store.get()); }) ==
        "/cascade/pitch_chord_ratio");
  Json steep = fit_request();
  steep["cascade"]["stagger_deg"] = 89.99999999999;
  CHECK(refused_pointer([&] { fit_document(steep, limits, store.get()); }) ==
        "/cascade/stagger_deg");
  CHECK(store->list_fits(std::nullopt, 10).items.empty());
}

TEST_CASE("coefficients outside the solver's envelope are 422 naming the field",
          "[coefficients][warnings]") {
  const Limits limits;
  Json steep = coefficients_request();
  steep["cascade"]["stagger_deg"] = 89.99999999999;
  CHECK(refused_pointer([&] { coefficients_document(steep, limits); }) == "/cascade/stagger_deg");
  Json tight = coefficients_request();
  tight["cascade"]["pitch_chord_ratio"] = 1e-4;
  CHECK(refused_pointer([&] { coefficients_document(tight, limits); }) ==
        "/cascade/pitch_chord_ratio");
  const Json good = coefficients_document(coefficients_request(), limits);
  CHECK(good.at("accuracy_estimate").get<double>() <= 1e-10);
  CHECK(good.at("terms") == 24);
}
