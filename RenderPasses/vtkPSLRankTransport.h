// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLRankTransport
 * @brief   The MPI calls of a parallel surface-LIC frame: the collectives and point-to-point
 *          transfers that vtkPSLStripeCompositer's stripe protocol is made of.
 *
 * The stripe compositer decides what travels, when, and what it means (the frame header, the
 * stripe plan, the stripes, the reports, the status); this class only moves values between the
 * ranks of its controller, so every MPI call of a frame is in vtkPSLRankTransport.cxx. Rank 0 is
 * the root of every rooted call.
 *
 * Every call is collective over the controller's ranks unless marked otherwise, and each rank
 * must make the same calls in the same order. With no controller or one process every call
 * completes locally: broadcasts and gathers keep the local values, sums are the local values.
 * Point-to-point transfers need an MPI communicator; with another kind of controller they move
 * nothing (the stripe plans then have no peers).
 *
 * WaitForAll() is the sleeping barrier entered before a collective when SleepWhileWaiting is on
 * (ranks that arrive early nap instead of spinning in MPI); point-to-point transfers always
 * complete by polling with short naps.
 *
 * Module-private (not installed): the pass and its compositer are the only users.
 */
#ifndef vtkPSLRankTransport_h
#define vtkPSLRankTransport_h

#include "vtkType.h" // for vtkIdType

#include <cstddef> // for std::size_t
#include <cstdint> // for std::uint8_t
#include <vector>  // for std::vector

class vtkMPICommunicator;
class vtkMultiProcessController;

class vtkPSLRankTransport
{
public:
  /// Not collective. The controller to use (may be null: one process) and the waiting mode.
  void Use(vtkMultiProcessController* controller, bool sleepWhileWaiting);

  ///@{
  /// Not collective. This rank, the number of ranks (1 without a controller).
  int GetRank() const { return this->Rank; }
  int GetSize() const { return this->Size; }
  ///@}

  /// The sleeping barrier (only with SleepWhileWaiting; otherwise returns at once).
  void WaitForAll();

  ///@{
  /// The root's n values to every rank.
  void Broadcast(double* data, vtkIdType n);
  void Broadcast(float* data, vtkIdType n);
  void Broadcast(int* data, vtkIdType n);
  void Broadcast(vtkIdType* data, vtkIdType n);
  void Broadcast(char* data, vtkIdType n);
  void Broadcast(unsigned char* data, vtkIdType n);
  ///@}

  /// The sums over the ranks of n counts, to every rank (`in` and `out` may not overlap).
  void SumToAll(const unsigned long long* in, unsigned long long* out, int n);

  /// The sums over the ranks of n values, to the root's `out` (`out` is unused elsewhere).
  void SumToRoot(const double* in, double* out, int n);

  /// True on every rank when `flag` is true on any rank.
  bool AnyRank(bool flag);

  /**
   * Every rank's bytes to the root: on the root `all` holds them in rank order, rank r's at
   * offsets[r] with sizes[r] bytes (sizes and offsets are resized to the number of ranks there,
   * left empty elsewhere).
   */
  void GatherToRoot(const std::vector<std::uint8_t>& mine, std::vector<std::uint8_t>& all,
    std::vector<vtkIdType>& sizes, std::vector<vtkIdType>& offsets);

  /// n values from every rank to every rank: `all` gets n * GetSize() values in rank order.
  void AllGather(const vtkIdType* mine, vtkIdType* all, vtkIdType n);

  /**
   * Every rank's values (of any count) to every rank: `all` holds them in rank order, rank r's at
   * offsets[r] with counts[r] values.
   */
  void AllGatherVariable(const std::vector<double>& mine, std::vector<double>& all,
    std::vector<vtkIdType>& counts, std::vector<vtkIdType>& offsets);

  ///@{
  /// One point-to-point transfer: `Bytes` bytes into or from `Data`, from or to rank `Peer`.
  struct Receive
  {
    int Peer;
    void* Data;
    std::size_t Bytes;
  };
  struct Send
  {
    int Peer;
    const void* Data;
    std::size_t Bytes;
  };
  ///@}

  /**
   * Not collective: point to point between the ranks named. Posts every receive, then every send
   * (with `tag`), and returns when all have completed. Each send must have its matching receive
   * on its peer, with the same tag and size.
   */
  void Exchange(const std::vector<Receive>& receives, const std::vector<Send>& sends, int tag);

private:
  vtkMultiProcessController* Controller = nullptr;
  vtkMPICommunicator* Communicator = nullptr; // null: no point-to-point transfers
  bool SleepWhileWaiting = false;
  int Rank = 0;
  int Size = 1;
};

#endif
