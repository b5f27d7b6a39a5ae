#!/bin/sh
# GUI test of the Properties panel (ParaView fidelity, item 5), under the caller's X display:
#   gui_panel.sh PARAVIEW PLUGIN TESTDIR OUTDIR
# 1. With "Parallel Surface LIC" chosen, the panel's widgets of our properties (LICIntegrator,
#    LoadBalancing, SurfaceDelivery, PSLEnhanceContrast) are visible; with "Surface" they are
#    hidden (the groups' visibility decorator): ParaView's own test player (--test-script, XML
#    pqcheck events) asserts it.
# 2. A screenshot of the panel showing our groups (openbox manages the window, xdotool sizes it
#    and scrolls the panel, xwd grabs the screen): OUTDIR/gui_panel.png, checked not blank.
# Exits 0 only if both pass.
set -u
PARAVIEW=$1 PLUGIN=$2 TESTDIR=$3 OUT=$4
mkdir -p "$OUT/config/ParaView"
# a fresh user configuration without the welcome dialog (it is modal and stops the test player)
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' >"$OUT/config/ParaView/ParaView5.11.0.ini"
export XDG_CONFIG_HOME="$OUT/config" PSL_PLUGIN="$PLUGIN" PSL_TEST_DIR="$TESTDIR"
PANEL=pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel
checks() { # visible (true/false) -> an XML test script
  printf '<?xml version="1.0" ?>\n<pqevents>\n'
  for w in LICIntegrator LoadBalancing SurfaceDelivery PSLEnhanceContrast; do
    printf '  <pqcheck object="%s/%s" property="visible" arguments="%s" />\n' "$PANEL" "$w" "$1"
  done
  printf '</pqevents>\n'
}
checks true >"$OUT/visible.xml"
checks false >"$OUT/hidden.xml"
fail=0
PSL_GUI_REP="Parallel Surface LIC" timeout 120 "$PARAVIEW" --script="$TESTDIR/TestGUIPanel.py" \
  --test-script="$OUT/visible.xml" --exit >"$OUT/visible.log" 2>&1 || {
  echo "FAIL: our properties are not visible in the panel with Parallel Surface LIC"; fail=1; }
PSL_GUI_REP="Surface" timeout 120 "$PARAVIEW" --script="$TESTDIR/TestGUIPanel.py" \
  --test-script="$OUT/hidden.xml" --exit >"$OUT/hidden.log" 2>&1 || {
  echo "FAIL: our properties are visible in the panel with the Surface representation"; fail=1; }
[ $fail -eq 0 ] && echo "panel: our properties visible with Parallel Surface LIC, hidden with Surface"

# the screenshot
openbox >"$OUT/openbox.log" 2>&1 &
wm=$!
rm -f "$OUT/scene.ready"
PSL_MARKER="$OUT/scene.ready" timeout 120 "$PARAVIEW" --script="$TESTDIR/TestGUIPanel.py" \
  >"$OUT/screenshot.log" 2>&1 &
pv=$!
for _ in $(seq 120); do [ -f "$OUT/scene.ready" ] && break; sleep 0.5; done
sleep 4
win=$(xdotool search --onlyvisible --name "ParaView 5" | head -n 1)
if [ -n "$win" ]; then
  xdotool windowmove "$win" 0 0 windowsize "$win" 1920 1080
  sleep 2
  # the panel's search box: "LIC" (our groups' properties), then collapse the source's own
  # properties (the slice's plane widget, which the search does not hide): the display's groups
  # come to the top of the panel (positions in ParaView 5.11's window at 1920x1080)
  xdotool mousemove 97 568 click 1
  sleep 0.5
  xdotool type --delay 80 "LIC"
  sleep 1
  xdotool mousemove 15 600 click 1
  sleep 2
  xwd -root -silent >"$OUT/screen.xwd"
fi
kill "$pv" "$wm" 2>/dev/null
wait "$pv" 2>/dev/null
/usr/bin/python3 "$TESTDIR/xwd_to_png.py" "$OUT/screen.xwd" "$OUT/gui_screen.png" \
  "$OUT/gui_panel.png" 0 480 240 1080 || { echo "FAIL: no screenshot of the panel"; fail=1; }
[ $fail -eq 0 ] && echo "RESULT: PASS" || echo "RESULT: FAIL"
exit $fail
