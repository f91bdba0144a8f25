#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs every Debian package SnapID's build and tests need (Debian 12, root).
# Idempotent: packages already present are left alone; apt is only updated when
# something is missing.
set -euo pipefail

packages=(
  cmake ninja-build g++ ccache pkg-config git python3
  libeigen3-dev libsvm-dev libsvm-tools nlohmann-json3-dev
  qt6-base-dev qt6-tools-dev qt6-l10n-tools qt6-translations-l10n fonts-dejavu-core fonts-ipafont-gothic
  qt6-serialport-dev qt6-serialbus-dev libqt6opengl6-dev qt6-svg-dev
  liburdfdom-dev libassimp-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libbenchmark-dev
  xvfb xauth libgl1-mesa-dri socat
  dpkg-dev desktop-file-utils appstream groff-base lintian locales
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run as root (or with sudo)" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
