"""Client/server test of the "Parallel Surface LIC" representation (run by pvpython).

    pvpython TestClientServerLIC.py PLUGIN PORT OUT.png BASELINE.png [BUILTIN.png]
    pvpython TestClientServerLIC.py PLUGIN builtin OUT.png BASELINE.png

Connects to a pvserver on 127.0.0.1:PORT (started by run_client_server.sh with mpirun -np 3),
loads the plugin on both sides, shows the shared test scene with the representation, renders on
the server (remote rendering, the server root logging each frame's stage plan, which the driver
checks), saves a screenshot, compares it with the baseline, and disconnects. Writes OUT.png.ok only if every check passes.
"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene

plugin, port, out, baseline = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
builtin_ref = sys.argv[5] if len(sys.argv) > 5 else None
builtin = port == "builtin"
port = 0 if builtin else int(port)
if os.path.exists(out + ".ok"):
    os.remove(out + ".ok")
for attempt in range(0 if builtin else 60):
    try:
        Connect("127.0.0.1", port)  # (not "localhost": a minimal /etc/hosts may lack it)
        break
    except Exception:
        time.sleep(1)
else:
    if not builtin:
        raise SystemExit("could not connect to the pvserver on port %d" % port)
failures = []
if not builtin:
    LoadPlugin(plugin, remote=True)
LoadPlugin(plugin, remote=False)
# remote rendering on the server ranks (IceT), the image shipped to the client, from the first
# frame on (the view's threshold alone left the first frames to the client now and then)
GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0
view = CreateView("RenderView")
# the LIC's stripes bounds and baselines without FXAA (the view's FXAA has its own test,
# TestPVBatchFXAA.py: it anti-aliases the streaks too, spreading 1/255 differences)
view.UseFXAA = 0
view.RemoteRenderThreshold = 0
src, disp = psl_pv_scene.build_scene(view)

disp.LogFrames = 1  # the server root logs the last frame's plan before each frame (driver checks)
Render(view)
Render(view)
cso = view.GetClientSideObject()
print("client view: remote rendering available %s, distributed rendering used %s" % (
    cso.GetRemoteRenderingAvailable(), cso.GetUseDistributedRenderingForRender()))
if not builtin and not cso.GetRemoteRenderingAvailable():
    # the server ranks could not open the X display (several processes racing for one Xvfb):
    # ParaView then renders on the client; the driver runs the test again
    print("REMOTE_RENDERING_UNAVAILABLE")
SaveScreenshot(out, view, ImageResolution=psl_pv_scene.SIZE)
st = pic.compare(pic.read_png(out), pic.read_png(baseline))
ok = pic.baseline_ok(st)
print("against the baseline %s: %s %s" % (baseline, st, "PASS" if ok else "FAIL"))
if not ok:
    failures.append("differs from the baseline")
if builtin_ref:
    st = pic.compare(pic.read_png(out), pic.read_png(builtin_ref))
    ok = pic.stripes_bounds_ok(st)
    print("against the builtin session's image %s: %s %s" % (builtin_ref, st, "PASS" if ok else "FAIL"))
    if not ok:
        failures.append("the 3-rank server image differs from the builtin session's")
if not builtin:
    Disconnect()
for f in failures:
    print("FAIL: " + f)
if not failures:
    with open(out + ".ok", "w") as f:
        f.write("ok\n")
print("RESULT: " + ("PASS" if not failures else "FAIL"))
