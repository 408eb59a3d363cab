#include "access_log.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

namespace indicial::service {

std::string rfc3339_utc(std::chrono::system_clock::time_point time) {
  using std::chrono::duration_cast;
  using std::chrono::milliseconds;
  const auto since_epoch = duration_cast<milliseconds>(time.time_since_epoch()).count();
  const std::time_t seconds = static_cast<std::time_t>(since_epoch / 1000);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char buffer[40];
  const std::size_t length = std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%S", &utc);
  char millis[8];
  std::snprintf(millis, sizeof millis, ".%03dZ", static_cast<int>(since_epoch % 1000));
  return std::string(buffer, length) + millis;
}

AccessLog::AccessLog(std::ostream* out) : out_(out) {}

std::string AccessLog::format(const AccessRecord& record) {
  const nlohmann::json line = {{"time", rfc3339_utc(record.time)},
                               {"request_id", record.request_id},
                               {"method", record.method},
                               {"path", record.path},
                               {"route", record.route},
                               {"status", record.status},
                               {"duration_ms", std::round(record.duration_ms * 1000.0) / 1000.0},
                               {"bytes", record.bytes}};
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
