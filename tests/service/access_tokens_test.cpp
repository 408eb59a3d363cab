// The tokens file: its lines, its errors, and the lookup of a token by its SHA-256.
#include "access_tokens.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <string>

#include "run_binary.h"

using namespace indicial::service;
using indicial::testing::run_indicial;

namespace {

// FIPS 180-2 appendix B.1: SHA-256("abc"); and SHA-256 of the empty string.
const std::string kAbcDigest = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
const std::string kEmptyDigest = "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855";

// The line number a malformed text is rejected for.
std::size_t rejected_line(const std::string& text) {
  try {
    TokenTable::parse(text);
  } catch (const TokensFileError& error) {
    CHECK(std::string(error.what()).rfind("line " + std::to_string(error.line()) + ": ", 0) == 0);
    return error.line();
  }
  return 0;
}

}  // namespace

TEST_CASE("a tokens file names each token by its SHA-256, a name and a role", "[tokens]") {
  const TokenTable table = TokenTable::parse(
      "# design team\n"
      "\n" +
      kAbcDigest + " alice submit\n   \t\n  # a comment after blanks\n" +
      "E3B0C44298FC1C149AFBF4C8996FB92427AE41E4649B934CA495991B7852B855\tops  admin\r\n");
  CHECK(table.size() == 2);
  const auto alice = table.identify("abc");
  REQUIRE(alice);
  CHECK(alice->name == "alice");
  CHECK(alice->role == Role::kSubmit);
  const auto ops = table.identify("");  // upper-case hex is read as the same digest
  REQUIRE(ops);
  CHECK(ops->name == "ops");
  CHECK(ops->role == Role::kAdmin);
  CHECK_FALSE(table.identify("abd"));
  CHECK_FALSE(table.identify(kAbcDigest));  // the hash itself is not the token
}

TEST_CASE("roles rank read below submit below admin", "[tokens]") {
  CHECK(Role::kRead < Role::kSubmit);
  CHECK(Role::kSubmit < Role::kAdmin);
  CHECK(to_string(Role::kRead) == "read");
  CHECK(to_string(Role::kSubmit) == "submit");
  CHECK(to_string(Role::kAdmin) == "admin");
}

TEST_CASE("a malformed tokens file is rejected naming its line", "[tokens]") {
  const std::string good = kAbcDigest + " alice read\n";
  CHECK(rejected_line("# header\n" + good + kEmptyDigest + " bob\n") == 3);    // 2 fields
  CHECK(rejected_line(good + kEmptyDigest + " bob read extra\n") == 2);        // 4 fields
  CHECK(rejected_line("\n\n" + kEmptyDigest.substr(1) + " bob read\n") == 3);  // 63 digits
  CHECK(rejected_line(std::string(63, 'a') + "g bob read\n") == 1);            // not hex
  CHECK(rejected_line(good + kEmptyDigest + " bob root\n") == 2);              // role
  CHECK(rejected_line(good + kEmptyDigest + " bo/b read\n") == 2);             // name
  CHECK(rejected_line(good + kEmptyDigest + " " + std::string(65, 'n') + " read\n") == 2);
  CHECK(rejected_line(good + kAbcDigest + " bob read\n") == 2);       // hash twice
  CHECK(rejected_line(good + kEmptyDigest + " alice admin\n") == 2);  // name twice
  CHECK(rejected_line("# only comments\n\n") == 2);                   // no token
  CHECK_THROWS_AS(TokenTable::parse(""), TokensFileError);
}

TEST_CASE("a tokens file that cannot be read is an error naming it", "[tokens]") {
  CHECK_THROWS_WITH(TokenTable::read_file("/nonexistent/tokens.txt"),
                    Catch::Contains("/nonexistent/tokens.txt"));
}

TEST_CASE("serve refuses a malformed tokens file with exit code 2 naming the line",
          "[tokens][cli]") {
  const std::string path = "/tmp/indicial_tokens_test_" + std::to_string(::getpid());
  {
    std::ofstream file(path);
    file << "# team\n" << kAbcDigest << " alice submit\n" << kEmptyDigest << " bob superuser\n";
  }
  const auto serve = run_indicial("serve --port 0 --db /nonexistent/never.db --tokens " + path, "");
  std::remove(path.c_str());
  CHECK(serve.exit_code == 2);
  CHECK(serve.err.find(path + ": line 3: the role must be read, submit or admin") !=
        std::string::npos);
  const auto missing =
      run_indicial("serve --port 0 --db /nonexistent/never.db --tokens " + path, "");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("cannot read the tokens file " + path) != std::string::npos);
}

TEST_CASE("serve refuses options of access it cannot honour with exit code 2", "[tokens][cli]") {
  for (const char* options : {"--metrics-auth", "--cors-origin https://tools.example.com/",
                              "--tls-cert /tmp/cert.pem", "--queued-jobs-per-token 0"}) {
    INFO(options);
    const auto serve =
        run_indicial(std::string("serve --port 0 --db /nonexistent/never.db ") + options, "");
    CHECK(serve.exit_code == 2);
    CHECK_FALSE(serve.err.empty());
  }
}
