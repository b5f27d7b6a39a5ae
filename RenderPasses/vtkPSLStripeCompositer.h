// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLStripeCompositer
 * @brief   The parallel frame of surface LIC: sort-first stripes with buffer zones, sort-last
 *          compositing of projected-field pieces, and dynamic stripe load balancing.
 *
 * Every collective of a parallel surface-LIC frame is a call of this class (the render pass makes
 * none), so that "every rank reaches every collective, on every path" can be read here; the MPI
 * calls themselves are its transport's (vtkPSLRankTransport, module-private), the stripe encoding
 * and assembly are core classes (psl_tile_codec.h, psl_stripe_image.h) and the balancing
 * decisions psl::StripeBalancing's. A frame, in the order the pass calls it (all collective
 * unless marked root):
 *
 * 1. BeginFrame(): the root's viewport, camera and settings to every rank.
 * 2. PlanStripes(): the stripe boundaries (static, time based from the last frame's stage times,
 *    or pixel counting: the covered pixels per row of a down-sampled render, counted by the root
 *    or summed over the ranks), this rank's own rows and its projected rows (own rows and buffer
 *    zones).
 * 3. Sort-last (bricked vector fields, distributed surfaces): ShareBricks() gives every rank the
 *    list of bricks; ExchangeField() sends each stripe the covered pixels of this rank's projected
 *    field that fall in its projected rows, and depth-composites what this rank receives.
 * 4. AllReduceHistogram(): the global contrast histograms (one per stretch; JoinReductions() joins
 *    the ones a failed or empty rank did not reach). With the enhanced LIC the frame's first one
 *    also exchanges the first pass's halo rows with the ranks that own them (point to point,
 *    psl::PlanHalo()), so that no rank computes its neighbours' rows.
 * 5. GatherStripes(): the shaded stripes and every rank's report (psl::RankReport) to the root.
 * 6. FinishFrame() (root): the per-rank statistics, the frame's status and failed rows, and the
 *    balancers' update for the next frame.
 * 7. BroadcastStatus(): the status, the warnings and the failed rows to every rank.
 *
 * Waits before collectives can sleep instead of spinning (SetSleepWhileWaiting(), for
 * oversubscribed hosts).
 *
 * Each rank owns a horizontal stripe of rows [B[r], B[r+1]) of a W x H image (row 0 at the
 * bottom). GatherStripes() is collective: every rank encodes the covered pixels of its stripe
 * (RGBA8 and depth; a pixel is covered when its depth is < 1) and the root receives them all and
 * places each at its row offset into a full-size RGBA8 + depth image (uncovered: depth 1).
 *
 * Compression (CompressStripes, default on): background pixels are skipped (a run-length coverage
 * mask) and the remaining RGBA8 + depth values are LZ4 compressed, with a checksum over the whole
 * message (psl_tile_codec.h). Off: the stripe travels raw, 8 bytes per pixel. The root validates
 * every message it receives (a corrupted or truncated stripe is reported, never trusted).
 *
 * Besides the pixels, each rank sends its report (stage times, bytes, errors, warnings; binary,
 * psl_rank_report.h); the root gets them all with GetReport(). A rank that failed locally still
 * calls GatherStripes() (with an empty stripe and its error in the report), so no rank waits for
 * ever.
 *
 * With one process GatherStripes() only copies the local stripe: no encoding, no messages.
 *
 * Why not only vtkCompositer's interface: vtkCompositer::CompositeBuffer() takes full-size colour
 * and depth buffers on every rank and depth-composites them (sort-last). Stripes have different
 * heights and offsets on every rank and need no depth test between them, so the native entry point
 * is GatherStripes(), which sends only the owned rows. CompositeBuffer() is implemented on top of
 * it for code written against vtkCompositer: it sends the rows given by SetStripeBoundaries() from
 * each rank's full-size buffers and leaves the assembled image in the root's buffers.
 */
#ifndef vtkPSLStripeCompositer_h
#define vtkPSLStripeCompositer_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkCompositer.h"
#include "vtkLogger.h"         // for vtkLogger::Verbosity
#include "vtkPSLFrameReport.h" // for vtkPSLRankStatistics

#include <cstdint>    // for std::uint8_t
#include <functional> // for std::function
#include <iosfwd>     // for std::ostream
#include <map>        // for std::map
#include <memory>     // for std::unique_ptr
#include <string>     // for std::string
#include <vector>     // for std::vector

class vtkCamera;
class vtkPSLRankTransport;
namespace psl {
class StagePlan;
struct BrickGrid;
struct HaloRows;
struct ProjectedField;
struct RankReport;
struct RowRange;
}

class PSLRENDERPASSES_EXPORT vtkPSLStripeCompositer : public vtkCompositer
{
public:
  static vtkPSLStripeCompositer* New();
  vtkTypeMacro(vtkPSLStripeCompositer, vtkCompositer);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Compress stripes before they travel (skip background pixels, then LZ4). Default on.
   */
  vtkSetMacro(CompressStripes, bool);
  vtkGetMacro(CompressStripes, bool);
  vtkBooleanMacro(CompressStripes, bool);
  ///@}

  /**
   * Collective. Send rows [rowBegin, rowEnd) of a width x height image: `rgba` has
   * 4 * width * (rowEnd - rowBegin) bytes and `depth` width * (rowEnd - rowBegin) floats (both may
   * be null for an empty stripe). `report` is delivered to the root as is. Returns false on the
   * root if any stripe could not be used; the image is assembled from the others.
   */
  bool GatherStripes(int width, int height, int rowBegin, int rowEnd, const unsigned char* rgba,
    const float* depth, psl::RankReport& report);

  /**
   * Sleep between checks while waiting for the other ranks before a collective (instead of MPI's
   * busy wait). Set per frame by the pass. Default off.
   */
  vtkSetMacro(SleepWhileWaiting, bool);

  /// Stripe load balancing (the values of vtkParallelSurfaceLICPass::LoadBalancing).
  enum Balancing
  {
    STATIC = 0,
    TIME_BASED = 1,
    PIXEL_COUNTING = 2
  };

  /**
   * Collective, first of a frame. The root's viewport (width x height), camera and `settings`
   * (psl::FrameSettings values) reach every rank: the others' camera is set to the root's, and
   * their `settings` replaced (`settingsDiffered` says whether they differed). Returns the
   * root's viewport in width and height. With time-based balancing the root's plan for this
   * frame travels along.
   */
  void BeginFrame(vtkCamera* camera, int& width, int& height, std::vector<double>& settings,
    int balancing, bool& settingsDiffered);

  /// What PlanStripes() needs to know.
  struct StripeRequest
  {
    int Balancing = STATIC;
    bool Distributed = false; ///< every rank holds its own pieces of the surfaces
    int Width = 0, Height = 0;
    int MinimumHeight = 1;
    int PixelCountFactor = 4;
    double TimeBalanceDamping = 0.5;
    int ZoneRows = 0; ///< the LIC's buffer zone (psl::LICMargins::Zone), aligned to blocks here
    int HaloRows = 0; ///< the enhanced LIC's halo (psl::LICMargins::Halo), 0: no exchange
  };

  /**
   * Pixel counting's count: the covered pixels of each of the ch rows of a cw x ch grid over the
   * viewport into `rows`, how they were rasterised into `method`; false with `error` set if it
   * failed.
   */
  using CountFunction = std::function<bool(
    int cw, int ch, std::vector<double>& rows, std::string& method, std::string& error)>;

  /**
   * Collective. The frame's stripes: boundaries, this rank's own and projected rows and the
   * buffer zone's height (GetBoundaries(), GetOwnRows(), GetProjectedRows(), GetZone()). Pixel
   * counting calls `count` (on the root, or on every rank with distributed surfaces, while `error`
   * is empty); a failed count counts nothing. The plan's lines go to `plan`.
   */
  void PlanStripes(const StripeRequest& request, const CountFunction& count, std::string& error,
    psl::StagePlan& plan);

  ///@{
  /// The stripe plan of the last PlanStripes().
  const std::vector<int>& GetBoundaries() const { return this->Boundaries; }
  const psl::RowRange& GetOwnRows() const;
  const psl::RowRange& GetProjectedRows() const;
  int GetZone() const { return this->Zone; }
  ///@}

  /**
   * Collective. Every rank's bricks (12 values each: extent, origin, spacing) to every rank, as
   * grids in rank order; `firstMine` is the index of this rank's first.
   */
  void ShareBricks(
    const std::vector<double>& mine, std::vector<psl::BrickGrid>& grids, std::size_t& firstMine);

  /**
   * Collective. The sort-last exchange of a projected field: `field` holds this rank's projection
   * of rows `reach` (when `projected`); one piece goes to every stripe whose projected rows it
   * reaches (covered rows only, encoded), and the pieces this rank receives are depth-composited
   * into `field`, now holding this rank's projected rows. Rejected pieces are reported in
   * `error`. Returns the pieces composited; GetLastPieceBytesSent(), GetLastPixelsTaken().
   */
  int ExchangeField(psl::ProjectedField& field, const psl::RowRange& reach, bool projected,
    int width, std::string& error);
  vtkGetMacro(LastPieceBytesSent, double);
  vtkGetMacro(LastPixelsTaken, double);
  ///@{
  /// The last ExchangeField()'s process CPU seconds packing the pieces, and wall and CPU seconds
  /// waiting for them.
  vtkGetMacro(LastPackCPUTime, double);
  vtkGetMacro(LastWaitTime, double);
  vtkGetMacro(LastWaitCPUTime, double);
  ///@}

  /**
   * Collective. Sum n histogram counts over the ranks (one contrast stretch). Each call is
   * counted; JoinReductions(expected, n) makes the calls this rank has not made of the `expected`
   * of the frame, with no data. When the stripe plan has a halo (StripeRequest::HaloRows), the
   * frame's first call also sends `halo->Own`'s rows that other ranks' halos hold and fills
   * `halo->Received` and `halo->Data` (a rank without first-pass values, `halo` or its Own null,
   * sends rows of -1, the LIC's "uncovered").
   */
  void AllReduceHistogram(unsigned long long* counts, int n, psl::HaloRows* halo = nullptr);
  void JoinReductions(int expected, int n);

  /// What the root knows of its own part of the frame (FinishFrame()).
  struct RootOutcome
  {
    std::string Error;            ///< the root's failure
    bool ErrorEverywhere = false; ///< ... in the exchange: pieces missing in every stripe
    std::string CompositeError;   ///< drawing the assembled stripes failed
    bool Gathered = true;         ///< GatherStripes() returned true
    std::map<std::string, double> CpuTimes, WallTimes; ///< the root's composite stage
  };

  /**
   * Root, after GatherStripes(). Reads every rank's report into the per-rank statistics
   * (GetRankStats()), makes the frame's status (one line per failed rank), the warnings (one line
   * per warning, with its rank) and the failed rows (pairs of begin, end; the whole image where a
   * failure reaches every stripe), and updates the balancers for the next frame.
   */
  void FinishFrame(const RootOutcome& root, std::string& status, std::string& warnings,
    std::vector<int>& failedRows);

  /**
   * Collective. The root's status, warnings and failed rows to every rank, whole (lengths first;
   * a text over 1 MiB is cut with a note of how much was left out).
   */
  void BroadcastStatus(std::string& status, std::string& warnings, std::vector<int>& failedRows);

  /**
   * Collective. The root's image of w x h pixels (RGBA8 and depth) to every rank, when the root's
   * `share` is true (a header first: every rank follows the root's choice and size). Returns
   * whether an image was shared; the other ranks' `share`, `w`, `h` become the root's.
   */
  bool BroadcastImage(
    bool& share, int& w, int& h, std::vector<unsigned char>& rgba, std::vector<float>& depth);

  /// Collective. True on every rank when `flag` is true on any rank.
  bool AnyRank(bool flag);

  /**
   * The vtkLogger verbosity at which every collective of a frame logs its entry ("frame N:
   * GatherStripes", ...), so that a hung run shows where each rank waits: 5, below ParaView's
   * categories (TRACE). For example, in every process,
   * `vtkLogger::LogToFile(path, vtkLogger::APPEND, vtkLogger::VERBOSITY_5)`.
   */
  static constexpr vtkLogger::Verbosity CollectiveLogVerbosity = vtkLogger::VERBOSITY_5;

  /// Root: every rank's statistics of the last FinishFrame() (empty on the other ranks).
  const std::vector<vtkPSLRankStatistics>& GetRankStats() const { return this->RankStats; }

  ///@{
  /**
   * Root only, after GatherStripes(): the assembled image (4 bytes per pixel RGBA8, and depth; 1
   * where no rank covered the pixel), the range of rows that received any covered pixel
   * [GetAssembledRowBegin(), GetAssembledRowEnd()), each rank's report, the errors. Only the
   * rows in that range are valid (the others may hold an older frame).
   */
  const std::vector<unsigned char>& GetAssembledRGBA() const;
  const std::vector<float>& GetAssembledDepth() const;
  int GetAssembledRowBegin() const;
  int GetAssembledRowEnd() const;
  /// Columns [begin, end) that hold covered pixels from the other ranks' stripes.
  int GetAssembledColumnBegin() const;
  int GetAssembledColumnEnd() const;
  /// Per row: its first and one past its last covered column (0, 0 when it has none).
  const std::vector<int>& GetAssembledRowSpans() const;
  const psl::RankReport& GetReport(int rank) const;
  ///@}

  ///@{
  /**
   * Traffic of the last GatherStripes(): bytes this rank sent (message size, 0 on the root and
   * with one process), the bytes its stripe would take raw (8 per pixel), the time spent encoding
   * (this rank; wall and process CPU time; also appended to the report as cpu.encode and
   * wall.encode), in seconds. The root's decoding time is in its statistics (GetRankStats(),
   * stage "decode").
   */
  vtkGetMacro(LastBytesSent, double);
  vtkGetMacro(LastRawBytes, double);
  vtkGetMacro(LastEncodeTime, double);
  vtkGetMacro(LastEncodeCPUTime, double);
  ///@}

  ///@{
  /**
   * vtkCompositer interface. The stripe rows of each rank (n + 1 boundaries, from 0 to the image
   * height) must be set first; pBuf is RGBA unsigned char (4 components) and zBuf the depth, both
   * full size on every rank. Only covered pixels (depth < 1) travel: on the root they replace the
   * root's own pixels, background pixels keep the root's values. pTmp and zTmp are not used.
   */
  void SetStripeBoundaries(const int* boundaries, int count);
  void CompositeBuffer(
    vtkDataArray* pBuf, vtkFloatArray* zBuf, vtkDataArray* pTmp, vtkFloatArray* zTmp) override;
  ///@}

protected:
  vtkPSLStripeCompositer();
  ~vtkPSLStripeCompositer() override;

  bool CompressStripes = true;
  bool SleepWhileWaiting = false;
  double LastBytesSent = 0;
  double LastPieceBytesSent = 0;
  double LastPixelsTaken = 0;
  double LastPackCPUTime = 0;
  double LastWaitTime = 0;
  double LastWaitCPUTime = 0;
  double LastRawBytes = 0;
  double LastEncodeTime = 0;
  double LastEncodeCPUTime = 0;
  double LastDecodeTime = 0;
  double LastDecodeCPUTime = 0;

private:
  vtkPSLStripeCompositer(const vtkPSLStripeCompositer&) = delete;
  // log the entry of a collective (CollectiveLogVerbosity)
  void Trace(const char* what);
  void operator=(const vtkPSLStripeCompositer&) = delete;

  bool Place(int rank, const std::uint8_t* data, std::size_t size);
  // the transport, on the current controller and waiting mode
  vtkPSLRankTransport& Ranks();
  void ExchangeHalo(psl::HaloRows* halo);
  std::vector<int> PixelCountBoundaries(
    const StripeRequest& r, const CountFunction& count, std::string& error, psl::StagePlan& plan);
  void PackPieces(
    const psl::ProjectedField& field, const psl::RowRange& reach, int width, std::string& error);
  int CompositePieces(psl::ProjectedField& field, int width, std::string& error);
  void UpdateBalancers(const std::vector<std::vector<double>>& profiles);

  std::vector<int> Boundaries;
  int Zone = 0;
  int Width = 0;
  int ReductionsDone = 0;
  long long FrameCount = 0;
  std::vector<vtkPSLRankStatistics> RankStats; // root: the last frame, per rank
  std::vector<double> BytesReceived;
  std::vector<double> RawBytes;
  std::string Errors;
  // working buffers reused from frame to frame (steady-state frames allocate nothing)
  struct ScratchBuffers;
  std::unique_ptr<ScratchBuffers> Scratch;
  // the frame's plan, reports and balancers
  struct FrameState;
  std::unique_ptr<FrameState> Frame;
  std::unique_ptr<vtkPSLRankTransport> Transport;
};

#endif
