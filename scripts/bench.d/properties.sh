#!/usr/bin/env bash
# What each property costs in the LIC stage (psl_bench_properties: the teapot with point vectors,
# 800x800, one single-threaded rank; the defaults and one property changed at a time, REPS
# interleaved repetitions of FRAMES frames). Writes JSON, a table and a plot to
# out/bench-properties/ (docs/properties.md quotes it).
#   scripts/bench properties [REPS] [FRAMES]     (default 5 repetitions of 5 frames: ~1 min)
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=$PSL_ROOT/out/bench-properties
mkdir -p "$OUT"
run() {
  LP_NUM_THREADS=1 "$PSL_BUILD/bin/psl_bench_properties" --reps "${1:-5}" --frames "${2:-5}" \
    2>/dev/null | tee "$OUT/table.md"
}
psl_with_display run "$@"
tail -1 "$OUT/table.md" >"$OUT/bench_properties.json"
sed -i '$d' "$OUT/table.md"
/usr/bin/python3 - "$OUT" <<'PY'
import json, sys
out = sys.argv[1]
d = json.load(open(f"{out}/bench_properties.json"))
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    v = d["variants"]
    base = v[0]["lic_ms"]
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.barh(range(len(v)), [x["lic_ms"] / base for x in v], color="tab:blue")
    ax.axvline(1.0, color="k", lw=0.8)
    ax.set_yticks(range(len(v)), [x["variant"] for x in v], fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("LIC stage time / defaults (teapot, 800x800, 1 rank)")
    fig.tight_layout()
    fig.savefig(f"{out}/bench_properties.png", dpi=110)
    print(f"plot: {out}/bench_properties.png")
except ImportError:
    print("(matplotlib missing: no plot)")
PY
