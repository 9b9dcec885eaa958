#!/usr/bin/env bash
# The main job from a fresh clone: install missing Debian packages, build,
# and run the default experiment suite into report/out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release
./build/release/experiments/stepwise report --out report/out "$@"
# The lab, built with the rest where Emscripten is installed: one page, no server
if [[ -f build/release/lab/lab.html ]]; then
  mkdir -p report/out/lab
  cp build/release/lab/lab.html report/out/lab/lab.html.tmp
  mv -f report/out/lab/lab.html.tmp report/out/lab/lab.html
  echo "lab: file://$PWD/report/out/lab/lab.html (open it in a browser; it needs no server)"
fi
if [[ -d build/release/python/stepwise ]]; then
  echo "python: PYTHONPATH=$PWD/build/release/python /usr/bin/python3 -c 'import stepwise'" \
       "(notebooks in examples/notebooks/)"
fi
