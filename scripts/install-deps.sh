#!/usr/bin/env bash
# Installs the Debian 12 packages the package, its tests, examples, benchmark and manual need.
# Run as root (or through sudo). Safe to run again: apt-get skips what is installed.
set -euo pipefail
pkgs=(build-essential cmake libcgal-dev libeigen3-dev libboost-graph-dev libboost-test-dev
      libgmp-dev libmpfr-dev libsuitesparse-dev libopenblas-dev libpng-dev libboost-dev doxygen)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
