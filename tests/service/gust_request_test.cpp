// "gust": true on a coefficient request: C_Lw, C_Mw and the acoustic object per row, in the
// published schema, at mach 0 and in the shipped M = 0.5 example.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>

#include "app_fixture.h"
#include "coefficients_request.h"
#include "schema_validator.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

Json with_gust(Json request) {
  request["gust"] = true;
  return request;
}

bool finite_complex(const Json& value) {
  return std::isfinite(value["re"].get<double>()) && std::isfinite(value["im"].get<double>());
}

}  // namespace

TEST_CASE("a coefficient row carries the gust and an empty acoustic object at mach 0", "[gust]") {
  const Json request = with_gust(coefficients_request());
  CHECK(SchemaValidator::published().validate("CoefficientsRequest", request).empty());
  const Json answer = coefficients_document(request, Limits{});
  CHECK(SchemaValidator::published().validate("CoefficientsResponse", answer).empty());
  for (const Json& row : answer["rows"]) {
    CHECK(finite_complex(row["C_Lw"]));
    CHECK(finite_complex(row["C_Mw"]));
    CHECK(row["acoustic"]["cut_on"].empty());
  }
  const Json plain = coefficients_document(coefficients_request(), Limits{});
  for (const Json& row : plain["rows"]) {
    CHECK(!row.contains("C_Lw"));
    CHECK(!row.contains("acoustic"));
  }
  CHECK(plain["rows"][1]["C_Lh"] == answer["rows"][1]["C_Lh"]);
}

TEST_CASE("gust must be a boolean", "[gust]") {
  Json request = coefficients_request();
  request["gust"] = "yes";
  const auto errors = SchemaValidator::published().validate("CoefficientsRequest", request);
  REQUIRE(!errors.empty());
  CHECK(errors.front().pointer == "/gust");
}

TEST_CASE("the M = 0.5 gust example lists the cut-on modes of every row", "[gust]") {
  std::ifstream file(std::string(INDICIAL_SOURCE_DIR) +
                     "/clients/examples/coefficients_mach05_gust.json");
  const Json request = Json::parse(file);
  CHECK(SchemaValidator::published().validate("CoefficientsRequest", request).empty());
  const Json answer = coefficients_document(request, Limits{});
  CHECK(SchemaValidator::published().validate("CoefficientsResponse", answer).empty());
  REQUIRE(answer["rows"].size() == 3 * 4);
  for (const Json& row : answer["rows"]) {
    INFO("ibpa " << row["ibpa_deg"] << " k " << row["k"]);
    CHECK(finite_complex(row["C_Lw"]));
    const Json& modes = row["acoustic"]["cut_on"];
    // IBPA 0: the plane wave propagates at every k > 0. IBPA 90: mode r = 0 cuts on at
    // k = B (pi/2)/M - (pi/2) sin 30 deg = 2.05 (B^2 = 1 - M^2 cos^2 30 deg). IBPA 180: none
    // below k = B pi/M - pi/2 = 4.1.
    const double ibpa = row["ibpa_deg"];
    const double k = row["k"];
    const std::size_t expected = ibpa == 0.0 ? 1 : (ibpa == 90.0 && k > 2.05 ? 1 : 0);
    REQUIRE(modes.size() == expected);
    for (const Json& mode : modes) {
      CHECK(mode["order"] == 0);
      if (ibpa == 0.0) CHECK(mode["upstream"]["axial_wavenumber"].get<double>() > 0.0);
      for (const char* side : {"upstream", "downstream"}) {
        for (const char* p : {"P_h", "P_a", "P_w"}) CHECK(finite_complex(mode[side][p]));
      }
    }
  }
}
