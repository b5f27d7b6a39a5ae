// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLRankTransport.h"

#include "vtkCommunicator.h"
#include "vtkMPICommunicator.h"
#include "vtkMultiProcessController.h"

#include <algorithm>
#include <chrono>
#include <thread>

namespace {
// tags of the sleeping barrier's messages: "PSL1" (in), "PSL2" (out)
constexpr int BarrierTagIn = 0x50534c31;
constexpr int BarrierTagOut = 0x50534c32;

// The root's values to every rank (nothing to do with one process).
template<typename T>
void BroadcastFromRoot(vtkMultiProcessController* controller, T* data, vtkIdType n)
{
  if (controller)
  {
    controller->Broadcast(data, n, 0);
  }
}

// Complete non-blocking requests, napping between checks instead of spinning.
void WaitAllSleeping(std::vector<vtkMPICommunicator::Request>& reqs)
{
  for (;;)
  {
    bool all = true;
    for (auto& r : reqs)
    {
      all = r.Test() && all;
    }
    if (all)
    {
      return;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
}
}

//------------------------------------------------------------------------------
void vtkPSLRankTransport::Use(vtkMultiProcessController* controller, bool sleepWhileWaiting)
{
  this->Controller = controller;
  this->SleepWhileWaiting = sleepWhileWaiting;
  this->Size = controller ? std::max(1, controller->GetNumberOfProcesses()) : 1;
  this->Rank = controller && this->Size > 1 ? controller->GetLocalProcessId() : 0;
  this->Communicator =
    controller ? vtkMPICommunicator::SafeDownCast(controller->GetCommunicator()) : nullptr;
  if (this->Size <= 1)
  {
    this->Controller = nullptr; // one process: every call is local
    this->Communicator = nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkPSLRankTransport::WaitForAll()
{
  // A barrier made of non-blocking messages and short sleeps, entered just before a collective:
  // ranks that arrive early sleep instead of spinning in MPI, and the collective then finds
  // everyone there.
  vtkMPICommunicator* comm = this->Communicator;
  if (!comm || !this->SleepWhileWaiting)
  {
    return;
  }
  const int n = this->Size;
  int token = 1;
  std::vector<int> in(n, 0);
  if (this->Rank == 0)
  {
    std::vector<vtkMPICommunicator::Request> reqs(n - 1);
    for (int r = 1; r < n; ++r)
    {
      comm->NoBlockReceive(&in[r], 1, r, BarrierTagIn, reqs[r - 1]);
    }
    WaitAllSleeping(reqs);
    std::vector<vtkMPICommunicator::Request> out(n - 1);
    for (int r = 1; r < n; ++r)
    {
      comm->NoBlockSend(&token, 1, r, BarrierTagOut, out[r - 1]);
    }
    WaitAllSleeping(out);
  }
  else
  {
    std::vector<vtkMPICommunicator::Request> reqs(2);
    comm->NoBlockSend(&token, 1, 0, BarrierTagIn, reqs[0]);
    comm->NoBlockReceive(&in[0], 1, 0, BarrierTagOut, reqs[1]);
    WaitAllSleeping(reqs);
  }
}

//------------------------------------------------------------------------------
void vtkPSLRankTransport::Broadcast(double* data, vtkIdType n)
{
  BroadcastFromRoot(this->Controller, data, n);
}
void vtkPSLRankTransport::Broadcast(float* data, vtkIdType n)
{
  BroadcastFromRoot(this->Controller, data, n);
}
void vtkPSLRankTransport::Broadcast(int* data, vtkIdType n)
{
  BroadcastFromRoot(this->Controller, data, n);
}
void vtkPSLRankTransport::Broadcast(vtkIdType* data, vtkIdType n)
{
  BroadcastFromRoot(this->Controller, data, n);
}
void vtkPSLRankTransport::Broadcast(char* data, vtkIdType n)
{
  BroadcastFromRoot(this->Controller, data, n);
}
void vtkPSLRankTransport::Broadcast(unsigned char* data, vtkIdType n)
{
  BroadcastFromRoot(this->Controller, data, n);
}

//------------------------------------------------------------------------------
void vtkPSLRankTransport::SumToAll(const unsigned long long* in, unsigned long long* out, int n)
{
  if (this->Controller)
  {
    this->Controller->AllReduce(in, out, n, vtkCommunicator::SUM_OP);
  }
  else
  {
    std::copy(in, in + n, out);
  }
}

//------------------------------------------------------------------------------
void vtkPSLRankTransport::SumToRoot(const double* in, double* out, int n)
{
  if (this->Controller)
  {
    this->Controller->Reduce(in, out, n, vtkCommunicator::SUM_OP, 0);
  }
  else
  {
    std::copy(in, in + n, out);
  }
}

//------------------------------------------------------------------------------
bool vtkPSLRankTransport::AnyRank(bool flag)
{
  int in = flag ? 1 : 0, out = in;
  if (this->Controller)
  {
    this->Controller->AllReduce(&in, &out, 1, vtkCommunicator::MAX_OP);
  }
  return out != 0;
}

//------------------------------------------------------------------------------
void vtkPSLRankTransport::GatherToRoot(const std::vector<std::uint8_t>& mine,
  std::vector<std::uint8_t>& all, std::vector<vtkIdType>& sizes, std::vector<vtkIdType>& offsets)
{
  const bool root = this->Rank == 0;
  const int n = this->Size;
  vtkIdType mySize = static_cast<vtkIdType>(mine.size());
  sizes.assign(root ? n : 0, 0);
  offsets.assign(root ? n : 0, 0);
  if (!this->Controller)
  {
    sizes[0] = mySize;
    all = mine;
    return;
  }
  vtkIdType unused = 0;
  this->Controller->Gather(&mySize, root ? sizes.data() : &unused, 1, 0);
  if (root)
  {
    vtkIdType total = 0;
    for (int r = 0; r < n; ++r)
    {
      offsets[r] = total;
      total += sizes[r];
    }
    all.resize(static_cast<std::size_t>(std::max<vtkIdType>(total, 1)));
  }
  std::uint8_t dummy = 0;
  vtkIdType none[1] = { 0 }; // (the other ranks' counts and offsets are not read)
  this->Controller->GatherV(mine.empty() ? &dummy : const_cast<std::uint8_t*>(mine.data()),
    root ? all.data() : nullptr, mySize, root ? sizes.data() : none, root ? offsets.data() : none,
    0);
}

//------------------------------------------------------------------------------
void vtkPSLRankTransport::AllGather(const vtkIdType* mine, vtkIdType* all, vtkIdType n)
{
  if (this->Controller)
  {
    this->Controller->AllGather(mine, all, n);
  }
  else
  {
    std::copy(mine, mine + n, all);
  }
}

//------------------------------------------------------------------------------
void vtkPSLRankTransport::AllGatherVariable(const std::vector<double>& mine,
  std::vector<double>& all, std::vector<vtkIdType>& counts, std::vector<vtkIdType>& offsets)
{
  const int n = this->Size;
  vtkIdType myCount = static_cast<vtkIdType>(mine.size());
  counts.assign(n, 0);
  offsets.assign(n, 0);
  this->AllGather(&myCount, counts.data(), 1);
  vtkIdType total = 0;
  for (int r = 0; r < n; ++r)
  {
    offsets[r] = total;
    total += counts[r];
  }
  all.resize(static_cast<std::size_t>(std::max<vtkIdType>(total, 1)));
  if (!this->Controller)
  {
    std::copy(mine.begin(), mine.end(), all.begin());
    return;
  }
  double dummy = 0;
  this->Controller->AllGatherV(mine.empty() ? &dummy : const_cast<double*>(mine.data()), all.data(),
    myCount, counts.data(), offsets.data());
}

//------------------------------------------------------------------------------
void vtkPSLRankTransport::Exchange(
  const std::vector<Receive>& receives, const std::vector<Send>& sends, int tag)
{
  vtkMPICommunicator* comm = this->Communicator;
  if (!comm)
  {
    return;
  }
  std::vector<vtkMPICommunicator::Request> reqs(receives.size() + sends.size());
  std::size_t k = 0;
  for (const Receive& t : receives)
  {
    comm->NoBlockReceive(
      static_cast<char*>(t.Data), static_cast<int>(t.Bytes), t.Peer, tag, reqs[k++]);
  }
  for (const Send& t : sends)
  {
    comm->NoBlockSend(
      static_cast<const char*>(t.Data), static_cast<int>(t.Bytes), t.Peer, tag, reqs[k++]);
  }
  WaitAllSleeping(reqs);
}
