#!/usr/bin/env bash
# Installs the Debian 12 packages Minnaert needs to build, test and run.
# Idempotent: when everything is installed it only checks and returns.
# Used by the README's two commands and by .ci/run.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libtbb-dev libeigen3-dev libhwy-dev doctest-dev nlohmann-json3-dev libcli11-dev
  libsdl2-dev libopenal-dev libsndfile1-dev libebur128-dev
  libepoxy-dev libegl-dev libgl-dev libgl1-mesa-dri libstb-dev libpng-dev libimgui-dev
  python3 python3-matplotlib
)
# Extra packages named by the caller: MN_EXTRA_PACKAGES="xvfb ffmpeg" .ci/setup-debian.sh
read -r -a EXTRA <<< "${MN_EXTRA_PACKAGES:-}"
PACKAGES+=("${EXTRA[@]}")

missing=()
for p in "${PACKAGES[@]}"; do
  [ -n "$p" ] || continue
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages are installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
