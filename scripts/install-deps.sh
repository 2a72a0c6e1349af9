#!/usr/bin/env bash
# Installs the Debian packages that cottl needs to build, test and run.
# Idempotent and quick when everything is present: apt-get runs only for what is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev
  nlohmann-json3-dev libcurl4-openssl-dev libsqlite3-dev libcpp-httplib-dev
  libcli11-dev libfmt-dev libtomlplusplus-dev libexpected-dev
  librapidcheck-dev googletest libgtest-dev libgmock-dev libbenchmark-dev
  spin lbt graphviz wordnet-base
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "cottl: missing packages: ${missing[*]}" >&2
  echo "cottl: run as root (or: sudo apt-get install ${missing[*]})" >&2
  exit 2
fi

echo "cottl: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
