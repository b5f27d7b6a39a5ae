// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLFrameReport
 * @brief   What the last frame of a vtkParallelSurfaceLICPass did.
 *
 * The pass rewrites its report at the end of every Render()
 * (vtkParallelSurfaceLICPass::GetLastFrame()). The stage plan says which stages ran or were
 * skipped and why; the error and the warnings are the same on every rank of a parallel frame;
 * the per-rank statistics are the root's. Stage times are only the time to submit the work
 * unless the pass's MeasureStageTimes is on. C++ code reads the whole record at once
 * (GetRecord()); wrapped languages use the getters.
 */
#ifndef vtkPSLFrameReport_h
#define vtkPSLFrameReport_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkObject.h"

#include <map>    // for std::map
#include <string> // for std::string
#include <vector> // for std::vector

class vtkIntArray;

/// One rank's part of the last parallel frame, as the root received it.
struct vtkPSLRankStatistics
{
  int OwnRows[2] = { 0, 0 };                     ///< rows it shaded [begin, end), 0 at the bottom
  int ProjectedRows[2] = { 0, 0 };               ///< rows it projected (with the buffer zones)
  std::map<std::string, double> StageSeconds;    ///< wall seconds per stage
  std::map<std::string, double> StageCPUSeconds; ///< process CPU seconds per stage
  double WorkSeconds = 0;        ///< its CPU seconds before the gather (what balancing equalises)
  double BytesReceived = 0;      ///< its stripe as the root received it
  double RawBytes = 0;           ///< its stripe's raw RGBA8 + depth size
  double BrickBytes = 0;         ///< the projected-field pieces it sent (bricks, pieces)
  double VolumeTextureBytes = 0; ///< the vector field it holds, on the GPU
  double VolumeHostBytes = 0;    ///< ... and in host memory
  double PeakRSSBytes = 0;       ///< its peak resident set size
};

/// The last frame, as one record.
struct vtkPSLFrameRecord
{
  std::string StagePlan;                          ///< one line per stage (psl::StagePlan::Text)
  std::map<std::string, std::string> StageStatus; ///< "ran", "skipped", "failed" or "note"
  std::map<std::string, double> StageSeconds;     ///< this rank's wall seconds per stage
  std::map<std::string, double> StageCPUSeconds;  ///< ... and process CPU seconds
  std::string Error;                              ///< the frame's error (empty when none)
  std::string Warning;                            ///< its input warnings, one per line
  double ContrastRange[2] = { 0.0, 1.0 };         ///< the LIC stretch applied (lo, hi)
  std::vector<int> StripeBoundaries;              ///< ranks + 1 rows; empty after a 1-rank frame
  double BytesSent = 0;                           ///< this rank's stripe, as sent to the root
  std::vector<vtkPSLRankStatistics> Ranks;        ///< the root's statistics of every rank
};

class PSLRENDERPASSES_EXPORT vtkPSLFrameReport : public vtkObject
{
public:
  static vtkPSLFrameReport* New();
  vtkTypeMacro(vtkPSLFrameReport, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The stage plan as text, and the status of one of its stages ("ran", "skipped", "failed",
   * "note"; nullptr when the plan has no such stage: "projection", "lic", "shade", "colors",
   * "contrast", "readback", "composite", "bricking", "balance", "stripe", "fallback", ...).
   */
  const char* GetStagePlan();
  const char* GetStageStatus(const char* stage);
  ///@}

  ///@{
  /// A stage's wall and process CPU seconds on this rank (0 for a stage that did not run).
  double GetStageTime(const char* stage);
  double GetStageCPUTime(const char* stage);
  ///@}

  ///@{
  /// The frame's error (empty when none) and its input warnings, the same on every rank.
  const char* GetError();
  const char* GetWarning();
  ///@}

  ///@{
  /// The LIC contrast range applied (lo, hi; (0, 1) when none) and the stripe boundaries.
  void GetContrastRange(double range[2]);
  void GetStripeBoundaries(vtkIntArray* out);
  ///@}

  /// The ranks of the last parallel frame whose statistics this rank has (the root: all; else 0).
  int GetNumberOfRanks();

  ///@{
  /// The whole record (C++). The pass sets it at the end of each frame.
  const vtkPSLFrameRecord& GetRecord() const { return this->Record; }
  void SetRecord(const vtkPSLFrameRecord& record);
  ///@}

protected:
  vtkPSLFrameReport() = default;
  ~vtkPSLFrameReport() override = default;

  vtkPSLFrameRecord Record;

private:
  vtkPSLFrameReport(const vtkPSLFrameReport&) = delete;
  void operator=(const vtkPSLFrameReport&) = delete;
};

#endif
