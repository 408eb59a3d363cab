// Fair use of a bounded resource among callers: at most `limit` units held by one caller at
// once (e.g. synchronous computations running or waiting), so that one client cannot take all
// of them and starve the others.
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace indicial::service {

class CallerShares {
 public:
  // Throws std::invalid_argument unless limit >= 1.
  explicit CallerShares(std::size_t limit);

  // One unit held by a caller; given back when destroyed.
  class Share {
   public:
    Share(CallerShares& shares, std::string caller)
        : shares_(&shares), caller_(std::move(caller)) {}
    Share(Share&& other) noexcept : shares_(other.shares_), caller_(std::move(other.caller_)) {
      other.shares_ = nullptr;
    }
    Share(const Share&) = delete;
    Share& operator=(const Share&) = delete;
    Share& operator=(Share&&) = delete;
    ~Share();

   private:
    CallerShares* shares_;
    std::string caller_;
  };

  // A unit for `caller`, or nullopt when it holds `limit` already.
  std::optional<Share> take(const std::string& caller);

  std::size_t limit() const { return limit_; }
  std::size_t held(const std::string& caller) const;

 private:
  void give_back(const std::string& caller);

  const std::size_t limit_;
  mutable std::mutex mutex_;
  std::map<std::string, std::size_t> held_;  // callers holding at least one unit
};

}  // namespace indicial::service
