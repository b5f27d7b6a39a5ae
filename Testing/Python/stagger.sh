#!/bin/sh
# One MPI rank's launcher for the tests under one Xvfb:
#   mpirun -np N sh stagger.sh COMMAND ARGS...
# - starts the rank after a delay of 0.4 s per rank, so that the ranks do not all connect to the
#   X server at the same moment (simultaneous connections sometimes fail with "bad X server
#   connection" on this machine; retry_x_race.sh reruns such an attempt);
# - switches off Open MPI's hwloc GL component (HWLOC_COMPONENTS=-gl), which opens X connections
#   in MPI_Init to list GL devices, adding to that race;
# - gives pvbatch --disable-xdisplay-test: a rank whose X display test loses the race silently
#   turns remote rendering off for itself alone, and ParaView's first data delivery then
#   deadlocks (one rank gathers, the others render: docs/reliability.md). Without the test the
#   ranks agree, and a lost connection fails where the render window opens, which
#   retry_x_race.sh recognises.
r=${OMPI_COMM_WORLD_RANK:-${PMI_RANK:-0}}
sleep "$(awk "BEGIN { print $r * 0.4 }")"
export HWLOC_COMPONENTS=-gl
case "$(basename "$1")" in
  pvbatch*)
    exe=$1
    shift
    exec "$exe" --disable-xdisplay-test "$@"
    ;;
esac
exec "$@"
