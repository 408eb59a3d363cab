#include "access_log.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

namespace indicial::service {

AccessLog::AccessLog(std::ostream* out) : out_(out) {}

std::string AccessLog::format(const AccessRecord& record) {
  nlohmann::json line = {{"time", rfc3339_utc(record.time)},
                         {"request_id", record.request_id},
                         {"method", record.method},
                         {"path", record.path},
                         {"route", record.route},
                         {"status", record.status},
                         {"duration_ms", std::round(record.duration_ms * 1000.0) / 1000.0},
                         {"bytes", record.bytes}};
  if (!record.caller.empty()) line["caller"] = record.caller;
  return line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void AccessLog::write(const AccessRecord& record) {
  if (out_ == nullptr) return;
  const std::string line = format(record) + "\n";
  std::lock_guard lock(mutex_);
  out_->write(line.data(), static_cast<std::streamsize>(line.size()));
  out_->flush();
}

}  // namespace indicial::service
