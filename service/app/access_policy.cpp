#include "access_policy.h"

#include <string>
#include <string_view>

#include "problem.h"

namespace indicial::service {
namespace {

constexpr std::string_view kChallenge = "Bearer realm=\"indicial\"";

// The token of an `Authorization: Bearer <token>` header (the scheme is case-insensitive).
std::optional<std::string> bearer_token(const HttpRequest& request) {
  const std::optional<std::string> header = request.header("Authorization");
  constexpr std::string_view kScheme = "bearer ";
  if (!header || header->size() <= kScheme.size() ||
      !equals_ignoring_case(std::string_view(*header).substr(0, kScheme.size()), kScheme)) {
    return std::nullopt;
  }
  const std::size_t begin = header->find_first_not_of(" \t", kScheme.size());
  if (begin == std::string::npos) return std::nullopt;
  std::string token = header->substr(begin);
  token.erase(token.find_last_not_of(" \t") + 1);
  return token;
}

HttpResponse unauthenticated(const std::string& detail) {
  HttpResponse response = problem_response(401, detail);
  response.headers.emplace("WWW-Authenticate", std::string(kChallenge));
  return response;
}

}  // namespace

AccessPolicy::AccessPolicy(TokenTable tokens, bool metrics_need_admin)
    : tokens_(std::move(tokens)), metrics_need_admin_(metrics_need_admin) {}

std::optional<Role> AccessPolicy::needed_role(const HttpRequest& request) const {
  if (request.route == "/v1/health") return std::nullopt;
  if (request.route == "/metrics") {
    return metrics_need_admin_ ? std::optional<Role>(Role::kAdmin) : std::nullopt;
  }
  if (request.method == "GET" || request.method == "HEAD") return Role::kRead;
  return Role::kSubmit;
}

std::optional<HttpResponse> AccessPolicy::admit(HttpRequest& request) const {
  const std::optional<std::string> token = bearer_token(request);
  const std::optional<TokenHolder> holder =
      token ? tokens_.identify(*token) : std::optional<TokenHolder>();
  if (holder) request.caller = Caller{holder->name, holder->role == Role::kAdmin};
  const std::optional<Role> needed = needed_role(request);
  if (!needed) return std::nullopt;
  if (!token) {
    return unauthenticated("This resource needs an API token: send Authorization: Bearer <token>.");
  }
  if (!holder) return unauthenticated("The API token is not known to this service.");
  if (holder->role < *needed) {
    return problem_response(403, "The token " + holder->name + " has the role " +
                                     std::string(to_string(holder->role)) + "; " + request.method +
                                     " " + request.path + " needs " +
                                     std::string(to_string(*needed)) + ".");
  }
  return std::nullopt;
}

}  // namespace indicial::service
