#!/usr/bin/env bash
# The main job from a fresh clone: install missing Debian packages, build,
# and run the default experiment suite into report/out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release
./build/release/experiments/stepwise report --out report/out "$@"
if [[ -d build/release/python/stepwise ]]; then
  echo "python: PYTHONPATH=$PWD/build/release/python /usr/bin/python3 -c 'import stepwise'" \
       "(notebooks in examples/notebooks/)"
fi
