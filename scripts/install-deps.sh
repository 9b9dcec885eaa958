#!/usr/bin/env bash
# Install the Debian 12 packages stepwise needs, asking dpkg first so a
# machine that has them all never calls apt-get.  Idempotent.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libsundials-dev libgsl-dev libeigen3-dev
  catch2 libtomlplusplus-dev libcli11-dev libbenchmark-dev libspectra-dev nlohmann-json3-dev libgmp-dev libmuparser-dev
  python3-matplotlib
  pybind11-dev python3-dev python3-numpy                 # the Python module (experiments/python)
  python3-pytest python3-nbclient python3-nbformat python3-ipykernel   # its tests and notebooks
  chromium                      # the browser tests of the player, the report page and the lab
  emscripten                    # the lab: our C++ compiled to WebAssembly (experiments/lab)
  clang-14 libclang-rt-14-dev   # the fuzzers of the file readers (scripts/run-fuzz.sh)
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
