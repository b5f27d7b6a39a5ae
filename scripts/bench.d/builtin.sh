#!/usr/bin/env bash
# Install what is missing, build, and run the benchmark against ParaView 5.11's built-in
# Surface LIC, the pass alone (single-threaded llvmpipe under Xvfb). Results in out/bench (or OUT);
# further arguments go to Testing/Benchmarks/compare_builtin.py (--rounds, --frames).
#   scripts/bench builtin [OUT] [--rounds R] [--frames F]     (also: scripts/bench [OUT] ...)
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=$(mkdir -p "${1:-$PSL_ROOT/out/bench}" && cd "${1:-$PSL_ROOT/out/bench}" && pwd)
psl_with_display /usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/compare_builtin.py" \
  --build "$PSL_BUILD" --out "$OUT" "${@:2}"
