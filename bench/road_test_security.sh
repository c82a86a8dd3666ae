#!/usr/bin/env bash
# Lock-step road test of the canonical suite with DDS Security on and off,
# three alternating runs each (docs/performance.md). Run from a built tree.
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export XDG_CONFIG_HOME="${TMPDIR:-/tmp}/roadtest-perf-xdg"
for mode in secure insecure secure insecure secure insecure; do
  extra=""; [ $mode = insecure ] && extra="--insecure"
  rm -rf /tmp/perf-out
  s=$(date +%s.%N)
  build/bin/roadtest run --suite scenarios/canonical.json --vessel 'build/bin/roadtest-reference-vessel --session $ROADTEST_SESSION --domain $ROADTEST_DOMAIN' --out /tmp/perf-out --profile reports/profiles/development.json $extra > /tmp/perf-run.log 2>&1
  e=$(date +%s.%N)
  sim=$(python3 -c "import json;o=json.load(open('/tmp/perf-out/proctor/outcome.json'));print(sum(s['sim_time_s'] for s in o['scenarios']), sum(s['wall_time_s'] for s in o['scenarios']))")
  echo "$mode total_wall=$(python3 -c "print(round($e-$s,2))") sim_s,scenario_wall_s=$sim"
done
