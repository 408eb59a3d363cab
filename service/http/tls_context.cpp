#include "tls_context.h"

#include <fcntl.h>
#include <openssl/err.h>
#include <poll.h>
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>

namespace indicial::service {
namespace {

// The first message of OpenSSL's error queue (and clears it).
std::string openssl_error() {
  char text[256] = "unknown error";
  const unsigned long code = ERR_get_error();
  if (code != 0) ERR_error_string_n(code, text, sizeof text);
  ERR_clear_error();
  return text;
}

}  // namespace

TlsSession::~TlsSession() {
  SSL_shutdown(ssl_);  // one non-blocking attempt: the connection closes either way
  SSL_free(ssl_);
}

TlsSession::Wait TlsSession::wait_after(int result) const {
  switch (SSL_get_error(ssl_, result)) {
    case SSL_ERROR_WANT_READ:
      return Wait::kReadable;
    case SSL_ERROR_WANT_WRITE:
      return Wait::kWritable;
    default:
      ERR_clear_error();
      return Wait::kFailed;
  }
}

std::size_t TlsSession::read(char* data, std::size_t size, Wait& wait) {
  std::size_t done = 0;
  const int result = SSL_read_ex(ssl_, data, size, &done);
  wait = result == 1 ? Wait::kNone : wait_after(result);
  return result == 1 ? done : 0;
}

std::size_t TlsSession::write(const char* data, std::size_t size, Wait& wait) {
  std::size_t done = 0;
  const int result = SSL_write_ex(ssl_, data, size, &done);
  wait = result == 1 ? Wait::kNone : wait_after(result);
  return result == 1 ? done : 0;
}

TlsContext::TlsContext(const std::string& certificate_file, const std::string& key_file)
    : context_(SSL_CTX_new(TLS_server_method())) {
  if (context_ == nullptr) throw std::runtime_error("TLS: " + openssl_error());
  const auto fail = [&](const std::string& message) {
    SSL_CTX_free(context_);
    throw std::runtime_error(message + ": " + openssl_error());
  };
  SSL_CTX_set_min_proto_version(context_, TLS1_2_VERSION);
  SSL_CTX_set_mode(context_, SSL_MODE_ENABLE_PARTIAL_WRITE);  // writes report what they sent
  // OpenSSL writes with write(2): a write to a connection the client has closed must fail
  // (EPIPE) rather than end the process.
  ::signal(SIGPIPE, SIG_IGN);
  if (SSL_CTX_use_certificate_chain_file(context_, certificate_file.c_str()) != 1) {
    fail("TLS certificate " + certificate_file + " cannot be used");
  }
  if (SSL_CTX_use_PrivateKey_file(context_, key_file.c_str(), SSL_FILETYPE_PEM) != 1) {
    fail("TLS key " + key_file + " cannot be used");
  }
  if (SSL_CTX_check_private_key(context_) != 1) {
    fail("TLS key " + key_file + " does not match the certificate " + certificate_file);
  }
}

TlsContext::~TlsContext() { SSL_CTX_free(context_); }

std::unique_ptr<TlsSession> TlsContext::accept(
    int sock, std::chrono::steady_clock::time_point deadline) const {
  ::fcntl(sock, F_SETFL, ::fcntl(sock, F_GETFL) | O_NONBLOCK);
  SSL* ssl = SSL_new(context_);
  if (ssl == nullptr || SSL_set_fd(ssl, sock) != 1) {
    SSL_free(ssl);
    ERR_clear_error();
    return nullptr;
  }
  auto session = std::make_unique<TlsSession>(ssl);
  while (true) {
    const int result = SSL_accept(ssl);
    if (result == 1) return session;
    const int error = SSL_get_error(ssl, result);
    if (error != SSL_ERROR_WANT_READ && error != SSL_ERROR_WANT_WRITE) {
      ERR_clear_error();
      return nullptr;
    }
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd entry{sock, static_cast<short>(error == SSL_ERROR_WANT_READ ? POLLIN : POLLOUT), 0};
    int ready = 0;
    do {
      ready = ::poll(&entry, 1, static_cast<int>(std::max<std::int64_t>(left.count(), 0)));
    } while (ready < 0 && errno == EINTR);
    if (ready <= 0) return nullptr;
  }
}

}  // namespace indicial::service
