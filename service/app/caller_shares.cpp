#include "caller_shares.h"

#include <stdexcept>

namespace indicial::service {

CallerShares::CallerShares(std::size_t limit) : limit_(limit) {
  if (limit < 1) throw std::invalid_argument("a caller's share must be at least 1");
}

CallerShares::Share::~Share() {
  if (shares_ != nullptr) shares_->give_back(caller_);
}

std::optional<CallerShares::Share> CallerShares::take(const std::string& caller) {
  std::lock_guard lock(mutex_);
  std::size_t& held = held_[caller];
  if (held >= limit_) return std::nullopt;
  ++held;
  return Share(*this, caller);
}

std::size_t CallerShares::held(const std::string& caller) const {
  std::lock_guard lock(mutex_);
  const auto it = held_.find(caller);
  return it == held_.end() ? 0 : it->second;
}

void CallerShares::give_back(const std::string& caller) {
  std::lock_guard lock(mutex_);
  const auto it = held_.find(caller);
  if (--it->second == 0) held_.erase(it);
}

}  // namespace indicial::service
