#!/usr/bin/env bash
# Installs every Debian package pamtk needs and prepares the ParaView build prefix.
# Safe to run twice. Never removes python3-vtk9 or libvtk9-dev: python3-paraview (which
# conflicts with them) is only unpacked into .deps/, never installed (see ARCHITECTURE.md).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
deps="$here/.deps"

packages=(
  build-essential cmake ninja-build pkg-config git
  libvtk9-dev python3-vtk9 vtk9
  libinsighttoolkit5-dev libcgal-dev libeigen3-dev libtbb-dev libyaml-cpp-dev libhypre-dev libmetis-dev libsuitesparse-dev liblbfgspp-dev
  paraview paraview-dev
  python3-numpy python3-matplotlib python3-pytest python3-skimage python3-scipy
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth clang-format
  openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd=sudo
  $sudo_cmd apt-get update -q
  # paraview recommends python3-paraview, which would replace python3-vtk9: refuse it ("-").
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q "${missing[@]}" python3-paraview-
fi

# The VTK 9.1 install must survive: check it explicitly.
for p in python3-vtk9 libvtk9-dev; do
  dpkg-query -W -f='${Status}' "$p" | grep -q "install ok installed" ||
    { echo "setup: $p is not installed; pamtk needs it" >&2; exit 1; }
done

"$here/scripts/paraview-prefix.sh" "$deps"
echo "setup: done"
