/*
 * psl_mpi_meter: an MPI profiling-interface (PMPI) library for the ParaView scaling benchmark
 * (scripts/bench pv-ranks). Loaded with LD_PRELOAD into every pvbatch rank, it wraps the MPI
 * calls that ParaView, IceT, VTK's MPI controller and the plugin make, and counts per process:
 *
 *  - the calling thread's CPU time spent inside MPI calls (Open MPI polls while it waits, so on
 *    an oversubscribed machine a rank's process CPU time includes its waits; subtracting this
 *    leaves the CPU time of the rank's own work, IceT's included);
 *  - the wall time inside MPI calls;
 *  - the payload bytes the process sends: point-to-point sends in full; for collectives the
 *    payload the rank contributes once (Gather(v)/Allgather(v)/Reduce/Allreduce/Scan: its send
 *    buffer; Bcast: the root's buffer; Scatter(v)/Alltoall(v): what it sends to the others),
 *    without the forwarding a tree algorithm adds.
 *
 * It also wraps two non-MPI entry points, to split off IceT's share of a ParaView frame:
 *
 *  - icetDrawFrame (and the draw callback ParaView registers with icetDrawCallback): the
 *    calling thread's CPU time inside icetDrawFrame less the time inside the draw callback (the
 *    render: the pass, ParaView's readback) and less the MPI time outside the callback, that is
 *    IceT's own compositing work (compress, blend, collect);
 *  - glReadPixels: glFinish first (so the render still pending in llvmpipe is not counted),
 *    then the process CPU time and bytes of the read, counted separately when the caller is
 *    ParaView's or IceT's code (the image IceT composites) and when it is anyone else (the pass).
 *
 * Python reads the counters through ctypes (`psl_mpi_meter_read`, PSL_METER_COUNT doubles; see
 * the enum). Nested MPI calls (a wrapped call made from inside another) are counted once.
 * Benchmark-only code: the plugin does not use it.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <mpi.h>
#include <string.h>
#include <time.h>

enum
{
  PSL_MPI_CPU,           /* thread CPU s inside MPI calls */
  PSL_MPI_WALL,          /* wall s inside MPI calls */
  PSL_MPI_BYTES,         /* payload bytes sent */
  PSL_MPI_CALLS,         /* MPI calls */
  PSL_ICET_CPU,          /* thread CPU s of IceT's own work inside icetDrawFrame */
  PSL_ICET_FRAMES,       /* icetDrawFrame calls */
  PSL_READ_ICET_CPU,     /* process CPU s of glReadPixels called by ParaView / IceT */
  PSL_READ_ICET_BYTES,   /* bytes read by them */
  PSL_READ_OTHER_CPU,    /* process CPU s of glReadPixels called by anyone else */
  PSL_READ_OTHER_BYTES,  /* bytes read by them */
  PSL_METER_COUNT
};
static double psl_counter[PSL_METER_COUNT];
static int psl_depth = 0;
static int psl_in_icet = 0;     /* inside icetDrawFrame */
static int psl_in_callback = 0; /* inside the draw callback */
static double psl_icet_mpi_cpu = 0.0; /* MPI CPU inside icetDrawFrame, outside the callback */

static double psl_clock(clockid_t id)
{
  struct timespec ts;
  clock_gettime(id, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct
{
  double cpu, wall;
  int outer;
} psl_span;

static psl_span psl_enter(void)
{
  psl_span s;
  s.outer = (psl_depth++ == 0);
  s.cpu = s.outer ? psl_clock(CLOCK_THREAD_CPUTIME_ID) : 0.0;
  s.wall = s.outer ? psl_clock(CLOCK_MONOTONIC) : 0.0;
  return s;
}

static void psl_leave(psl_span s)
{
  --psl_depth;
  if (!s.outer)
  {
    return;
  }
  const double cpu = psl_clock(CLOCK_THREAD_CPUTIME_ID) - s.cpu;
  psl_counter[PSL_MPI_CPU] += cpu;
  psl_counter[PSL_MPI_WALL] += psl_clock(CLOCK_MONOTONIC) - s.wall;
  psl_counter[PSL_MPI_CALLS] += 1.0;
  if (psl_in_icet && !psl_in_callback)
  {
    psl_icet_mpi_cpu += cpu;
  }
}

static double psl_size(int count, MPI_Datatype type)
{
  int size = 0;
  if (type == MPI_DATATYPE_NULL || PMPI_Type_size(type, &size) != MPI_SUCCESS)
  {
    return 0.0;
  }
  return (double)count * (double)size;
}

static int psl_rank(MPI_Comm comm)
{
  int r = 0;
  PMPI_Comm_rank(comm, &r);
  return r;
}

static int psl_ranks(MPI_Comm comm)
{
  int n = 1;
  PMPI_Comm_size(comm, &n);
  return n;
}

static void psl_count(int outer, double bytes)
{
  if (outer)
  {
    psl_counter[PSL_MPI_BYTES] += bytes;
  }
}

int psl_mpi_meter_count(void)
{
  return PSL_METER_COUNT;
}

void psl_mpi_meter_read(double* out)
{
  memcpy(out, psl_counter, sizeof(psl_counter));
}

/* ---- IceT: its own work inside icetDrawFrame ---- */
typedef struct
{
  void* opaque;
} psl_icet_image; /* IceTImage: a struct of one pointer, passed and returned by value */
typedef void (*psl_draw_fn)(
  const double*, const double*, const float*, const int*, psl_icet_image);
static psl_draw_fn psl_user_draw = 0;
static double psl_callback_cpu = 0.0;

static void psl_draw_trampoline(const double* projection, const double* modelview,
  const float* background, const int* viewport, psl_icet_image result)
{
  const double c0 = psl_clock(CLOCK_THREAD_CPUTIME_ID);
  psl_in_callback = 1;
  if (psl_user_draw)
  {
    psl_user_draw(projection, modelview, background, viewport, result);
  }
  psl_in_callback = 0;
  psl_callback_cpu += psl_clock(CLOCK_THREAD_CPUTIME_ID) - c0;
}

void icetDrawCallback(psl_draw_fn fn)
{
  static void (*real)(psl_draw_fn) = 0;
  if (!real)
  {
    real = (void (*)(psl_draw_fn))dlsym(RTLD_NEXT, "icetDrawCallback");
  }
  psl_user_draw = fn;
  real(fn ? psl_draw_trampoline : 0);
}

psl_icet_image icetDrawFrame(const double* projection, const double* modelview, const float* bg)
{
  static psl_icet_image (*real)(const double*, const double*, const float*) = 0;
  if (!real)
  {
    real = (psl_icet_image(*)(const double*, const double*, const float*))dlsym(
      RTLD_NEXT, "icetDrawFrame");
  }
  psl_callback_cpu = psl_icet_mpi_cpu = 0.0;
  const double c0 = psl_clock(CLOCK_THREAD_CPUTIME_ID);
  psl_in_icet = 1;
  psl_icet_image image = real(projection, modelview, bg);
  psl_in_icet = 0;
  const double total = psl_clock(CLOCK_THREAD_CPUTIME_ID) - c0;
  psl_counter[PSL_ICET_CPU] += total - psl_callback_cpu - psl_icet_mpi_cpu;
  psl_counter[PSL_ICET_FRAMES] += 1.0;
  return image;
}

/* ---- glReadPixels, by caller ---- */
typedef unsigned int psl_glenum;
static double psl_pixel_bytes(psl_glenum format, psl_glenum type)
{
  double components = 4, size = 1;
  switch (format)
  {
    case 0x1903: /* GL_RED */
    case 0x1902: /* GL_DEPTH_COMPONENT */
    case 0x1906: /* GL_ALPHA */
      components = 1;
      break;
    case 0x8227: /* GL_RG */
      components = 2;
      break;
    case 0x1907: /* GL_RGB */
      components = 3;
      break;
    default:
      components = 4;
  }
  switch (type)
  {
    case 0x1406: /* GL_FLOAT */
    case 0x1405: /* GL_UNSIGNED_INT */
    case 0x1404: /* GL_INT */
      size = 4;
      break;
    case 0x140B: /* GL_HALF_FLOAT */
    case 0x1403: /* GL_UNSIGNED_SHORT */
      size = 2;
      break;
    default:
      size = 1;
  }
  return components * size;
}

static int psl_caller_is_paraview(const void* address)
{
  Dl_info info;
  if (!dladdr(address, &info) || !info.dli_fname)
  {
    return 0;
  }
  return strstr(info.dli_fname, "RemotingViews") != 0 || strstr(info.dli_fname, "IceT") != 0;
}

void glReadPixels(int x, int y, int w, int h, psl_glenum format, psl_glenum type, void* data)
{
  static void (*real)(int, int, int, int, psl_glenum, psl_glenum, void*) = 0;
  static void (*finish)(void) = 0;
  if (!real)
  {
    real = (void (*)(int, int, int, int, psl_glenum, psl_glenum, void*))dlsym(
      RTLD_NEXT, "glReadPixels");
    finish = (void (*)(void))dlsym(RTLD_NEXT, "glFinish");
  }
  const int icet = psl_caller_is_paraview(__builtin_return_address(0));
  if (finish)
  {
    finish();
  }
  const double c0 = psl_clock(CLOCK_PROCESS_CPUTIME_ID);
  real(x, y, w, h, format, type, data);
  const double cpu = psl_clock(CLOCK_PROCESS_CPUTIME_ID) - c0;
  const double bytes = (double)w * (double)h * psl_pixel_bytes(format, type);
  psl_counter[icet ? PSL_READ_ICET_CPU : PSL_READ_OTHER_CPU] += cpu;
  psl_counter[icet ? PSL_READ_ICET_BYTES : PSL_READ_OTHER_BYTES] += bytes;
}

/* A wrapper that only times the call. */
#define PSL_TIMED(call)                                                                          \
  psl_span s = psl_enter();                                                                      \
  int rc = call;                                                                                 \
  psl_leave(s);                                                                                  \
  return rc

/* A wrapper that times the call and counts `bytes` sent. */
#define PSL_SENDING(call, bytes)                                                                 \
  psl_span s = psl_enter();                                                                      \
  psl_count(s.outer, bytes);                                                                     \
  int rc = call;                                                                                 \
  psl_leave(s);                                                                                  \
  return rc

/* ---- point to point ---- */
int MPI_Send(const void* b, int c, MPI_Datatype t, int d, int tag, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Send(b, c, t, d, tag, comm), psl_size(c, t));
}
int MPI_Ssend(const void* b, int c, MPI_Datatype t, int d, int tag, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Ssend(b, c, t, d, tag, comm), psl_size(c, t));
}
int MPI_Rsend(const void* b, int c, MPI_Datatype t, int d, int tag, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Rsend(b, c, t, d, tag, comm), psl_size(c, t));
}
int MPI_Bsend(const void* b, int c, MPI_Datatype t, int d, int tag, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Bsend(b, c, t, d, tag, comm), psl_size(c, t));
}
int MPI_Isend(const void* b, int c, MPI_Datatype t, int d, int tag, MPI_Comm comm, MPI_Request* r)
{
  PSL_SENDING(PMPI_Isend(b, c, t, d, tag, comm, r), psl_size(c, t));
}
int MPI_Issend(const void* b, int c, MPI_Datatype t, int d, int tag, MPI_Comm comm, MPI_Request* r)
{
  PSL_SENDING(PMPI_Issend(b, c, t, d, tag, comm, r), psl_size(c, t));
}
int MPI_Recv(void* b, int c, MPI_Datatype t, int src, int tag, MPI_Comm comm, MPI_Status* st)
{
  PSL_TIMED(PMPI_Recv(b, c, t, src, tag, comm, st));
}
int MPI_Irecv(void* b, int c, MPI_Datatype t, int src, int tag, MPI_Comm comm, MPI_Request* r)
{
  PSL_TIMED(PMPI_Irecv(b, c, t, src, tag, comm, r));
}
int MPI_Sendrecv(const void* sb, int sc, MPI_Datatype st, int d, int stag, void* rb, int rc_,
  MPI_Datatype rt, int src, int rtag, MPI_Comm comm, MPI_Status* status)
{
  PSL_SENDING(PMPI_Sendrecv(sb, sc, st, d, stag, rb, rc_, rt, src, rtag, comm, status),
    psl_size(sc, st));
}
int MPI_Probe(int src, int tag, MPI_Comm comm, MPI_Status* st)
{
  PSL_TIMED(PMPI_Probe(src, tag, comm, st));
}
int MPI_Iprobe(int src, int tag, MPI_Comm comm, int* flag, MPI_Status* st)
{
  PSL_TIMED(PMPI_Iprobe(src, tag, comm, flag, st));
}

/* ---- completion ---- */
int MPI_Wait(MPI_Request* r, MPI_Status* st)
{
  PSL_TIMED(PMPI_Wait(r, st));
}
int MPI_Waitall(int n, MPI_Request* r, MPI_Status* st)
{
  PSL_TIMED(PMPI_Waitall(n, r, st));
}
int MPI_Waitany(int n, MPI_Request* r, int* i, MPI_Status* st)
{
  PSL_TIMED(PMPI_Waitany(n, r, i, st));
}
int MPI_Waitsome(int n, MPI_Request* r, int* o, int* i, MPI_Status* st)
{
  PSL_TIMED(PMPI_Waitsome(n, r, o, i, st));
}
int MPI_Test(MPI_Request* r, int* f, MPI_Status* st)
{
  PSL_TIMED(PMPI_Test(r, f, st));
}
int MPI_Testall(int n, MPI_Request* r, int* f, MPI_Status* st)
{
  PSL_TIMED(PMPI_Testall(n, r, f, st));
}
int MPI_Testany(int n, MPI_Request* r, int* i, int* f, MPI_Status* st)
{
  PSL_TIMED(PMPI_Testany(n, r, i, f, st));
}
int MPI_Testsome(int n, MPI_Request* r, int* o, int* i, MPI_Status* st)
{
  PSL_TIMED(PMPI_Testsome(n, r, o, i, st));
}

/* ---- collectives ---- */
int MPI_Barrier(MPI_Comm comm)
{
  PSL_TIMED(PMPI_Barrier(comm));
}
int MPI_Bcast(void* b, int c, MPI_Datatype t, int root, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Bcast(b, c, t, root, comm), psl_rank(comm) == root ? psl_size(c, t) : 0.0);
}
int MPI_Reduce(const void* sb, void* rb, int c, MPI_Datatype t, MPI_Op op, int root, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Reduce(sb, rb, c, t, op, root, comm), psl_size(c, t));
}
int MPI_Allreduce(const void* sb, void* rb, int c, MPI_Datatype t, MPI_Op op, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Allreduce(sb, rb, c, t, op, comm), psl_size(c, t));
}
int MPI_Scan(const void* sb, void* rb, int c, MPI_Datatype t, MPI_Op op, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Scan(sb, rb, c, t, op, comm), psl_size(c, t));
}
int MPI_Gather(const void* sb, int sc, MPI_Datatype st, void* rb, int rc_, MPI_Datatype rt,
  int root, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Gather(sb, sc, st, rb, rc_, rt, root, comm),
    psl_rank(comm) == root ? 0.0 : psl_size(sc, st));
}
int MPI_Gatherv(const void* sb, int sc, MPI_Datatype st, void* rb, const int* rcs, const int* d,
  MPI_Datatype rt, int root, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Gatherv(sb, sc, st, rb, rcs, d, rt, root, comm),
    psl_rank(comm) == root ? 0.0 : psl_size(sc, st));
}
int MPI_Allgather(
  const void* sb, int sc, MPI_Datatype st, void* rb, int rc_, MPI_Datatype rt, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Allgather(sb, sc, st, rb, rc_, rt, comm), psl_size(sc, st));
}
int MPI_Allgatherv(const void* sb, int sc, MPI_Datatype st, void* rb, const int* rcs,
  const int* d, MPI_Datatype rt, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Allgatherv(sb, sc, st, rb, rcs, d, rt, comm), psl_size(sc, st));
}

static double psl_scatter_bytes(const int* counts, int c, MPI_Datatype t, MPI_Comm comm)
{
  const int n = psl_ranks(comm), me = psl_rank(comm);
  double total = 0.0;
  for (int i = 0; i < n; ++i)
  {
    total += (i == me) ? 0.0 : psl_size(counts ? counts[i] : c, t);
  }
  return total;
}

int MPI_Scatter(const void* sb, int sc, MPI_Datatype st, void* rb, int rc_, MPI_Datatype rt,
  int root, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Scatter(sb, sc, st, rb, rc_, rt, root, comm),
    psl_rank(comm) == root ? psl_scatter_bytes(0, sc, st, comm) : 0.0);
}
int MPI_Scatterv(const void* sb, const int* scs, const int* d, MPI_Datatype st, void* rb, int rc_,
  MPI_Datatype rt, int root, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Scatterv(sb, scs, d, st, rb, rc_, rt, root, comm),
    psl_rank(comm) == root ? psl_scatter_bytes(scs, 0, st, comm) : 0.0);
}
int MPI_Alltoall(
  const void* sb, int sc, MPI_Datatype st, void* rb, int rc_, MPI_Datatype rt, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Alltoall(sb, sc, st, rb, rc_, rt, comm), psl_scatter_bytes(0, sc, st, comm));
}
int MPI_Alltoallv(const void* sb, const int* scs, const int* sd, MPI_Datatype st, void* rb,
  const int* rcs, const int* rd, MPI_Datatype rt, MPI_Comm comm)
{
  PSL_SENDING(PMPI_Alltoallv(sb, scs, sd, st, rb, rcs, rd, rt, comm),
    psl_scatter_bytes(scs, 0, st, comm));
}
