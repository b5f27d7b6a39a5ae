# Shared by scripts/demo, scripts/test, scripts/soak, scripts/sanitize, scripts/fuzz and the
# benchmarks (scripts/bench.d/*.sh, run by scripts/bench); sourced, not run.
# Installs the Debian packages that are missing, configures and builds the project.
# Quiet on success; on failure prints the log of the step that failed.
set -euo pipefail

PSL_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PSL_BUILD=${PSL_BUILD:-$PSL_ROOT/build}
PSL_LOG=$PSL_BUILD/logs
mkdir -p "$PSL_LOG"

# Debian 12 packages: ParaView 5.11 and what its CMake package asks for, compilers, MPI, Catch2,
# Xvfb + Mesa (llvmpipe) for headless OpenGL, Python bits for the benchmark plots; openbox,
# xdotool and xwd (x11-apps) for the GUI panel's screenshot.
PSL_PACKAGES=(
  cmake g++ make pkg-config
  paraview paraview-dev python3-paraview
  qtbase5-dev qttools5-dev qtxmlpatterns5-dev-tools libqt5svg5-dev libqt5x11extras5-dev
  libutfcpp-dev libhdf5-mpi-dev libnetcdf-dev libgdal-dev liblz4-dev libglew-dev
  libogg-dev libtheora-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libswresample-dev libgl2ps-dev libsdl2-dev libtbb-dev libdouble-conversion-dev libqt5opengl5-dev
  libopenmpi-dev openmpi-bin
  catch2
  libeigen3-dev libexpat1-dev libfreetype-dev libjpeg-dev libpng-dev libtiff-dev libx11-dev
  libxt-dev libicu-dev liblzma-dev libxml2-dev zlib1g-dev libboost-dev python3-mpi4py libgl-dev
  xvfb xauth libgl1-mesa-dri mesa-utils
  python3-numpy python3-matplotlib python3-pil
  openbox xdotool x11-apps
)

psl_fail() {
  echo "FAILED: $1" >&2
  if [ -n "${2:-}" ] && [ -f "$2" ]; then
    echo "---- last lines of $2 ----" >&2
    tail -n 60 "$2" >&2
  fi
  exit 1
}

psl_install() {
  local missing=()
  for p in "${PSL_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq >"$PSL_LOG/apt-update.log" 2>&1 ||
    psl_fail "apt-get update" "$PSL_LOG/apt-update.log"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends \
    "${missing[@]}" >"$PSL_LOG/apt-install.log" 2>&1 ||
    psl_fail "apt-get install ${missing[*]}" "$PSL_LOG/apt-install.log"
}

psl_build() {
  if [ ! -f "$PSL_BUILD/CMakeCache.txt" ]; then
    cmake -S "$PSL_ROOT" -B "$PSL_BUILD" -DCMAKE_BUILD_TYPE=Release \
      -DPython3_EXECUTABLE=/usr/bin/python3 >"$PSL_LOG/configure.log" 2>&1 ||
      { rm -f "$PSL_BUILD/CMakeCache.txt"; psl_fail "cmake configure" "$PSL_LOG/configure.log"; }
  fi
  cmake --build "$PSL_BUILD" -j "$(nproc)" >"$PSL_LOG/build.log" 2>&1 ||
    psl_fail "build" "$PSL_LOG/build.log"
}

# Run a command under a private Xvfb display (one server per invocation, no xvfb-run races).
psl_with_display() {
  if [ -n "${DISPLAY:-}" ] && xdpyinfo >/dev/null 2>&1; then
    "$@"
    return
  fi
  local n
  for n in $(seq 91 140); do
    [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ] || break
  done
  Xvfb ":$n" -screen 0 1920x1080x24 -nolisten tcp >"$PSL_LOG/xvfb.log" 2>&1 &
  local xpid=$!
  for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$n" ] && break; sleep 0.1; done
  local rc=0
  DISPLAY=":$n" "$@" || rc=$?
  kill "$xpid" 2>/dev/null || true
  wait "$xpid" 2>/dev/null || true
  return $rc
}
