#!/usr/bin/env bash
# Builds and runs the benchmarks, then prints sparse/dense time ratios from the same run.
# Needs libbenchmark-dev (apt-get install libbenchmark-dev).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release -DRAILFREQ_BUILD_BENCH=ON >/dev/null
cmake --build --preset release --target railfreq_bench >/dev/null
./build/railfreq_bench --benchmark_format=json --benchmark_out=build/bench.json \
  --benchmark_out_format=json >/dev/null
python3 - <<'PY'
import json
runs = {b["name"]: b["real_time"] for b in json.load(open("build/bench.json"))["benchmarks"]}
for n in (6, 60, 300):
    d = runs[f"BM_FrequencyResponse/dense/{n}"]; s = runs[f"BM_FrequencyResponse/sparse/{n}"]
    print(f"n = {n:4d}: dense {d:9.3f} ms, sparse {s:9.3f} ms, sparse/dense = {s/d:6.3f}")
PY
# Issue 16, goal 1: the critical speed, old (scan) and new (track) method side by side.
bash bench/critical_speed.sh
