// SPDX-License-Identifier: BSD-3-Clause
/**
 * Link replay for the benchmarks: after a frame, every non-root rank sends the root again as many
 * bytes as it sent in that frame's stripe gather, and the root times the transfer alone, from the
 * first rank's send to the last message's arrival. In the frame itself the gather overlaps the
 * root's own work, so its duration is not the link's; the replay measures the link with the
 * frame's traffic.
 *
 * Every wait polls with a short sleep instead of MPI's busy wait: with more ranks than cores, a
 * spinning rank takes the core from the one whose message it waits for, and the scheduler's time
 * slices (milliseconds) would be measured instead of the link. The ranks share one kernel
 * (simulated hosts are network namespaces), so CLOCK_MONOTONIC is the same clock on every rank
 * and the root can subtract a sender's start time from its own arrival time.
 */
#ifndef PSLLinkReplay_h
#define PSLLinkReplay_h

#include <vector>

class vtkMultiProcessController;

namespace psltest {
struct LinkReplayResult
{
  double Seconds = 0; ///< root only: first send to last arrival
  double Bytes = 0;   ///< root only: the bytes replayed
};

/**
 * Collective over `ctrl`'s ranks. `bytesPerRank` (size = ranks, entry 0 ignored) is read on the
 * root and broadcast. A rank with 0 bytes takes part in the synchronisation only.
 */
LinkReplayResult ReplayLink(
  vtkMultiProcessController* ctrl, const std::vector<double>& bytesPerRank);
}

#endif
