#!/usr/bin/env bash
# Whole-run benchmark: `keel bench` on the default dam break at ~10 k, 40 k, 160 k and 1 M fluid
# particles on 1 and 2 threads, each in a fresh process (so peak memory is its own); prints one
# table row per run. Usage: bench/run_bench.sh [KEEL] [SIZES...]. Run it on a quiet machine.
# BENCH_SET='time.integrator="verlet"' bench/run_bench.sh: a scene override for every run.
set -euo pipefail
cd "$(dirname "$0")/.."
keel="${1:-build/keel}"
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(10000 40000 160000 1000000)
printf "%-10s %-8s %-8s %-10s %-14s %-6s %-6s %-6s %-6s %-6s %s\n" particles threads steps wall_s "Mp-steps/s" sort rates integ bodies checks bytes/p
for n in "${sizes[@]}"; do
  for t in 1 2; do
    "$keel" bench --particles "$n" --threads "$t" ${BENCH_SET:+--set "$BENCH_SET"} | /usr/bin/python3 -c '
import json, sys
r = json.load(sys.stdin); s = r["share"]
print("%-10d %-8d %-8d %-10.2f %-14.3f %-6.3f %-6.3f %-6.3f %-6.3f %-6.3f %.0f" % (r["particles"], r["threads"], r["steps"],
      r["wall_seconds"], r["particle_steps_per_second"] / 1e6, s["sort"], s["rates"], s["integrate"], s["bodies"], s["checks"],
      r["peak_bytes_per_particle"]))'
  done
done
