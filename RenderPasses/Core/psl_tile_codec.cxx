// SPDX-License-Identifier: BSD-3-Clause
#include "psl_tile_codec.h"

#include <lz4.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdio>
#include <limits>
#include <new>

namespace psl {
namespace {
constexpr std::uint8_t Magic[4] = { 'P', 'S', 'L', 'T' };
constexpr std::size_t CrcOffset = 28;
constexpr std::uint16_t KnownFlags = TileFlagByteShuffle;
// LZ4 emits at most 255 output bytes per input byte (a match-length extension byte of 255).
constexpr std::uint64_t Lz4MaxExpansion = 255;
// Longest unsigned LEB128 encoding of a 64-bit value.
constexpr int MaxVarintBytes = 10;

void Put16(std::uint8_t* p, std::uint16_t v)
{
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}

void Put32(std::uint8_t* p, std::uint32_t v)
{
  for (int k = 0; k < 4; ++k)
  {
    p[k] = static_cast<std::uint8_t>(v >> (8 * k));
  }
}

void Put64(std::uint8_t* p, std::uint64_t v)
{
  for (int k = 0; k < 8; ++k)
  {
    p[k] = static_cast<std::uint8_t>(v >> (8 * k));
  }
}

std::uint16_t Get16(const std::uint8_t* p)
{
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

std::uint32_t Get32(const std::uint8_t* p)
{
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k)
  {
    v |= static_cast<std::uint32_t>(p[k]) << (8 * k);
  }
  return v;
}

std::uint64_t Get64(const std::uint8_t* p)
{
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k)
  {
    v |= static_cast<std::uint64_t>(p[k]) << (8 * k);
  }
  return v;
}

std::int32_t GetI32(const std::uint8_t* p)
{
  const std::uint32_t u = Get32(p);
  std::int32_t v;
  std::memcpy(&v, &u, sizeof(v));
  return v;
}

/// a*b, or false if it does not fit in 64 bits.
bool Mul(std::uint64_t a, std::uint64_t b, std::uint64_t& r)
{
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
  {
    return false;
  }
  r = a * b;
  return true;
}

bool Add(std::uint64_t a, std::uint64_t b, std::uint64_t& r)
{
  if (b > std::numeric_limits<std::uint64_t>::max() - a)
  {
    return false;
  }
  r = a + b;
  return true;
}

void PutVarint(std::vector<std::uint8_t>& out, std::uint64_t v)
{
  while (v >= 0x80)
  {
    out.push_back(static_cast<std::uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(v));
}

/// Read a varint from [p, end); false if truncated, longer than 10 bytes or over 64 bits.
bool GetVarint(const std::uint8_t*& p, const std::uint8_t* end, std::uint64_t& v)
{
  v = 0;
  for (int k = 0; k < MaxVarintBytes; ++k)
  {
    if (p == end)
    {
      return false;
    }
    const std::uint8_t b = *p++;
    if (k == MaxVarintBytes - 1 && b > 1)
    {
      return false; // the 10th byte may only contribute bit 63
    }
    v |= static_cast<std::uint64_t>(b & 0x7f) << (7 * k);
    if (!(b & 0x80))
    {
      return true;
    }
  }
  return false;
}

/// Checks shared by the encoder and the decoder; sets error and returns false if invalid.
bool CheckShape(const TileHeader& h, const TileLimits& limits, std::uint64_t& pixels,
  std::uint64_t& decodedBytes, std::string& error)
{
  if (h.Width < 0 || h.Height < 0 || h.Width > limits.MaxDimension ||
      h.Height > limits.MaxDimension)
  {
    error = "tile size " + std::to_string(h.Width) + "x" + std::to_string(h.Height) +
            " is negative or exceeds the limit " + std::to_string(limits.MaxDimension);
    return false;
  }
  if (h.Channels < 1 || h.Channels > limits.MaxChannels)
  {
    error = "channel count " + std::to_string(h.Channels) + " is outside 1.." +
            std::to_string(limits.MaxChannels);
    return false;
  }
  if (h.X0 < 0 || h.Y0 < 0 || h.X0 > INT_MAX - h.Width || h.Y0 > INT_MAX - h.Height)
  {
    error = "tile origin (" + std::to_string(h.X0) + ", " + std::to_string(h.Y0) +
            ") is negative or overflows with the tile size";
    return false;
  }
  pixels = static_cast<std::uint64_t>(h.Width) * static_cast<std::uint64_t>(h.Height);
  std::uint64_t valueBytes = 0;
  if (!Mul(pixels, static_cast<std::uint64_t>(h.Channels) * 4, valueBytes) ||
      !Add(valueBytes, pixels, decodedBytes) || decodedBytes > limits.MaxDecodedBytes ||
      decodedBytes > std::numeric_limits<std::size_t>::max() / 2)
  {
    error = "decoded tile (" + std::to_string(h.Width) + "x" + std::to_string(h.Height) + "x" +
            std::to_string(h.Channels) + " floats + mask) exceeds the limit of " +
            std::to_string(limits.MaxDecodedBytes) + " bytes";
    return false;
  }
  return true;
}

/// Largest payload accepted: the configured limit, capped at what LZ4 can handle.
std::uint64_t PayloadCap(const TileLimits& limits)
{
  const std::uint64_t lz4Max = static_cast<std::uint64_t>(LZ4_MAX_INPUT_SIZE);
  return limits.MaxPayloadBytes < lz4Max ? limits.MaxPayloadBytes : lz4Max;
}

/// Walk the mask runs in [p, end) for `pixels` pixels. If mask is non-null, write 0/1 into it and
/// call onCovered(pixel, rank) for each covered pixel (rank = its index among covered pixels).
template<typename F>
bool WalkRuns(const std::uint8_t* p, const std::uint8_t* end, std::uint64_t pixels,
  std::uint64_t& covered, std::uint8_t* mask, F&& onCovered, std::string& error)
{
  covered = 0;
  std::uint64_t pos = 0;
  bool isCovered = false;
  bool first = true;
  while (pos < pixels)
  {
    std::uint64_t run;
    if (!GetVarint(p, end, run))
    {
      error = "mask runs are truncated or malformed at pixel " + std::to_string(pos) + " of " +
              std::to_string(pixels);
      return false;
    }
    if (run == 0 && !first)
    {
      error = "zero-length mask run at pixel " + std::to_string(pos);
      return false;
    }
    if (run > pixels - pos)
    {
      error = "mask runs sum to more than width*height (" + std::to_string(pixels) + ")";
      return false;
    }
    if (mask)
    {
      std::memset(mask + pos, isCovered ? 1 : 0, static_cast<std::size_t>(run));
      if (isCovered)
      {
        for (std::uint64_t k = 0; k < run; ++k)
        {
          onCovered(pos + k, covered + k);
        }
      }
    }
    if (isCovered)
    {
      covered += run;
    }
    pos += run;
    isCovered = !isCovered;
    first = false;
  }
  if (p != end)
  {
    error = "mask runs sum to width*height (" + std::to_string(pixels) + ") with " +
            std::to_string(end - p) + " run bytes left over";
    return false;
  }
  return true;
}

void WriteHeader(std::uint8_t* o, const TileHeader& h, std::uint16_t flags, std::uint64_t covered,
  std::uint64_t rawSize, std::uint64_t compressedSize)
{
  std::memcpy(o, Magic, 4);
  Put16(o + 4, TileFormatVersion);
  Put16(o + 6, flags);
  Put32(o + 8, static_cast<std::uint32_t>(h.X0));
  Put32(o + 12, static_cast<std::uint32_t>(h.Y0));
  Put32(o + 16, static_cast<std::uint32_t>(h.Width));
  Put32(o + 20, static_cast<std::uint32_t>(h.Height));
  Put32(o + 24, static_cast<std::uint32_t>(h.Channels));
  Put32(o + CrcOffset, 0);
  Put64(o + 32, covered);
  Put64(o + 40, rawSize);
  Put64(o + 48, compressedSize);
}
}

std::uint32_t Crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc)
{
  // zlib's crc32 (the same IEEE 802.3 CRC, several times faster than a byte-wise table)
  while (size > 0)
  {
    const uInt n = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = static_cast<std::uint32_t>(::crc32(crc, data, n));
    data += n;
    size -= n;
  }
  return crc;
}

std::uint64_t RawTileBytes(const TileHeader& h)
{
  if (h.Width < 0 || h.Height < 0 || h.Channels < 0)
  {
    return 0;
  }
  const std::uint64_t pixels =
    static_cast<std::uint64_t>(h.Width) * static_cast<std::uint64_t>(h.Height);
  std::uint64_t r = 0;
  if (!Mul(pixels, static_cast<std::uint64_t>(h.Channels) * 4 + 1, r))
  {
    return std::numeric_limits<std::uint64_t>::max();
  }
  return r;
}

namespace {
// Wrap a raw payload into `out` (replaced, capacity kept); false if LZ4 fails or it is too large.
bool WrapInto(const TileHeader& header, std::uint64_t coveredCount, std::uint16_t flags,
  const std::uint8_t* payload, std::size_t payloadSize, std::vector<std::uint8_t>& out)
{
  out.clear();
  if (payloadSize > static_cast<std::size_t>(LZ4_MAX_INPUT_SIZE) || (!payload && payloadSize))
  {
    return false;
  }
  const int srcSize = static_cast<int>(payloadSize);
  const int bound = LZ4_compressBound(srcSize);
  out.resize(TileMessageHeaderSize + static_cast<std::size_t>(bound));
  const std::uint8_t dummy = 0;
  const int n = LZ4_compress_default(reinterpret_cast<const char*>(payload ? payload : &dummy),
    reinterpret_cast<char*>(out.data() + TileMessageHeaderSize), srcSize, bound);
  if (n <= 0)
  {
    out.clear();
    return false;
  }
  out.resize(TileMessageHeaderSize + static_cast<std::size_t>(n));
  WriteHeader(out.data(), header, flags, coveredCount, payloadSize, static_cast<std::uint64_t>(n));
  Put32(out.data() + CrcOffset, Crc32(out.data(), out.size()));
  return true;
}
}

std::vector<std::uint8_t> WrapTilePayload(const TileHeader& header, std::uint64_t coveredCount,
  std::uint16_t flags, const std::uint8_t* payload, std::size_t payloadSize)
{
  std::vector<std::uint8_t> out;
  WrapInto(header, coveredCount, flags, payload, payloadSize, out);
  return out;
}

bool EncodeTile(const TileHeader& h, const float* values, const std::uint8_t* mask,
  std::vector<std::uint8_t>& out, std::string& error, const TileEncodeOptions& options,
  TileScratch* scratch)
{
  out.clear();
  std::uint64_t pixels = 0, decodedBytes = 0;
  if (!CheckShape(h, options.Limits, pixels, decodedBytes, error))
  {
    return false;
  }
  const std::size_t n = static_cast<std::size_t>(pixels);
  const std::size_t channels = static_cast<std::size_t>(h.Channels);

  // Mask runs, starting with an uncovered run (possibly empty).
  TileScratch local;
  std::vector<std::uint8_t>& payload = (scratch ? scratch : &local)->Payload;
  payload.clear();
  std::size_t covered = 0;
  {
    bool state = false;
    std::uint64_t run = 0;
    for (std::size_t p = 0; p < n; ++p)
    {
      const bool c = !mask || mask[p] != 0;
      if (c != state)
      {
        PutVarint(payload, run);
        run = 0;
        state = c;
      }
      ++run;
      covered += c ? 1 : 0;
    }
    if (n > 0)
    {
      PutVarint(payload, run);
    }
  }
  if (covered > 0 && !values)
  {
    error = "values are null but " + std::to_string(covered) + " pixels are covered";
    return false;
  }
  const std::size_t count = covered * channels;
  const std::uint64_t rawSize = payload.size() + static_cast<std::uint64_t>(count) * 4;
  if (rawSize > PayloadCap(options.Limits))
  {
    error = "raw payload of " + std::to_string(rawSize) + " bytes exceeds the limit of " +
            std::to_string(PayloadCap(options.Limits)) + " bytes";
    return false;
  }

  // Covered values, channel-major, as little-endian bit patterns (optionally in 4 byte planes).
  const std::size_t base = payload.size();
  payload.resize(static_cast<std::size_t>(rawSize));
  std::uint8_t* dst = payload.data() + base;
  std::size_t k = 0;
  for (std::size_t c = 0; c < channels; ++c)
  {
    for (std::size_t p = 0; p < n; ++p)
    {
      if (mask && !mask[p])
      {
        continue;
      }
      std::uint32_t bits;
      std::memcpy(&bits, values + p * channels + c, sizeof(bits));
      if (options.ByteShuffle)
      {
        for (std::size_t b = 0; b < 4; ++b)
        {
          dst[b * count + k] = static_cast<std::uint8_t>(bits >> (8 * b));
        }
      }
      else
      {
        Put32(dst + 4 * k, bits);
      }
      ++k;
    }
  }

  if (!WrapInto(h, covered, options.ByteShuffle ? TileFlagByteShuffle : 0, payload.data(),
        payload.size(), out))
  {
    error = "LZ4 compression failed";
    return false;
  }
  return true;
}

std::vector<std::uint8_t> EncodeTile(
  const TileHeader& header, const float* values, const std::uint8_t* mask)
{
  std::vector<std::uint8_t> out;
  std::string error;
  EncodeTile(header, values, mask, out, error);
  return out;
}

namespace {
// A message's header, read and checked against the limits and the message's size (everything
// that needs no payload).
struct ParsedHeader
{
  TileHeader H;
  std::uint16_t Flags = 0;
  std::uint32_t Crc = 0;
  std::uint64_t Covered = 0, RawSize = 0, CompressedSize = 0, Pixels = 0, ValueBytes = 0;
};

bool ParseHeader(const std::uint8_t* data, std::size_t size, const TileLimits& limits,
  ParsedHeader& p, std::string& error)
{
  if (!data && size > 0)
  {
    error = "null input";
    return false;
  }
  if (size < TileMessageHeaderSize)
  {
    error = "truncated header: " + std::to_string(size) + " of " +
            std::to_string(TileMessageHeaderSize) + " bytes";
    return false;
  }
  if (std::memcmp(data, Magic, 4) != 0)
  {
    error = "bad magic (not a PSLT tile)";
    return false;
  }
  const std::uint16_t version = Get16(data + 4);
  if (version != TileFormatVersion)
  {
    error = "unsupported version " + std::to_string(version) + " (expected " +
            std::to_string(TileFormatVersion) + ")";
    return false;
  }
  const std::uint16_t flags = p.Flags = Get16(data + 6);
  if (flags & ~KnownFlags)
  {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "0x%04x", static_cast<unsigned>(flags));
    error = std::string("unknown flags ") + buf;
    return false;
  }
  TileHeader& h = p.H;
  h.X0 = GetI32(data + 8);
  h.Y0 = GetI32(data + 12);
  h.Width = GetI32(data + 16);
  h.Height = GetI32(data + 20);
  h.Channels = GetI32(data + 24);
  p.Crc = Get32(data + CrcOffset);
  const std::uint64_t covered = p.Covered = Get64(data + 32);
  const std::uint64_t rawSize = p.RawSize = Get64(data + 40);
  const std::uint64_t compressedSize = p.CompressedSize = Get64(data + 48);

  std::uint64_t& pixels = p.Pixels;
  std::uint64_t decodedBytes = 0;
  if (!CheckShape(h, limits, pixels, decodedBytes, error))
  {
    return false;
  }
  if (covered > pixels)
  {
    error = "covered pixel count " + std::to_string(covered) + " exceeds width*height " +
            std::to_string(pixels);
    return false;
  }
  // covered <= pixels and CheckShape() bound pixels*channels*4, so this cannot overflow.
  const std::uint64_t valueBytes = p.ValueBytes =
    covered * static_cast<std::uint64_t>(h.Channels) * 4;
  const std::uint64_t cap = PayloadCap(limits);
  if (rawSize > cap)
  {
    error = "raw payload size " + std::to_string(rawSize) + " exceeds the limit of " +
            std::to_string(cap) + " bytes";
    return false;
  }
  if (rawSize < valueBytes)
  {
    error = "raw payload size " + std::to_string(rawSize) + " is smaller than the " +
            std::to_string(valueBytes) + " value bytes of " + std::to_string(covered) +
            " covered pixels";
    return false;
  }
  const std::uint64_t available = size - TileMessageHeaderSize;
  if (compressedSize > available)
  {
    error = "truncated input: header announces " + std::to_string(compressedSize) +
            " compressed bytes, " + std::to_string(available) + " present";
    return false;
  }
  if (compressedSize < available)
  {
    error = std::to_string(available - compressedSize) + " trailing bytes after the payload";
    return false;
  }
  // rawSize <= LZ4_MAX_INPUT_SIZE here, so the bound is a valid int.
  if (compressedSize == 0 ||
      compressedSize > static_cast<std::uint64_t>(LZ4_compressBound(static_cast<int>(rawSize))))
  {
    error = "compressed size " + std::to_string(compressedSize) + " is impossible for " +
            std::to_string(rawSize) + " raw bytes";
    return false;
  }
  if (rawSize > compressedSize * Lz4MaxExpansion)
  {
    error = "raw payload size " + std::to_string(rawSize) + " is more than LZ4 can expand " +
            std::to_string(compressedSize) + " bytes to";
    return false;
  }
  return true;
}

bool DecodeImpl(const std::uint8_t* data, std::size_t size, TileHeader& header,
  std::vector<float>& values, std::vector<std::uint8_t>& mask, std::string& error, float fill,
  const TileLimits& limits, TileScratch* scratch)
{
  ParsedHeader p;
  if (!ParseHeader(data, size, limits, p, error))
  {
    return false;
  }
  const TileHeader& h = p.H;
  const std::uint16_t flags = p.Flags;
  const std::uint32_t crc = p.Crc;
  const std::uint64_t covered = p.Covered, rawSize = p.RawSize, compressedSize = p.CompressedSize;
  const std::uint64_t pixels = p.Pixels, valueBytes = p.ValueBytes;

  // The checksum covers every byte of the message (its own field read as zero).
  std::uint8_t head[TileMessageHeaderSize];
  std::memcpy(head, data, TileMessageHeaderSize);
  Put32(head + CrcOffset, 0);
  const std::uint32_t actual = Crc32(data + TileMessageHeaderSize,
    static_cast<std::size_t>(compressedSize), Crc32(head, TileMessageHeaderSize));
  if (actual != crc)
  {
    error = "checksum mismatch (corrupt message)";
    return false;
  }

  // Allocation bounded by min(limits, 255 * received bytes).
  TileScratch local;
  std::vector<std::uint8_t>& payload = (scratch ? scratch : &local)->Payload;
  payload.resize(static_cast<std::size_t>(rawSize));
  std::uint8_t dummy = 0;
  std::uint8_t* raw = rawSize ? payload.data() : &dummy;
  const int got = LZ4_decompress_safe(reinterpret_cast<const char*>(data + TileMessageHeaderSize),
    reinterpret_cast<char*>(raw), static_cast<int>(compressedSize), static_cast<int>(rawSize));
  if (got < 0)
  {
    error = "LZ4 decoding failed (corrupt compressed payload)";
    return false;
  }
  if (static_cast<std::uint64_t>(got) != rawSize)
  {
    error = "LZ4 payload decoded to " + std::to_string(got) + " bytes, header says " +
            std::to_string(rawSize);
    return false;
  }

  // Validate the mask runs completely before allocating the outputs.
  const std::uint8_t* runs = raw;
  const std::uint8_t* runsEnd = raw + (rawSize - valueBytes);
  std::uint64_t runCovered = 0;
  auto none = [](std::uint64_t, std::uint64_t) {};
  if (!WalkRuns(runs, runsEnd, pixels, runCovered, nullptr, none, error))
  {
    return false;
  }
  if (runCovered != covered)
  {
    error = "mask runs cover " + std::to_string(runCovered) + " pixels, header says " +
            std::to_string(covered) + " (value count mismatch)";
    return false;
  }

  // All checks passed: decodedBytes <= limits.MaxDecodedBytes.
  const std::size_t channels = static_cast<std::size_t>(h.Channels);
  const std::size_t count = static_cast<std::size_t>(covered) * channels;
  values.assign(static_cast<std::size_t>(pixels) * channels, fill);
  mask.assign(static_cast<std::size_t>(pixels), 0);
  const std::uint8_t* src = runsEnd;
  float* out = values.data();
  const bool shuffled = (flags & TileFlagByteShuffle) != 0;
  auto put = [&](std::uint64_t pixel, std::uint64_t rank) {
    for (std::size_t c = 0; c < channels; ++c)
    {
      const std::size_t k = c * static_cast<std::size_t>(covered) + static_cast<std::size_t>(rank);
      std::uint32_t bits;
      if (shuffled)
      {
        bits = static_cast<std::uint32_t>(src[k]) |
               (static_cast<std::uint32_t>(src[count + k]) << 8) |
               (static_cast<std::uint32_t>(src[2 * count + k]) << 16) |
               (static_cast<std::uint32_t>(src[3 * count + k]) << 24);
      }
      else
      {
        bits = Get32(src + 4 * k);
      }
      std::memcpy(out + static_cast<std::size_t>(pixel) * channels + c, &bits, sizeof(bits));
    }
  };
  if (!WalkRuns(runs, runsEnd, pixels, runCovered, mask.data(), put, error))
  {
    error = "internal error: " + error; // cannot happen: the same runs were validated above
    return false;
  }
  header = h;
  return true;
}
}

bool DecodeTile(const std::uint8_t* data, std::size_t size, TileHeader& header,
  std::vector<float>& values, std::vector<std::uint8_t>& mask, std::string& error, float fill,
  const TileLimits& limits, TileScratch* scratch) noexcept
{
  header = TileHeader();
  values.clear();
  mask.clear();
  bool ok = false;
  try
  {
    ok = DecodeImpl(data, size, header, values, mask, error, fill, limits, scratch);
  }
  catch (const std::bad_alloc&)
  {
    try
    {
      error = "out of memory while decoding a tile";
    }
    catch (...)
    {}
  }
  catch (...)
  {
    try
    {
      error = "unexpected exception while decoding a tile";
    }
    catch (...)
    {}
  }
  if (!ok)
  {
    header = TileHeader();
    values.clear();
    mask.clear();
  }
  return ok;
}

bool PackCoveredRows(const float* depth, int width, int rows,
  const std::vector<PixelChannels>& inputs, std::vector<float>& values,
  std::vector<std::uint8_t>& mask, int& firstRow, int& tileRows)
{
  firstRow = 0;
  tileRows = 0;
  values.clear();
  mask.clear();
  if (!depth || width <= 0 || rows <= 0)
  {
    return false;
  }
  const std::size_t w = static_cast<std::size_t>(width);
  auto covered = [&](int y) {
    const float* d = depth + w * static_cast<std::size_t>(y);
    for (std::size_t x = 0; x < w; ++x)
    {
      if (d[x] < 1.0f)
      {
        return true;
      }
    }
    return false;
  };
  int r0 = 0, r1 = rows;
  while (r0 < r1 && !covered(r0))
  {
    ++r0;
  }
  while (r1 > r0 && !covered(r1 - 1))
  {
    --r1;
  }
  if (r1 <= r0)
  {
    return false;
  }
  std::size_t channels = 0;
  for (const PixelChannels& in : inputs)
  {
    channels += in.BytesPerPixel / 4;
  }
  const std::size_t px = w * static_cast<std::size_t>(r1 - r0);
  const std::size_t off = w * static_cast<std::size_t>(r0);
  values.resize(channels * px);
  mask.resize(px);
  for (std::size_t i = 0; i < px; ++i)
  {
    mask[i] = depth[off + i] < 1.0f ? 1 : 0;
    float* v = values.data() + channels * i;
    for (const PixelChannels& in : inputs)
    {
      const unsigned char* src =
        static_cast<const unsigned char*>(in.Data) + in.BytesPerPixel * (off + i);
      std::memcpy(v, src, in.BytesPerPixel);
      v += in.BytesPerPixel / 4;
    }
  }
  firstRow = r0;
  tileRows = r1 - r0;
  return true;
}
}
