#!/bin/sh
# Runs one MPI rank's command after a delay of 0.4 s per rank, so that the ranks of a ParaView
# test do not all connect to the one Xvfb at the same moment (several simultaneous connections
# sometimes fail with "bad X server connection" on this machine; retry_x_race.sh handles the rest).
#   mpirun -np N sh stagger.sh COMMAND ARGS...
r=${OMPI_COMM_WORLD_RANK:-${PMI_RANK:-0}}
sleep "$(awk "BEGIN { print $r * 0.4 }")"
exec "$@"
