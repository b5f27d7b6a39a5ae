// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_rank_report.h
 * @brief What each rank tells the root about its part of a parallel frame, and its binary form.
 *
 * Every rank sends one report with its stripe to the root (vtkPSLStripeCompositer::
 * GatherStripes()). The root reads the stage times for load balancing and for the per-rank
 * statistics (vtkPSLFrameReport's vtkPSLRankStatistics), the errors for the frame's status
 * and the warnings for the user.
 *
 * Wire format (little-endian): "PSLR", a format version (u32), then the fields in declaration
 * order: integers as u32/i32, doubles as IEEE-754 binary64, strings as a u32 length and bytes,
 * maps and lists as a u32 count and their items. Deserialize() checks every length against the
 * buffer and caps counts, so a truncated or corrupted report is rejected, never read past its end.
 */
#ifndef psl_rank_report_h
#define psl_rank_report_h

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace psl {
struct RankReport
{
  int Rank = 0;
  int OwnBegin = 0, OwnEnd = 0;            ///< the rows this rank shaded
  int ProjBegin = 0, ProjEnd = 0;          ///< the rows it projected (with the buffer zones)
  std::map<std::string, double> CpuTimes;  ///< process CPU seconds per stage
  std::map<std::string, double> WallTimes; ///< wall seconds per stage
  std::vector<int> Profile; ///< covered pixels per owned row (time-based balancing), or empty
  double BrickBytes = 0;    ///< bytes of projected-field pieces it sent
  double VolumeTextureBytes = 0, VolumeHostBytes = 0; ///< the vector field it holds
  double PeakRSSBytes = 0;                            ///< its peak resident set size
  std::string Error;            ///< its failure this frame ("" when none; "; " between several)
  bool ErrorEverywhere = false; ///< the failure leaves pieces missing from every stripe
  std::vector<std::string> Warnings; ///< its problems with the frame's input
  int LICProps = 0;                  ///< LIC props drawn with LIC
  int EmptyLICProps = 0;             ///< visible LIC props whose surface is empty here

  /// Add a failure to Error.
  void AddError(const std::string& what);

  /// The binary form (see the file description).
  std::vector<std::uint8_t> Serialize() const;

  /// Read a report; false (with `error`) for a truncated, corrupted or unknown-version buffer.
  static bool Deserialize(
    const std::uint8_t* data, std::size_t size, RankReport& out, std::string& error);
};
}

#endif
