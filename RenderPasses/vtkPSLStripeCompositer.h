// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLStripeCompositer
 * @brief   Sort-first compositer: assembles horizontal image stripes from all ranks on the root.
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
 * Besides the pixels, each rank sends a short report string (the render pass uses it for its stage
 * times and errors); the root gets them all with GetReport(). A rank that failed locally still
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

#include <cstdint> // for std::uint8_t
#include <memory>  // for std::unique_ptr
#include <string>  // for std::string
#include <vector>  // for std::vector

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
   * root if any stripe could not be used (see GetErrors()); the image is assembled from the others.
   */
  bool GatherStripes(int width, int height, int rowBegin, int rowEnd, const unsigned char* rgba,
    const float* depth, const std::string& report);

  ///@{
  /**
   * Root only, after GatherStripes(): the assembled image (4 bytes per pixel RGBA8, and depth; 1
   * where no rank covered the pixel), the range of rows that received any covered pixel
   * [GetAssembledRowBegin(), GetAssembledRowEnd()), each rank's report, the errors. Only the
   * rows in that range are valid (the others may hold an older frame).
   */
  const std::vector<unsigned char>& GetAssembledRGBA() const { return this->RGBA; }
  const std::vector<float>& GetAssembledDepth() const { return this->Depth; }
  int GetAssembledRowBegin() const { return this->RowsReceived[0]; }
  int GetAssembledRowEnd() const { return this->RowsReceived[1]; }
  /// Columns [begin, end) that hold covered pixels from the other ranks' stripes.
  int GetAssembledColumnBegin() const { return this->ColumnsReceived[0]; }
  int GetAssembledColumnEnd() const { return this->ColumnsReceived[1]; }
  /// Per row: its first and one past its last covered column (0, 0 when it has none).
  const std::vector<int>& GetAssembledRowSpans() const { return this->RowSpans; }
  std::string GetReport(int rank) const;
  const std::string& GetErrors() const { return this->Errors; }
  ///@}

  ///@{
  /**
   * Traffic of the last GatherStripes(): bytes this rank sent (message size, 0 on the root and
   * with one process), the bytes its stripe would take raw (8 per pixel), the time spent encoding
   * (this rank; wall and process CPU time; also appended to the report as cpu.encode and
   * wall.encode) and decoding and placing (root), in seconds. On the root, per rank: bytes received
   * from that rank.
   */
  vtkGetMacro(LastBytesSent, double);
  vtkGetMacro(LastRawBytes, double);
  vtkGetMacro(LastEncodeTime, double);
  vtkGetMacro(LastEncodeCPUTime, double);
  vtkGetMacro(LastDecodeTime, double);
  vtkGetMacro(LastDecodeCPUTime, double);
  double GetBytesReceivedFrom(int rank) const;
  double GetRawBytesOf(int rank) const;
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
  double LastBytesSent = 0;
  double LastRawBytes = 0;
  double LastEncodeTime = 0;
  double LastEncodeCPUTime = 0;
  double LastDecodeTime = 0;
  double LastDecodeCPUTime = 0;

private:
  vtkPSLStripeCompositer(const vtkPSLStripeCompositer&) = delete;
  void operator=(const vtkPSLStripeCompositer&) = delete;

  bool Place(int rank, const std::uint8_t* data, std::size_t size, int width, int height);
  void PlaceRows(
    int rowBegin, int rowEnd, int width, const unsigned char* rgba, const float* depth);
  void MarkRow(int y, int firstCovered, int lastCovered);
  void FinishRows(int width);

  std::vector<int> Boundaries;
  std::vector<unsigned char> RGBA;
  std::vector<float> Depth;
  int RowsReceived[2] = { 0, 0 };
  int ColumnsReceived[2] = { 0, 0 };
  std::vector<unsigned char> RowWritten;
  std::vector<int> RowSpans; // 2 per row
  std::vector<std::string> Reports;
  std::vector<double> BytesReceived;
  std::vector<double> RawBytes;
  std::string Errors;
  // working buffers reused from frame to frame (steady-state frames allocate nothing)
  struct ScratchBuffers;
  std::unique_ptr<ScratchBuffers> Scratch;
};

#endif
