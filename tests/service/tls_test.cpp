// HTTPS: a self-signed certificate made with the openssl command, a round trip through the
// application over TLS, and what happens to clients and files that do not fit.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

#include "app_fixture.h"

using namespace indicial::service;
using namespace indicial::service::testing;

namespace {

// A key and a self-signed certificate for 127.0.0.1 and localhost in `folder`.
struct SelfSignedCertificate {
  explicit SelfSignedCertificate(const std::filesystem::path& folder)
      : certificate((folder / "cert.pem").string()), key((folder / "key.pem").string()) {
    const std::string command =
        "openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj /CN=localhost "
        "-addext subjectAltName=IP:127.0.0.1,DNS:localhost -keyout " +
        key + " -out " + certificate + " > /dev/null 2>&1";
    REQUIRE(std::system(command.c_str()) == 0);
  }
  std::string certificate;
  std::string key;
};

struct TlsApp {
  TemporaryFolder keys;
  SelfSignedCertificate files{keys.path()};
  RunningApp running{[this](AppOptions& options) {
    options.server.tls_certificate_file = files.certificate;
    options.server.tls_key_file = files.key;
  }};

  // A client of https://127.0.0.1:PORT that trusts the test's certificate only.
  httplib::Client client() const {
    httplib::Client client("https://127.0.0.1:" + std::to_string(running.port));
    client.set_ca_cert_path(files.certificate.c_str());
    client.enable_server_certificate_verification(true);
    client.set_connection_timeout(5);
    client.set_read_timeout(10);
    return client;
  }
};

}  // namespace

TEST_CASE("the service answers over TLS with its certificate", "[tls]") {
  TlsApp test;
  httplib::Client client = test.client();
  const auto health = client.Get("/v1/health");
  REQUIRE(health);
  CHECK(health->status == 200);
  CHECK(Json::parse(health->body).at("status") == "ok");
  // A request with a body on the same kept-alive connection, and a job submitted and read back.
  const auto coefficients =
      client.Post("/v1/coefficients", coefficients_request().dump(), "application/json");
  REQUIRE(coefficients);
  CHECK(coefficients->status == 200);
  CHECK(Json::parse(coefficients->body).at("rows").size() == 3 * 4);
  const auto submitted = client.Post("/v1/jobs", job_request().dump(), "application/json");
  REQUIRE(submitted);
  REQUIRE(submitted->status == 202);
  const std::string location = submitted->get_header_value("Location");
  const auto job = client.Get(location.c_str());
  REQUIRE(job);
  CHECK(job->status == 200);
  CHECK(http_get_status("https://127.0.0.1:" + std::to_string(test.running.port) + "/v1/health",
                        std::chrono::seconds(10)) == 200);
}

TEST_CASE("a plain HTTP client gets no answer from the TLS port, and the port keeps serving",
          "[tls]") {
  TlsApp test;
  CHECK_FALSE(
      http_get_status("http://127.0.0.1:" + std::to_string(test.running.port) + "/v1/health",
                      std::chrono::seconds(10)));
  httplib::Client client = test.client();
  const auto health = client.Get("/v1/health");
  REQUIRE(health);
  CHECK(health->status == 200);
}

TEST_CASE("a client that does not trust the certificate is refused by its own check", "[tls]") {
  TlsApp test;
  httplib::SSLClient client("127.0.0.1", test.running.port);
  client.enable_server_certificate_verification(true);  // the system's CAs only
  client.set_connection_timeout(5);
  CHECK_FALSE(client.Get("/v1/health"));
}

TEST_CASE("unusable TLS files are an error naming the file", "[tls]") {
  TemporaryFolder keys;
  const SelfSignedCertificate files(keys.path());
  std::filesystem::create_directories(keys.path() / "other");
  const SelfSignedCertificate other(keys.path() / "other");
  ServerOptions options;
  options.tls_certificate_file = files.certificate;
  CHECK_FALSE(options.is_valid(nullptr));  // a certificate without its key
  options.tls_key_file = (keys.path() / "missing.pem").string();
  CHECK_THROWS_WITH(HttpServer(options), Catch::Contains("missing.pem"));
  options.tls_key_file = files.certificate;  // not a key
  CHECK_THROWS_WITH(HttpServer(options), Catch::Contains("cert.pem"));
  options.tls_key_file = other.key;  // the key of another certificate
  CHECK_THROWS_WITH(HttpServer(options), Catch::Contains(other.key));
  options.tls_key_file = files.key;
  CHECK_NOTHROW(HttpServer(options));
}
