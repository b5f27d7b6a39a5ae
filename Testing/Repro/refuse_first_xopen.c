/* LD_PRELOAD shim for scripts/repro-paraview-hang and the psl.pv.*.refused_x tests: on the MPI
 * rank named by PSL_REFUSE_X_RANK, the first XOpenDisplay() that ParaView's X display test makes
 * (a call from libvtkRemotingViews) returns NULL, as when that rank loses the race for a
 * connection to a busy X server. Every other call, and every other rank, reaches Xlib. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct _XDisplay Display;

/* Whether the code at `address` lies in ParaView's RemotingViews library (the display test). */
static int from_display_test(void* address)
{
  Dl_info info;
  return dladdr(address, &info) && info.dli_fname && strstr(info.dli_fname, "RemotingViews");
}

Display* XOpenDisplay(const char* name)
{
  static int refused_once = 0;
  static Display* (*real)(const char*) = NULL;
  const char* rank = getenv("OMPI_COMM_WORLD_RANK");
  const char* refused = getenv("PSL_REFUSE_X_RANK");
  if (!real)
  {
    real = (Display * (*)(const char*)) dlsym(RTLD_NEXT, "XOpenDisplay");
  }
  if (!refused_once && rank && refused && atoi(rank) == atoi(refused) &&
      from_display_test(__builtin_return_address(0)))
  {
    refused_once = 1;
    fprintf(
      stderr, "refuse_first_xopen: rank %s: the X display test's XOpenDisplay refused\n", rank);
    return NULL;
  }
  return real(name);
}
