#include "indicial/cascade.h"

#include <catch2/catch.hpp>

using indicial::kPi;

TEST_CASE("a rotor of B blades has the phase angles 2 pi l / B") {
  const auto ibpas = indicial::rotor_ibpas(4);
  REQUIRE(ibpas.size() == 4);
  CHECK(ibpas[0] == 0.0);
  CHECK(ibpas[2] == Approx(kPi));
  CHECK(indicial::wrap_ibpa(-kPi / 2) == Approx(1.5 * kPi));
  CHECK(indicial::wrap_ibpa(2 * kPi) == 0.0);
}
