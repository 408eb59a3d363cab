// TLS for the HTTP server: the server's certificate and key (OpenSSL), and the session of one
// connection on a non-blocking socket. Only http_connections.cpp and http_server.cpp use it.
#pragma once

#include <openssl/ssl.h>
#include <sys/types.h>

#include <chrono>
#include <memory>
#include <string>

namespace indicial::service {

// One TLS connection, its handshake done. Reads and writes never block: they answer what
// the socket allows now, and say whether they wait for it to become readable or writable.
class TlsSession {
 public:
  enum class Wait { kNone, kReadable, kWritable, kFailed };

  explicit TlsSession(SSL* ssl) : ssl_(ssl) {}
  ~TlsSession();  // sends close_notify when it can, frees the session
  TlsSession(const TlsSession&) = delete;
  TlsSession& operator=(const TlsSession&) = delete;

  // Bytes read (> 0), or 0 with `wait` saying why none were (kFailed: closed or broken).
  std::size_t read(char* data, std::size_t size, Wait& wait);
  // Bytes written (> 0), or 0 with `wait` saying why none were.
  std::size_t write(const char* data, std::size_t size, Wait& wait);
  // True if decrypted bytes are held that the socket no longer shows as readable.
  bool has_pending() const { return SSL_pending(ssl_) > 0; }

 private:
  Wait wait_after(int result) const;

  SSL* ssl_;
};

class TlsContext {
 public:
  // Loads the PEM certificate chain and private key; throws std::runtime_error naming the
  // file that cannot be used, or a key that does not match the certificate.
  TlsContext(const std::string& certificate_file, const std::string& key_file);
  ~TlsContext();
  TlsContext(const TlsContext&) = delete;
  TlsContext& operator=(const TlsContext&) = delete;

  // Makes `sock` non-blocking and runs the server's side of the handshake until `deadline`;
  // nullptr when it fails or the client does not complete it in time.
  std::unique_ptr<TlsSession> accept(int sock,
                                     std::chrono::steady_clock::time_point deadline) const;

 private:
  SSL_CTX* context_;
};

}  // namespace indicial::service
