// SPDX-License-Identifier: BSD-3-Clause
#include "LinkReplay.h"

#include "vtkMPI.h"
#include "vtkMPICommunicator.h"
#include "vtkMultiProcessController.h"

#include <sched.h>
#include <sys/prctl.h>

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <iostream>

namespace psltest {
namespace {
double Now()
{
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Real-time priority (SCHED_FIFO 1) while the object lives. The simulated hosts share the
// machine's cores: a rank that has just computed has used up its fair share, and when it wakes
// from a poll's sleep the scheduler may let another rank finish its time slice first
// (milliseconds), which would be measured as link time. On separate hosts every rank has its own
// core; the priority stands in for that. Without the privilege the replay runs unprioritised and
// says so once.
struct RealTimeScope
{
  bool On = false;
  RealTimeScope()
  {
    sched_param sp{};
    sp.sched_priority = 1;
    On = sched_setscheduler(0, SCHED_FIFO, &sp) == 0;
    static bool warned = false;
    if (!On && !warned)
    {
      warned = true;
      std::cerr << "link replay: no real-time priority (not root?): the link times include the "
                   "scheduler's time slices\n";
    }
  }
  ~RealTimeScope()
  {
    if (On)
    {
      sched_param sp{};
      sched_setscheduler(0, SCHED_OTHER, &sp);
    }
  }
};

// Tests the requests every `pauseNs`, sleeping in between; returns the time the last one
// completed. The root's receives poll every 5 us (their completion is the measurement), the
// senders together as often (each every 5 us times the number of senders: a sender needs progress
// calls to push its message into the socket), the synchronisation every 50 us: on the shared cores
// many ranks polling faster would leave no time for the kernel to move the packets and run into
// the real-time throttling.
double PollAll(std::vector<MPI_Request>& reqs, long pauseNs = 50000)
{
  double last = Now();
  int done = 0;
  while (!done)
  {
    MPI_Testall(static_cast<int>(reqs.size()), reqs.data(), &done, MPI_STATUSES_IGNORE);
    last = Now();
    if (!done)
    {
      const timespec pause = { 0, pauseNs };
      nanosleep(&pause, nullptr);
    }
  }
  return last;
}
}

LinkReplayResult ReplayLink(
  vtkMultiProcessController* ctrl, const std::vector<double>& bytesPerRank)
{
  prctl(PR_SET_TIMERSLACK, 1UL); // the sleeps stay short (the default slack is 50 us)
  RealTimeScope realTime;
  auto* comm = vtkMPICommunicator::SafeDownCast(ctrl->GetCommunicator());
  MPI_Comm c = *comm->GetMPIComm()->GetHandle();
  const int rank = ctrl->GetLocalProcessId();
  const int n = ctrl->GetNumberOfProcesses();
  std::vector<double> bytes(bytesPerRank);
  bytes.resize(n, 0.0);
  std::vector<MPI_Request> sync(1);
  MPI_Ibcast(bytes.data(), n, MPI_DOUBLE, 0, c, &sync[0]);
  PollAll(sync);
  std::vector<std::vector<std::uint8_t>> buffers;
  std::vector<MPI_Request> reqs;
  if (rank == 0)
  {
    for (int r = 1; r < n; ++r)
    {
      if (bytes[r] > 0)
      {
        buffers.emplace_back(static_cast<std::size_t>(bytes[r]));
        reqs.emplace_back();
        MPI_Irecv(buffers.back().data(), static_cast<int>(buffers.back().size()), MPI_BYTE, r, 77,
          c, &reqs.back());
      }
    }
  }
  else
  {
    buffers.emplace_back(static_cast<std::size_t>(bytes[rank]), std::uint8_t(rank));
  }
  // the root's receives are posted before any rank sends
  MPI_Ibarrier(c, &sync[0]);
  PollAll(sync);
  double start = 0;
  double arrival = 0;
  if (rank == 0)
  {
    arrival = PollAll(reqs, 5000);
  }
  else if (bytes[rank] > 0)
  {
    start = Now();
    reqs.emplace_back();
    MPI_Isend(
      buffers[0].data(), static_cast<int>(buffers[0].size()), MPI_BYTE, 0, 77, c, &reqs.back());
    PollAll(reqs, 5000L * (n - 1));
  }
  std::vector<double> starts(n, 0.0);
  MPI_Igather(&start, 1, MPI_DOUBLE, starts.data(), 1, MPI_DOUBLE, 0, c, &sync[0]);
  PollAll(sync);
  LinkReplayResult res;
  if (rank == 0)
  {
    double first = arrival;
    for (int r = 1; r < n; ++r)
    {
      if (bytes[r] > 0)
      {
        first = std::min(first, starts[r]);
        res.Bytes += bytes[r];
      }
    }
    res.Seconds = arrival - first;
  }
  return res;
}
}
