# The HTTP adapter: the only layer that knows cpp-httplib (linked privately), with problems,
# the access log, metrics, CORS and TLS (OpenSSL).
indicial_service_layer(http)
target_link_libraries(indicial_http PUBLIC indicial_core Threads::Threads
                      PRIVATE PkgConfig::HTTPLIB OpenSSL::SSL)
