#!/usr/bin/env bash
# Reading a 1M-hex .mesh: hexdual (parse + every adjacency) against meshio (parse only), in the same run.
# Both as the best CPU time of three reads (the machine may be shared: wall time then measures the neighbours).
# Usage: bench/compare_meshio.sh [BUILD_DIR] [N]   (N^3 hexes, default 100)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
n=${2:-100}
file=$(mktemp --suffix=.mesh)
trap 'rm -f "$file"' EXIT
"$build/cli/hexdual" --quiet generate grid "$n" "$n" "$n" -o "$file"
hexdual_seconds=$("$build/bench/io_bench" --benchmark_filter=BM_ReadMedit --benchmark_format=json 2>/dev/null |
  /usr/bin/python3 -c 'import json,sys; print(next(b["cpu_time"] / 1e3 for b in json.load(sys.stdin)["benchmarks"] if b.get("aggregate_name") == "min"))')
meshio_seconds=$(/usr/bin/python3 - "$file" <<'PY'
import sys, time, meshio
best = min((lambda t0: (meshio.read(sys.argv[1]), time.process_time() - t0)[1])(time.process_time()) for _ in range(3))
print(best)
PY
)
/usr/bin/python3 - "$hexdual_seconds" "$meshio_seconds" "$n" <<'PY'
import sys
h, m, n = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
print(f"{n**3} hexes: hexdual read + build {h:.3f} s, meshio read {m:.3f} s (CPU), meshio / hexdual = {m / h:.2f}")
PY
