// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_stripe_image.h
 * @brief Sort-first stripes as messages, and the root's image assembled from them.
 *
 * A rank's stripe travels to the root as one message: "PSLS", the report's length (u32), the
 * payload's kind (u32: empty, tile or raw), the report bytes (psl_rank_report.h), the payload.
 *
 * - Tile payload (compressed): only the rows with covered pixels (depth < 1), with a coverage
 *   mask and LZ4 (psl_tile_codec.h: RGBA8 packed in one float channel, depth in the other).
 * - Raw payload: row begin, row end, width (u32 each), then RGBA8 and float depth of every pixel.
 *
 * StripeImage is the root's full-size RGBA8 + depth image: stripes are placed at their rows, and
 * it records which rows and columns received covered pixels this frame (a frame draws only those).
 * Every message is validated before anything is placed from it: a corrupted or truncated stripe
 * is reported, never trusted.
 */
#ifndef psl_stripe_image_h
#define psl_stripe_image_h

#include "psl_tile_codec.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace psl {
/// Working buffers of the stripe codec, reused from frame to frame.
struct StripeScratch
{
  std::vector<std::uint8_t> Payload, Mask;
  std::vector<float> Values, Depth;
  TileScratch Codec;
};

/// A stripe message's payload kinds.
enum class StripeKind : std::uint32_t
{
  Empty = 0,
  Tile = 1,
  Raw = 2
};

/**
 * The payload of rows [rowBegin, rowEnd) of a `width`-pixel-wide image (`rgba`: 4 bytes a pixel,
 * `depth`: a float a pixel; both may be null for an empty stripe) into `scratch.Payload`, as a
 * tile (`compress`) or raw. Returns its kind; on failure Empty with `error` set.
 */
StripeKind EncodeStripePayload(int width, int rowBegin, int rowEnd, const unsigned char* rgba,
  const float* depth, bool compress, StripeScratch& scratch, std::string& error);

/// The message of a payload (`scratch.Payload`, of `kind`) and a report, into `msg`.
void FrameStripeMessage(StripeKind kind, const std::vector<std::uint8_t>& report,
  const StripeScratch& scratch, std::vector<std::uint8_t>& msg);

/// Where a stripe message's report is (its bytes stay in the message).
struct StripeReport
{
  const std::uint8_t* Data = nullptr;
  std::size_t Size = 0;
};

/// The root's image assembled from stripes.
class StripeImage
{
public:
  /// Start a frame of width x height (the buffers keep their contents where rows are not placed).
  void Begin(int width, int height);
  /// Place rows [rowBegin, rowEnd) (row-major, from rowBegin): uncovered (or NaN) depth becomes 1.
  void PlaceRows(int rowBegin, int rowEnd, const unsigned char* rgba, const float* depth);
  /**
   * Validate a stripe message and place its payload; `report` points at its report bytes and
   * `rawBytes` is what the stripe takes raw (8 bytes a pixel). False with `error` set.
   */
  bool PlaceMessage(const std::uint8_t* data, std::size_t size, StripeReport& report,
    double& rawBytes, std::string& error, StripeScratch& scratch);
  /// End the frame: rows of the covered range that nothing wrote this frame are cleared.
  void Finish();

  ///@{
  /// The image (4 bytes a pixel; depth 1 where uncovered) and what received covered pixels:
  /// rows [RowBegin(), RowEnd()), columns [ColumnBegin(), ColumnEnd()), per row its first and
  /// one past its last covered column (0, 0 when it has none).
  const std::vector<unsigned char>& RGBA() const { return this->Colors; }
  const std::vector<float>& Depth() const { return this->Depths; }
  std::vector<unsigned char>& RGBA() { return this->Colors; }
  std::vector<float>& Depth() { return this->Depths; }
  int RowBegin() const { return this->Rows[0]; }
  int RowEnd() const { return this->Rows[1]; }
  int ColumnBegin() const { return this->Columns[0]; }
  int ColumnEnd() const { return this->Columns[1]; }
  const std::vector<int>& RowSpans() const { return this->Spans; }
  ///@}

private:
  void MarkRow(int y, int firstCovered, int lastCovered);
  bool PlaceRaw(const std::uint8_t* p, std::size_t size, double& rawBytes, std::string& error,
    StripeScratch& scratch);
  bool PlaceTile(const std::uint8_t* p, std::size_t size, double& rawBytes, std::string& error,
    StripeScratch& scratch);

  int Width = 0, Height = 0;
  std::vector<unsigned char> Colors;
  std::vector<float> Depths;
  std::vector<unsigned char> Written;
  std::vector<int> Spans;
  int Rows[2] = { 0, 0 };
  int Columns[2] = { 0, 0 };
};
}

#endif
