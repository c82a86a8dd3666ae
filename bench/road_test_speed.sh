#!/usr/bin/env bash
# Lock-step road test of the canonical suite with the reference vessel over
# UDP loopback and over shared memory (--network loopback | shm), each with
# DDS Security off (--insecure) and on, runs interleaved so that the load of
# the machine hits every mode alike (docs/performance.md, "Road test over
# shared memory"). Prints, per run and per mode, the real-time factor: the
# simulated time of the suite over the proctor's wall time summed over its
# scenarios (OUT/proctor/outcome.json), the whole command's wall time, and
# the CPU time (user + system) of all its processes, which another load on
# the machine disturbs less than the wall time.
#
#   bench/road_test_speed.sh [RUNS] [SUITE]      (from a built tree; RUNS default 3)
#
# Environment: ROADTEST_BUILD_DIR (default build), ROADTEST_SPEED_MODES
# (default "udp shm udp-secure shm-secure").
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
runs="${1:-3}"
suite="${2:-scenarios/canonical.json}"
bin="$(cd "${ROADTEST_BUILD_DIR:-build}/bin" && pwd)"
modes="${ROADTEST_SPEED_MODES:-udp shm udp-secure shm-secure}"
work="$(mktemp -d "${TMPDIR:-/tmp}/roadtest-speed.XXXXXX")"
trap 'rm -rf "$work"' EXIT
# Development credentials of their own, not the caller's.
export XDG_CONFIG_HOME="$work/xdg"
declare -A sim_sum wall_sum cpu_sum
for ((i = 1; i <= runs; ++i)); do
  for mode in $modes; do
    network="${mode%-secure}"
    [ "$network" = udp ] && network=loopback
    extra=(--insecure)
    [ "${mode%-secure}" != "$mode" ] && extra=()
    out="$work/out-$mode"
    rm -rf "$out"
    s=$(date +%s.%N)
    if ! /usr/bin/time -f "%U %S" -o "$work/time" "$bin/roadtest" run --suite "$suite" --network "$network" \
      --vessel "$bin/roadtest-reference-vessel --session \$ROADTEST_SESSION --domain \$ROADTEST_DOMAIN" \
      --out "$out" --profile reports/profiles/development.json "${extra[@]}" > "$work/$mode.log" 2>&1; then
      # A failed road test's verdict is no speed figure; a certification
      # verdict other than pass still is (exit 1 with a complete outcome).
      [ -f "$out/proctor/outcome.json" ] || { echo "$mode: roadtest run failed:"; tail -20 "$work/$mode.log"; exit 1; }
    fi
    e=$(date +%s.%N)
    read -r sim wall < <(python3 -c "import json,sys; o=json.load(open(sys.argv[1])); \
print(sum(s['sim_time_s'] for s in o['scenarios']), sum(s['wall_time_s'] for s in o['scenarios']))" \
      "$out/proctor/outcome.json")
    cpu=$(python3 -c "import sys; u, s = open(sys.argv[1]).read().split()[-2:]; print(float(u) + float(s))" "$work/time")
    cpu_sum[$mode]=$(python3 -c "print(${cpu_sum[$mode]:-0} + $cpu)")
    sim_sum[$mode]=$(python3 -c "print(${sim_sum[$mode]:-0} + $sim)")
    wall_sum[$mode]=$(python3 -c "print(${wall_sum[$mode]:-0} + $wall)")
    printf '%-11s run %d: %7.1f s simulated in %6.3f s = %6.0fx real time; whole command %5.2f s, CPU %5.2f s\n' \
      "$mode" "$i" "$sim" "$wall" "$(python3 -c "print($sim / $wall)")" "$(python3 -c "print($e - $s)")" "$cpu"
  done
done
for mode in $modes; do
  printf '%-11s %d runs: %6.0fx real time, CPU %5.2f s a run\n' "$mode" "$runs" \
    "$(python3 -c "print(${sim_sum[$mode]} / ${wall_sum[$mode]})")" \
    "$(python3 -c "print(${cpu_sum[$mode]} / $runs)")"
done
