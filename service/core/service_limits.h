// Service limits: what one request may ask for. Reported by GET /v1/limits.
#pragma once

#include <cstdint>

namespace indicial::service {

struct Limits {
  int max_blades = 256;     // blades (or listed IBPAs) per request
  int max_steps = 1000000;  // time steps per march
  // Numbers in one result document, estimated before running: (steps / every + 2) x
  // (1 + 4 blades) for a march. About 21 bytes of JSON each: 2e6 make a 42 MB result.
  std::int64_t max_output_values = 2000000;
  std::int64_t max_body_bytes = 8 * 1024 * 1024;  // request body size
  int max_queued_jobs = 64;                       // jobs waiting for a worker
  int max_frequencies = 4001;                     // reduced frequencies per coefficient request
  std::int64_t max_coefficient_rows = 100000;     // IBPAs x frequencies per synchronous request
  // The same at mach > 0, where a row costs about 10 ms instead of 50 us (acoustic mode sums).
  std::int64_t max_compressible_coefficient_rows = 1000;

  // The defaults overridden by INDICIAL_MAX_BLADES, INDICIAL_MAX_STEPS,
  // INDICIAL_MAX_OUTPUT_VALUES, INDICIAL_MAX_BODY_BYTES, INDICIAL_MAX_QUEUED_JOBS,
  // INDICIAL_MAX_FREQUENCIES where set. Throws std::invalid_argument naming the variable and
  // its range for anything but a whole number from 1 to the largest value of the limit's type.
  static Limits from_environment();
};

}  // namespace indicial::service
