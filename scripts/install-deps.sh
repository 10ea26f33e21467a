#!/usr/bin/env bash
# Installs the Debian 12 packages hexdual needs to build and test, if any is missing (run as root or with sudo).
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev liblbfgspp-dev libfmt-dev nlohmann-json3-dev libcli11-dev libtsl-ordered-map-dev libnetcdf-dev pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-dev pybind11-dev python3-pytest python3-numpy python3-meshio python3-netcdf4 python3-vtk9
  clang libclang-rt-14-dev
  gmsh librsvg2-bin
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "hexdual: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
