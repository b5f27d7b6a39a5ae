// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_tile_codec.h
 * @brief Compact, checksummed wire format for one image stripe (tile) exchanged between MPI ranks.
 *
 * A tile is a Width x Height rectangle of pixels at (X0, Y0) in the full image, with `Channels`
 * float values per pixel (row-major, row 0 first, channels interleaved) and a coverage mask
 * (nonzero = covered). Only covered pixels' values are sent.
 *
 * Message layout (all integers little-endian, 56-byte fixed header):
 *
 * | offset | size | field                                                              |
 * |--------|------|--------------------------------------------------------------------|
 * | 0      | 4    | magic "PSLT"                                                       |
 * | 4      | 2    | version (1)                                                        |
 * | 6      | 2    | flags (bit 0: byte-shuffled values; other bits must be 0)          |
 * | 8      | 4    | X0 (int32, >= 0)                                                   |
 * | 12     | 4    | Y0 (int32, >= 0)                                                   |
 * | 16     | 4    | Width (int32)                                                      |
 * | 20     | 4    | Height (int32)                                                     |
 * | 24     | 4    | Channels (int32)                                                   |
 * | 28     | 4    | CRC-32 (IEEE) of the whole message, this field read as 0           |
 * | 32     | 8    | number of covered pixels                                           |
 * | 40     | 8    | raw payload size in bytes                                          |
 * | 48     | 8    | compressed payload size in bytes (= message size - 56)             |
 * | 56     | ...  | LZ4 block (LZ4_compress_default) of the raw payload                |
 *
 * The raw payload is the coverage mask as alternating runs of uncovered / covered pixels
 * (unsigned LEB128 varints; the first run is uncovered and may be 0, every later run is >= 1; the
 * runs sum to Width*Height), followed by the covered values in channel-major order (all covered
 * pixels' channel 0, then channel 1, ...), each as the 4 little-endian bytes of its IEEE-754 bit
 * pattern. With the byte-shuffle flag (the default) those bytes are stored as 4 planes (all byte
 * 0s, then all byte 1s, ...), which usually helps LZ4 on multi-channel float data (an 800x100
 * stripe, 30% covered, 4 smooth channels: 89 KB shuffled vs 169 KB not, 1.36 MB raw).
 *
 * Values are copied as bit patterns, never as floating-point arithmetic, so NaN payloads, signed
 * zeros and infinities round-trip exactly. This also lets an 8-bit RGBA final-image stripe with a
 * float depth be sent as a 2-channel tile: channel 0 is the RGBA8 pixel packed bitwise into a float
 * with PackRGBA8() (it may be a NaN pattern; that is fine), channel 1 is the depth.
 *
 * The checksum covers every byte of the message (header and compressed payload) and is verified
 * before decompression, so corruption anywhere is detected (always for a single burst of up to 32
 * bits, otherwise with probability 1 - 2^-32). LZ4 alone would not do: it ignores some bits (e.g.
 * the match-length nibble of the last sequence).
 *
 * DecodeTile() is meant for untrusted bytes: it validates everything, uses LZ4_decompress_safe
 * only, never reads or writes out of bounds, never throws, and never allocates more than the
 * TileLimits allow (the payload buffer is additionally bounded by 255 times the received
 * compressed size, LZ4's maximum expansion).
 */
#ifndef psl_tile_codec_h
#define psl_tile_codec_h

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace psl {
/// Placement and shape of a tile.
struct TileHeader
{
  int X0 = 0;       ///< column of the tile's first pixel in the full image (>= 0)
  int Y0 = 0;       ///< row of the tile's first pixel in the full image (>= 0)
  int Width = 0;    ///< pixels per row (0 allowed: empty tile)
  int Height = 0;   ///< rows (0 allowed: empty tile)
  int Channels = 1; ///< floats per pixel
};

/// Size limits enforced by the encoder and the decoder. The defaults suit image stripes.
struct TileLimits
{
  int MaxDimension = 65536;                   ///< largest Width and Height
  int MaxChannels = 8;                        ///< Channels must be in 1..MaxChannels
  std::uint64_t MaxPayloadBytes = 1ull << 30; ///< largest raw (uncompressed) payload
  std::uint64_t MaxDecodedBytes = 1ull << 30; ///< largest decoded values + mask, in bytes
};

/// Encoder settings.
struct TileEncodeOptions
{
  bool ByteShuffle =
    true;            ///< store value bytes as 4 planes (flag bit 0); usually compresses better
  TileLimits Limits; ///< the encoder refuses tiles the decoder would refuse with these
};

/**
 * Working memory of the encoder and decoder (the raw payload). Passing the same scratch to
 * every call of a frame loop keeps its capacity, so steady-state encoding and decoding allocate
 * nothing: large per-call allocations would otherwise come from fresh mmap'd pages (page faults
 * on every frame) once a process has freed blocks above glibc's mmap threshold.
 */
struct TileScratch
{
  std::vector<std::uint8_t> Payload;
};

/// Size of the message header in bytes.
constexpr std::size_t TileMessageHeaderSize = 56;
/// Current format version.
constexpr std::uint16_t TileFormatVersion = 1;
/// Flag bit: values are byte-shuffled.
constexpr std::uint16_t TileFlagByteShuffle = 1;

/**
 * Encode a tile into `out` (replaced). `values` holds Width*Height*Channels floats (may be null if
 * no pixel is covered); `mask` holds Width*Height bytes, nonzero = covered (null: all covered).
 * Returns false and sets `error` if the header is invalid or exceeds options.Limits. May throw
 * std::bad_alloc.
 */
bool EncodeTile(const TileHeader& header, const float* values, const std::uint8_t* mask,
  std::vector<std::uint8_t>& out, std::string& error,
  const TileEncodeOptions& options = TileEncodeOptions(), TileScratch* scratch = nullptr);

/// Convenience form of EncodeTile(): returns the message, or an empty vector on invalid input.
std::vector<std::uint8_t> EncodeTile(
  const TileHeader& header, const float* values, const std::uint8_t* mask);

/**
 * Decode a message of `size` bytes. On success fills `header`, `values` (Width*Height*Channels
 * floats, pixel-interleaved; uncovered pixels set to `fill`) and `mask` (Width*Height bytes, 1 =
 * covered, 0 = not) and returns true. For anything malformed (bad magic, version or flags,
 * truncated or trailing bytes, sizes out of `limits` or overflowing, LZ4 failure, mask runs that do
 * not sum to Width*Height, covered/value counts that disagree, checksum mismatch, out of memory)
 * returns false, sets `error` to a description, and leaves header default, values and mask empty.
 * `values` and `mask` keep their capacity, and so does `scratch` when given (see TileScratch).
 */
bool DecodeTile(const std::uint8_t* data, std::size_t size, TileHeader& header,
  std::vector<float>& values, std::vector<std::uint8_t>& mask, std::string& error,
  float fill = 0.0f, const TileLimits& limits = TileLimits(),
  TileScratch* scratch = nullptr) noexcept;

/**
 * Size of the tile before encoding, for reports: Width*Height*Channels*4 value bytes plus
 * Width*Height mask bytes (0 for negative dimensions, UINT64_MAX on overflow). Compare with the
 * encoded message's size.
 */
std::uint64_t RawTileBytes(const TileHeader& header);

/**
 * Low level, for tests and fuzzing: wrap an already-formed raw payload (mask runs + value bytes,
 * see the file comment) in a message with a correct header, LZ4 block and checksum, without
 * checking that the payload is consistent with the header. EncodeTile() is the normal entry point.
 */
std::vector<std::uint8_t> WrapTilePayload(const TileHeader& header, std::uint64_t coveredCount,
  std::uint16_t flags, const std::uint8_t* payload, std::size_t payloadSize);

/// CRC-32 (IEEE 802.3, as zlib's crc32) of `size` bytes, continuing from `crc` (0 to start).
std::uint32_t Crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

/// Pack an 8-bit RGBA pixel bitwise into a float channel (r in the low byte).
inline float PackRGBA8(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a)
{
  const std::uint32_t bits = static_cast<std::uint32_t>(r) | (static_cast<std::uint32_t>(g) << 8) |
                             (static_cast<std::uint32_t>(b) << 16) |
                             (static_cast<std::uint32_t>(a) << 24);
  float f;
  std::memcpy(&f, &bits, sizeof(f));
  return f;
}

/// One per-pixel input of PackCoveredRows(): BytesPerPixel bytes a pixel (a multiple of 4), each
/// 4 bytes becoming one channel (copied as a bit pattern: floats, or RGBA8 as in PackRGBA8()).
struct PixelChannels
{
  const void* Data;
  std::size_t BytesPerPixel;
};

/**
 * The covered-pixel packer of both exchanges (final-image stripes and projected-field pieces):
 * from a width x rows image whose pixel is covered where depth < 1, take the rows from the first
 * to the last that hold a covered pixel, and write their pixels' channels interleaved into
 * `values` (the channels of `inputs` in order) and their coverage into `mask`, ready for
 * EncodeTile(). `firstRow` and `tileRows` receive the rows taken (0 rows: nothing is covered, and
 * `values` and `mask` are emptied, and the function returns false).
 */
bool PackCoveredRows(const float* depth, int width, int rows,
  const std::vector<PixelChannels>& inputs, std::vector<float>& values,
  std::vector<std::uint8_t>& mask, int& firstRow, int& tileRows);

/// Inverse of PackRGBA8(): rgba[0..3] = r, g, b, a.
inline void UnpackRGBA8(float packed, std::uint8_t rgba[4])
{
  std::uint32_t bits;
  std::memcpy(&bits, &packed, sizeof(bits));
  for (int k = 0; k < 4; ++k)
  {
    rgba[k] = static_cast<std::uint8_t>(bits >> (8 * k));
  }
}
}

#endif
