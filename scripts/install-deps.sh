#!/usr/bin/env bash
# Installs exactly the Debian 12 packages Petrel needs that are not installed yet,
# then the Node packages of tests/js (npm ci, from its package-lock.json) when
# they are missing. Idempotent: when everything is present it does nothing (no
# apt-get update, no npm either).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)

packages=(
  build-essential cmake ninja-build git pkg-config clang-format
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libopencv-dev libmujoco-dev libqhull-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libgtest-dev libgmock-dev libbenchmark-dev
  libtinyxml2-dev libcli11-dev libspdlog-dev libyaml-cpp-dev nlohmann-json3-dev
  graphviz iproute2 nftables python3 python3-jsonschema gnuplot-nox
  liblz4-dev libzstd-dev libboost-dev chromium
  libssl-dev openssl
)
# tests/js needs node and npm; from Debian only when the commands are missing
# (a node of another origin, e.g. NodeSource, serves as well).
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

# The Node packages of tests/js (@mcap/core, Foxglove's omgidl decoder,
# puppeteer-core: never a browser download; the pages' tests use Debian's
# chromium). npm ci again whenever the lock file is newer than what it installed.
install_js() {
  local installed="$repo/tests/js/node_modules/.package-lock.json"
  if [ -f "$installed" ] && [ ! "$repo/tests/js/package-lock.json" -nt "$installed" ]; then
    echo "install-deps: tests/js/node_modules present"
    return 0
  fi
  echo "install-deps: npm ci in tests/js"
  (cd "$repo/tests/js" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund)
}

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  install_js
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}" >&2
  echo "install-deps: run as root (or install them with sudo apt-get install)" >&2
  exit 1
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${missing[@]}"
install_js
