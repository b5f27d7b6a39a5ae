#!/usr/bin/env bash
# The LIC stage against the roofline of this renderer (issue 16, part 1): Euler, RK2 and RK4,
# 40 steps of 0.25 px each way, single pass, on the teapot and on a full-coverage slice, each as
# microseconds per covered pixel beside ../shared/tools/lic-roofline's floor for the same
# fetches. Single-threaded llvmpipe under Xvfb, 3 interleaved repetitions, medians; about 3
# minutes. Writes OUT/summary.json, OUT/table.md and OUT/roofline.png (default out/bench-roofline).
#   scripts/bench roofline [OUT] [--reps R] [--frames F] [--roofline-src lic_roofline.cxx]
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=$(mkdir -p "${1:-$PSL_ROOT/out/bench-roofline}" && cd "${1:-$PSL_ROOT/out/bench-roofline}" && pwd)
psl_with_display /usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/roofline_bench.py" \
  --build "$PSL_BUILD" --out "$OUT" "${@:2}"
