/* LD_PRELOAD shim for scripts/repro-paraview-hang: the first XOpenDisplay() of the MPI rank named
 * by PSL_REFUSE_X_RANK returns NULL, as when that rank loses the race for a connection to a busy
 * X server; every other call, and every other rank, reaches Xlib. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct _XDisplay Display;

Display* XOpenDisplay(const char* name)
{
  static int calls = 0;
  static Display* (*real)(const char*) = NULL;
  const char* rank = getenv("OMPI_COMM_WORLD_RANK");
  const char* refused = getenv("PSL_REFUSE_X_RANK");
  if (!real)
  {
    real = (Display * (*)(const char*)) dlsym(RTLD_NEXT, "XOpenDisplay");
  }
  if (calls++ == 0 && rank && refused && atoi(rank) == atoi(refused))
  {
    fprintf(stderr, "refuse_first_xopen: rank %s: XOpenDisplay(%s) refused\n", rank,
      name ? name : "NULL");
    return NULL;
  }
  return real(name);
}
