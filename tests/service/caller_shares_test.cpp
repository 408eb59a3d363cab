// Fair shares: at most `limit` units per caller, given back as shares end.
#include "caller_shares.h"

#include <catch2/catch.hpp>
#include <vector>

using namespace indicial::service;

TEST_CASE("a caller holds at most its share, others are not affected", "[fair]") {
  CallerShares shares(2);
  std::vector<CallerShares::Share> alice;
  alice.push_back(*shares.take("alice"));
  alice.push_back(*shares.take("alice"));
  CHECK_FALSE(shares.take("alice"));
  CHECK(shares.held("alice") == 2);
  {
    const auto bob = shares.take("bob");
    CHECK(bob);
    CHECK(shares.held("bob") == 1);
  }
  CHECK(shares.held("bob") == 0);
  alice.pop_back();
  CHECK(shares.held("alice") == 1);
  CHECK(shares.take("alice"));
  CHECK_THROWS_AS(CallerShares(0), std::invalid_argument);
}
