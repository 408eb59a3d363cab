// Inputs found by fuzzing (tools/fuzz.sh) that once crashed or misbehaved, kept as specifications.
#include <catch2/catch.hpp>
#include <string>

#include "canonical_json.h"
#include "digests.h"
#include "json_reader.h"

namespace indicial::service {
namespace {

std::string nested_arrays(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string nested_objects(int depth) {
  std::string text;
  for (int i = 0; i < depth; ++i) text += "{\"a\":";
  return text + "0" + std::string(depth, '}');
}

void check_refused_as_too_deep(const std::string& body) {
  try {
    parse_request_body(body);
    FAIL("a document nested deeper than 128 levels was accepted");
  } catch (const RequestError& error) {
    CHECK(error.status() == 400);
    REQUIRE(error.errors().size() == 1);
    CHECK(error.errors()[0].pointer.empty());
    CHECK(error.errors()[0].message == "nesting deeper than 128 levels");
  }
}

TEST_CASE("100000 nested arrays are a 400 for the whole body, not a stack overflow", "[fuzz]") {
  check_refused_as_too_deep(nested_arrays(100000));
  check_refused_as_too_deep(std::string(100000, '['));  // unterminated as well
  check_refused_as_too_deep(nested_objects(100000));
}

TEST_CASE("nesting is refused from level 129 on, arrays and objects alike", "[fuzz]") {
  check_refused_as_too_deep(nested_arrays(129));
  check_refused_as_too_deep(nested_objects(129));
  check_refused_as_too_deep("{\"a\":" + nested_arrays(128) + "}");
}

TEST_CASE("128 levels of nesting parse and have a canonical form and key", "[fuzz]") {
  // Nested empty arrays are already canonical: no keys, numbers or whitespace to respell.
  CHECK(canonical_json(parse_request_body(nested_arrays(128))) == nested_arrays(128));
  CHECK(short_id(canonical_json(parse_request_body(nested_objects(128)))).size() == 16);
}

TEST_CASE("brackets inside strings do not count as nesting", "[fuzz]") {
  const std::string brackets(1000, '[');
  const std::string parsed =
      parse_request_body("{\"a\":\"" + brackets + "\"}")["a"].get<std::string>();
  CHECK(parsed == brackets);
}

}  // namespace
}  // namespace indicial::service
