#!/bin/sh
# Installs the build into a fresh prefix and checks that pvbatch finds the plugin without
# LoadPlugin, once through PV_PLUGIN_PATH and once through PV_PLUGIN_CONFIG_FILE.
#   install_test.sh CMAKE BUILD_DIR PVBATCH OUT_DIR
set -u
CMAKE=$1 BUILD=$2 PVBATCH=$3 OUT=$4
HERE=$(cd "$(dirname "$0")" && pwd)
PREFIX="$OUT/prefix"
rm -rf "$PREFIX"
mkdir -p "$OUT"
"$CMAKE" --install "$BUILD" --prefix "$PREFIX" >"$OUT/install.log" 2>&1 ||
  { echo "FAIL: cmake --install"; cat "$OUT/install.log"; exit 1; }
PLUGDIR="$PREFIX/lib/paraview-5.11/plugins"
XML=$(find "$PREFIX" -name psl.plugins.xml | head -n 1)
[ -f "$PLUGDIR/ParallelSurfaceLIC/ParallelSurfaceLIC.so" ] ||
  { echo "FAIL: no ParallelSurfaceLIC.so under $PLUGDIR"; exit 1; }
[ -n "$XML" ] || { echo "FAIL: no installed psl.plugins.xml"; exit 1; }
echo "installed: $PLUGDIR/ParallelSurfaceLIC/ParallelSurfaceLIC.so and $XML"
rc=0
PV_PLUGIN_PATH="$PLUGDIR/ParallelSurfaceLIC" sh "$HERE/retry_x_race.sh" "$OUT/path.png.ok" \
  "$PVBATCH" "$HERE/TestInstalledPlugin.py" "$OUT/path.png" || { echo "FAIL: PV_PLUGIN_PATH"; rc=1; }
PV_PLUGIN_CONFIG_FILE="$XML" sh "$HERE/retry_x_race.sh" "$OUT/config.png.ok" \
  "$PVBATCH" "$HERE/TestInstalledPlugin.py" "$OUT/config.png" ||
  { echo "FAIL: PV_PLUGIN_CONFIG_FILE"; rc=1; }
exit $rc
