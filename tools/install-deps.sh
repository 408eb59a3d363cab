#!/usr/bin/env bash
# Installs the Debian packages indicial builds and runs with (skips what is present).
# Usage: tools/install-deps.sh [PACKAGE...]   (given packages replace the default list)
set -euo pipefail
packages=(g++ cmake make pkg-config libeigen3-dev nlohmann-json3-dev libcpp-httplib-dev
          libsqlite3-dev libssl-dev catch2 libvalijson-dev libexpat1-dev python3 clang-format
          librsvg2-bin chromium)
packages+=(python3-pip python3-numpy)  # the Python client's install and its NumPy check
packages+=(openssl)  # the TLS test makes its self-signed certificate with the openssl command
[ $# -gt 0 ] && packages=("$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
