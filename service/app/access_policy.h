// Who may call which route when the service takes API tokens (access_tokens.h): the gate of the
// HTTP server (HttpServer::set_gate).
//
// A request names its token as `Authorization: Bearer <token>` (RFC 6750). GET and HEAD need
// the read role, every other method submit; /v1/health is open, /metrics is open or, when
// restricted, needs admin. A missing or unknown token is answered 401 with WWW-Authenticate, a
// role below the route's 403, both as problem+json.
#pragma once

#include <optional>

#include "access_tokens.h"
#include "http_types.h"

namespace indicial::service {

class AccessPolicy {
 public:
  AccessPolicy(TokenTable tokens, bool metrics_need_admin);

  // Fills request.caller from the token, or returns the 401/403 answer instead.
  std::optional<HttpResponse> admit(HttpRequest& request) const;

 private:
  // The role `request` needs; nullopt for an open route.
  std::optional<Role> needed_role(const HttpRequest& request) const;

  TokenTable tokens_;
  bool metrics_need_admin_;
};

}  // namespace indicial::service
