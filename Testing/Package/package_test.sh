#!/bin/sh
# Installs the build into a fresh prefix and uses it from outside the tree, as a user would:
# a C++ program configured with find_package(ParallelSurfaceLIC) against the prefix, and the
# Python example with PYTHONPATH at the prefix's package; both images against the C++ image
# test's baseline of the same scene. Only the public headers may be under
# include/ParallelSurfaceLIC.
#   package_test.sh CMAKE BUILD_DIR PVPYTHON OUT_DIR BASELINE
set -u
CMAKE=$1 BUILD=$2 PVPYTHON=$3 OUT=$4 BASELINE=$5
HERE=$(cd "$(dirname "$0")" && pwd)
RETRY="$HERE/../Cxx/retry_x.sh"
PREFIX="$OUT/prefix"
rm -rf "$OUT"
mkdir -p "$OUT"
"$CMAKE" --install "$BUILD" --prefix "$PREFIX" >"$OUT/install.log" 2>&1 ||
  { echo "FAIL: cmake --install"; cat "$OUT/install.log"; exit 1; }
rc=0
echo "installed headers:"
ls "$PREFIX/include/ParallelSurfaceLIC"
for h in vtkParallelSurfaceLICPass.h vtkPSLFlowSource.h; do
  [ -f "$PREFIX/include/ParallelSurfaceLIC/$h" ] || { echo "FAIL: $h not installed"; rc=1; }
done
if ls "$PREFIX/include" | grep -qv '^ParallelSurfaceLIC$'; then
  echo "FAIL: headers outside include/ParallelSurfaceLIC:"; ls "$PREFIX/include"; rc=1
fi
"$CMAKE" -S "$HERE" -B "$OUT/consumer" -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_BUILD_TYPE=Release \
  >"$OUT/configure.log" 2>&1 || { echo "FAIL: configure"; cat "$OUT/configure.log"; exit 1; }
"$CMAKE" --build "$OUT/consumer" >"$OUT/build.log" 2>&1 ||
  { echo "FAIL: build"; cat "$OUT/build.log"; exit 1; }
echo "--- C++ (find_package(ParallelSurfaceLIC) from $PREFIX)"
sh "$RETRY" "$OUT/consumer/psl_consumer" "$OUT/consumer.png" "$BASELINE" ||
  { echo "FAIL: the C++ consumer"; rc=1; }
echo "--- Python (PYTHONPATH in $PREFIX)"
PYDIR=$(dirname "$(find "$PREFIX" -path '*/parallelsurfacelic/__init__.py' | head -n 1)")
[ -d "$PYDIR" ] || { echo "FAIL: no installed parallelsurfacelic package"; exit 1; }
PYTHONPATH="$(dirname "$PYDIR")" sh "$RETRY" "$PVPYTHON" "$HERE/../Python/example_lic_pass.py" \
  "$OUT/python.png" --baseline "$BASELINE" || { echo "FAIL: the Python example"; rc=1; }
[ $rc -eq 0 ] && echo "PASS"
exit $rc
