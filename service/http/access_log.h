// The structured access log: one JSON object per answered request, one line each.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <ostream>
#include <string>

#include "utc_time.h"

namespace indicial::service {

struct AccessRecord {
  std::chrono::system_clock::time_point time;  // when the request arrived
  std::string request_id;
  std::string method;
  std::string path;
  std::string route;  // the matched route pattern, or "unmatched"
  int status = 0;
  double duration_ms = 0.0;  // from the request head being read to the response being written
  std::uint64_t bytes = 0;   // response body size
  std::string caller;        // the name of the caller's token, "" when none (never the token)
};

class AccessLog {
 public:
  // Writes to `out`, which must outlive the log; nullptr discards every record.
  explicit AccessLog(std::ostream* out);

  // {"time":"2024-05-01T12:00:00.123Z","request_id":..,"method":..,"path":..,"route":..,
  //  "status":..,"duration_ms":..,"bytes":..}, and "caller":.. when the record names one
  static std::string format(const AccessRecord& record);

  // Appends one line; safe to call from several threads.
  void write(const AccessRecord& record);

 private:
  std::ostream* out_;
  std::mutex mutex_;
};

}  // namespace indicial::service
