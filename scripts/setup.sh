#!/usr/bin/env bash
# Shared by run.sh and test.sh: install what is missing (Debian 12), configure and build.
# Idempotent: installs nothing and rebuilds nothing when all is in place.
set -euo pipefail

packages=(g++ cmake ninja-build ccache qt6-base-dev libqt6sql6-sqlite libqt6sql6-psql
  libeigen3-dev libceres-dev libqcustomplot-dev libbenchmark-dev libfmt-dev libssl-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-translations-l10n libqt6svg6
  xvfb xauth fonts-dejavu-core poppler-utils postgresql locales ${HYBRIDCAL_EXTRA_PACKAGES:-})

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHYBRIDCAL_WERROR=$werror >/dev/null
cmake --build build -j "$(nproc)"
