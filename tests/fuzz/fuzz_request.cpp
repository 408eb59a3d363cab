// The way into the service for a request body: parse_request_body, validation against every
// request schema, and the typed readers that stop short of computing. A rejection must be a
// well-formed RequestError; any other exception, crash or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "coefficients_request.h"
#include "fit_request.h"
#include "fuzz_checks.h"
#include "job_request.h"
#include "json_reader.h"
#include "schema_validator.h"

namespace {

using namespace indicial::service;

constexpr const char* kRequestSchemas[] = {"CoefficientsRequest", "FitRequest", "JobRequest",
                                           "StabilityRequest", "ForcesRequest"};

// A reader either accepts the request or rejects it with a problem.
template <typename Reader>
void accept_or_reject(Reader read) {
  try {
    read();
  } catch (const RequestError& error) {
    fuzz::check_problem(error);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json request;
  try {
    request = parse_request_body(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const RequestError& error) {
    fuzz::check_problem(error);
    return 0;
  }
  const SchemaValidator& validator = SchemaValidator::published();
  for (const char* schema : kRequestSchemas) {
    for (const FieldError& error : validator.validate(schema, request)) {
      fuzz::check(fuzz::is_json_pointer(error.pointer),
                  std::string(schema) + ": not a JSON pointer: '" + error.pointer + "'");
      fuzz::check(!error.message.empty(), std::string(schema) + ": error without a message");
    }
  }
  const Limits limits;
  accept_or_reject([&] { read_coefficients_request(request, limits); });
  accept_or_reject([&] { read_fit_request(request, limits); });
  accept_or_reject([&] { check_job_limits(request, limits); });
  return 0;
}
