#!/usr/bin/env bash
# Fuzz the readers of user files, reproducibly: scripts/run-fuzz.sh [RUNS]
# (default 200000 per job for each reader).  Builds tests/fuzz (clang,
# libFuzzer, ASan + UBSan; the `fuzz` preset), then for each reader:
#  1. replays its regression corpus (tests/fuzz/regressions/ for scenes,
#     tests/fuzz/regressions-ode/ for ODE files: every input that ever
#     failed), so a known bug that comes back fails first and by name;
#  2. fuzzes in FUZZ_JOBS processes (default: the cores), job j with the fixed
#     seed FUZZ_SEED + j (FUZZ_SEED default 1) for RUNS inputs, each from its own
#     copy of the seed corpus (the shipped files and the regressions) and
#     never reloading what the other found: the same commit explores the
#     same inputs every time, so a red run means the change broke something.
#     Address-space randomization is off for the jobs (setarch -R): libFuzzer
#     feeds compared values, pointers among them, back into its mutations.
# Fails on any crash, leak, undefined behaviour, uncaught exception, timeout
# (a hang) or out-of-memory; the input that failed is kept as build/fuzz/crash-*
# (or leak-*, timeout-*, oom-*): replay it with build/fuzz/tests/fuzz/fuzz_scene_reader FILE
# (or fuzz_ode_file), and once fixed, commit it to the regression corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-200000}
jobs=${FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}
seed=${FUZZ_SEED:-1}

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs" --target fuzz_scene_reader fuzz_ode_file

# Same addresses every run, where the machine allows it
no_aslr=()
if setarch "$(uname -m)" -R true 2>/dev/null; then no_aslr=(setarch "$(uname -m)" -R); fi

# fuzz NAME RUNS DICT REGRESSIONS SEEDS...: replay, then fuzz one target.
# -timeout: one input taking longer than this is a hang.  -rss_limit_mb: a
# reader must refuse input too large before allocating it, not run out.  Both
# leave room for the largest scene the reader accepts (4M particles, 24M
# springs: about 50 s and 1.8 GB under the sanitizers).  -max_total_time only
# bounds a machine far slower than ours; the runs end each job first.
fuzz() {
  local name=$1 target_runs=$2 dict=$3 regressions=$4
  shift 4
  local fuzzer=$PWD/build/fuzz/tests/fuzz/$name log=build/fuzz/$name
  local known=("$regressions"/*)
  [[ -e "${known[0]}" ]] || known=()
  echo "run-fuzz: $name: replaying the regression corpus (${#known[@]} inputs)"
  if ((${#known[@]})) && ! "$fuzzer" "${known[@]}" > "$log-regressions.log" 2>&1; then
    grep -h -B2 -A30 "ERROR:\|runtime error:\|terminate called" "$log-regressions.log" | head -60 >&2 || true
    echo "run-fuzz: $name FAILED on a regression input (see above; $log-regressions.log)" >&2
    exit 1
  fi
  rm -rf "$log"-corpus-* "$log"-*.log
  local pids=() j
  for ((j = 0; j < jobs; ++j)); do
    local corpus=$log-corpus-$j
    mkdir -p "$corpus"
    cp "$@" "${known[@]}" "$corpus"/
    (cd build/fuzz && exec "${no_aslr[@]}" "$fuzzer" -seed=$((seed + j)) -runs="$target_runs" -reload=0 \
       -max_total_time=1200 -timeout=90 -rss_limit_mb=4096 -max_len=8192 -dict="$OLDPWD/$dict" \
       -print_final_stats=1 "$(basename "$corpus")" > "$(basename "$log")-$j.log" 2>&1) &
    pids+=($!)
  done
  local status=0 pid
  for pid in "${pids[@]}"; do wait "$pid" || status=$?; done
  local executions
  executions=$(cat "$log"-[0-9]*.log 2>/dev/null | awk '/stat::number_of_executed_units/ {sum += $2} END {print sum + 0}')
  echo "run-fuzz: $name: ${jobs} jobs of ${target_runs} runs (seeds ${seed}..$((seed + jobs - 1))$( ((${#no_aslr[@]})) || echo ", address randomization on: not reproducible")), ${executions} executions"
  if ((status != 0)) || grep -q "ERROR: libFuzzer\|ERROR: AddressSanitizer\|runtime error:\|ERROR: LeakSanitizer" "$log"-[0-9]*.log; then
    grep -h -A30 "ERROR:\|runtime error:" "$log"-[0-9]*.log | head -60 >&2 || true
    echo "run-fuzz: $name FAILED (status $status); inputs kept as build/fuzz/crash-*, leak-*, timeout-*, oom-*" >&2
    exit 1
  fi
}

fuzz fuzz_scene_reader "$runs" tests/fuzz/scene.dict tests/fuzz/regressions experiments/scenes/*.toml
fuzz fuzz_ode_file "$runs" tests/fuzz/ode.dict tests/fuzz/regressions-ode systems/odes/*.toml
echo "run-fuzz: no crash, leak, hang or undefined behaviour"
