# indicial: the HTTP service in a container image (docs/deployment.md).
#
#   docker build -t indicial .                  (podman: podman build --format docker -t indicial .)
#   docker run -d -p 8080:8080 -v indicial-data:/var/lib/indicial indicial
#
# Two stages: the first compiles the binary with Debian's toolchain and -dev packages, the
# second holds only the binary, the schemas and the shared libraries it links.

FROM debian:bookworm AS build

ARG BUILD_JOBS=2

RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      g++ cmake make pkg-config \
      libeigen3-dev nlohmann-json3-dev libcpp-httplib-dev libsqlite3-dev libssl-dev \
      libvalijson-dev \
 && rm -rf /var/lib/apt/lists/*

WORKDIR /src
COPY CMakeLists.txt ./
COPY engine engine
COPY service service
COPY schemas schemas

# Only the service binary: no tests, no benchmarks.
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DINDICIAL_BUILD_TESTS=OFF \
      -DINDICIAL_BUILD_BENCHMARKS=OFF \
 && cmake --build build -j"${BUILD_JOBS}" --target indicial \
 && strip build/service/indicial


FROM debian:bookworm-slim

# The shared libraries the binary links (cpp-httplib brings OpenSSL, zlib and brotli).
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libcpp-httplib0.11 libsqlite3-0 libstdc++6 \
 && rm -rf /var/lib/apt/lists/*

RUN groupadd --system --gid 10001 indicial \
 && useradd --system --uid 10001 --gid indicial --no-create-home \
      --home-dir /var/lib/indicial --shell /usr/sbin/nologin indicial \
 && install -d -o indicial -g indicial -m 0750 /var/lib/indicial

COPY --from=build /src/build/service/indicial /usr/local/bin/indicial
COPY --from=build /src/schemas /usr/share/indicial/schemas

ENV INDICIAL_SCHEMA_DIR=/usr/share/indicial/schemas

USER 10001:10001
WORKDIR /var/lib/indicial
VOLUME /var/lib/indicial
EXPOSE 8080

STOPSIGNAL SIGTERM
HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 \
  CMD ["/usr/local/bin/indicial", "healthcheck"]

ENTRYPOINT ["/usr/local/bin/indicial"]
CMD ["serve", "--host", "0.0.0.0", "--port", "8080", "--db", "/var/lib/indicial/indicial.db"]

# Last, so that a new revision reuses every layer above.
ARG VERSION=0.1.0
ARG REVISION=unknown
LABEL org.opencontainers.image.title="indicial" \
      org.opencontainers.image.description="Cascade aerodynamics of blade rows over HTTP" \
      org.opencontainers.image.version="${VERSION}" \
      org.opencontainers.image.revision="${REVISION}" \
      org.opencontainers.image.base.name="docker.io/library/debian:bookworm-slim"
