/* SPDX-License-Identifier: BSD-3-Clause
 * The machine's own frame-time noise, with nothing of ours or ParaView's in it: every rank does
 * the same fixed amount of memory-bound work per "frame" between two barriers (as a parallel
 * frame's ranks do), 36 frames a run. Prints one JSON line per run: the frame times in seconds.
 * Usage: mpirun -np 2 machine_noise RUNS WORK (WORK: loop iterations per frame). */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

enum
{
  Frames = 36,
  Cells = 1 << 22
};

static float Buffer[Cells];

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const int runs = argc > 1 ? atoi(argv[1]) : 10;
  const long work = argc > 2 ? atol(argv[2]) : 40000000L;
  for (int run = 0; run < runs; ++run)
  {
    double t[Frames];
    for (int f = 0; f < Frames; ++f)
    {
      MPI_Barrier(MPI_COMM_WORLD);
      const double t0 = MPI_Wtime();
      volatile float acc = 0.0f;
      for (long i = 0; i < work; ++i)
      {
        Buffer[(i * 2654435761u) & (Cells - 1)] += 1.0f;
        acc += Buffer[i & 1023];
      }
      MPI_Barrier(MPI_COMM_WORLD);
      t[f] = MPI_Wtime() - t0;
    }
    if (rank == 0)
    {
      printf("{\"run\": %d, \"frames\": [", run);
      for (int f = 0; f < Frames; ++f)
      {
        printf("%s%.5f", f ? ", " : "", t[f]);
      }
      printf("]}\n");
      fflush(stdout);
    }
  }
  MPI_Finalize();
  return 0;
}
