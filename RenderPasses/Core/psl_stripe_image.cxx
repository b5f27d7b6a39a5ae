// SPDX-License-Identifier: BSD-3-Clause
#include "psl_stripe_image.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace psl {
namespace {
constexpr std::size_t HeaderBytes = 12; // "PSLS", report length, payload kind

void PutU32(std::uint8_t* out, std::uint32_t v)
{
  for (int k = 0; k < 4; ++k)
  {
    out[k] = static_cast<std::uint8_t>(v >> (8 * k));
  }
}

std::uint32_t GetU32(const std::uint8_t* p)
{
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
}

//------------------------------------------------------------------------------
StripeKind EncodeStripePayload(int width, int rowBegin, int rowEnd, const unsigned char* rgba,
  const float* depth, bool compress, StripeScratch& sb, std::string& error)
{
  sb.Payload.clear();
  const std::size_t rows = static_cast<std::size_t>(std::max(rowEnd - rowBegin, 0));
  const std::size_t px = rgba && depth ? rows * static_cast<std::size_t>(std::max(width, 0)) : 0;
  if (px == 0)
  {
    return StripeKind::Empty;
  }
  try
  {
    if (!compress)
    {
      sb.Payload.resize(12 + 8 * px);
      PutU32(sb.Payload.data(), static_cast<std::uint32_t>(rowBegin));
      PutU32(sb.Payload.data() + 4, static_cast<std::uint32_t>(rowEnd));
      PutU32(sb.Payload.data() + 8, static_cast<std::uint32_t>(width));
      std::memcpy(sb.Payload.data() + 12, rgba, 4 * px);
      std::memcpy(sb.Payload.data() + 12 + 4 * px, depth, 4 * px);
      return StripeKind::Raw;
    }
    // only the rows that have covered pixels travel (background rows and pixels are skipped)
    int r0 = 0, tileRows = 0;
    PackCoveredRows(depth, width, static_cast<int>(rows), { { rgba, 4 }, { depth, 4 } }, sb.Values,
      sb.Mask, r0, tileRows);
    TileHeader th;
    th.X0 = 0;
    th.Y0 = rowBegin + r0;
    th.Width = width;
    th.Height = tileRows;
    th.Channels = 2;
    std::string err;
    if (EncodeTile(
          th, sb.Values.data(), sb.Mask.data(), sb.Payload, err, TileEncodeOptions(), &sb.Codec))
    {
      return StripeKind::Tile;
    }
    error = "stripe encoding failed: " + err;
  }
  catch (const std::exception& e)
  {
    error = std::string("stripe encoding failed: ") + e.what();
  }
  sb.Payload.clear();
  return StripeKind::Empty;
}

//------------------------------------------------------------------------------
void FrameStripeMessage(StripeKind kind, const std::vector<std::uint8_t>& report,
  const StripeScratch& sb, std::vector<std::uint8_t>& msg)
{
  msg.resize(HeaderBytes + report.size() + sb.Payload.size());
  std::memcpy(msg.data(), "PSLS", 4);
  PutU32(msg.data() + 4, static_cast<std::uint32_t>(report.size()));
  PutU32(msg.data() + 8, static_cast<std::uint32_t>(kind));
  if (!report.empty())
  {
    std::memcpy(msg.data() + HeaderBytes, report.data(), report.size());
  }
  if (!sb.Payload.empty())
  {
    std::memcpy(msg.data() + HeaderBytes + report.size(), sb.Payload.data(), sb.Payload.size());
  }
}

//------------------------------------------------------------------------------
void StripeImage::Begin(int width, int height)
{
  // The buffers keep their contents between frames; only rows that receive a stripe are
  // written, and the rows of the assembled range that none wrote are reset by Finish().
  this->Width = std::max(width, 0);
  this->Height = std::max(height, 0);
  const std::size_t px = static_cast<std::size_t>(this->Width) * this->Height;
  if (this->Depths.size() != px)
  {
    this->Colors.assign(px * 4, 0);
    this->Depths.assign(px, 1.0f);
  }
  this->Written.assign(this->Height, 0);
  this->Spans.assign(2 * static_cast<std::size_t>(this->Height), 0);
  this->Rows[0] = this->Height;
  this->Rows[1] = 0;
  this->Columns[0] = this->Width;
  this->Columns[1] = 0;
}

//------------------------------------------------------------------------------
void StripeImage::MarkRow(int y, int firstCovered, int lastCovered)
{
  this->Written[y] = 1;
  this->Spans[2 * y] = firstCovered >= 0 ? firstCovered : 0;
  this->Spans[2 * y + 1] = firstCovered >= 0 ? lastCovered + 1 : 0;
  if (firstCovered >= 0)
  {
    this->Rows[0] = std::min(this->Rows[0], y);
    this->Rows[1] = std::max(this->Rows[1], y + 1);
    this->Columns[0] = std::min(this->Columns[0], firstCovered);
    this->Columns[1] = std::max(this->Columns[1], lastCovered + 1);
  }
}

//------------------------------------------------------------------------------
void StripeImage::PlaceRows(int rowBegin, int rowEnd, const unsigned char* rgba, const float* depth)
{
  const int width = this->Width;
  for (int y = rowBegin; y < rowEnd; ++y)
  {
    const std::size_t src = static_cast<std::size_t>(y - rowBegin) * width;
    const std::size_t dst = static_cast<std::size_t>(y) * width;
    std::memcpy(&this->Colors[4 * dst], rgba + 4 * src, 4 * static_cast<std::size_t>(width));
    int first = -1, last = -1;
    for (int x = 0; x < width; ++x)
    {
      const float d = depth[src + x];
      const bool c = d < 1.0f;
      this->Depths[dst + x] = c ? d : 1.0f; // uncovered (or NaN): 1
      if (c)
      {
        first = first < 0 ? x : first;
        last = x;
      }
    }
    this->MarkRow(y, first, last);
  }
}

//------------------------------------------------------------------------------
void StripeImage::Finish()
{
  // rows of the assembled range that no stripe wrote this frame hold an older frame: clear them
  for (int y = this->Rows[0]; y < this->Rows[1]; ++y)
  {
    if (!this->Written[y])
    {
      std::fill_n(&this->Depths[static_cast<std::size_t>(y) * this->Width], this->Width, 1.0f);
      this->Spans[2 * y] = this->Spans[2 * y + 1] = 0;
    }
  }
}

//------------------------------------------------------------------------------
bool StripeImage::PlaceMessage(const std::uint8_t* data, std::size_t size, StripeReport& report,
  double& rawBytes, std::string& error, StripeScratch& sb)
{
  report = StripeReport();
  rawBytes = 0;
  if (size < HeaderBytes || std::memcmp(data, "PSLS", 4) != 0)
  {
    error = "stripe message malformed (" + std::to_string(size) + " bytes)";
    return false;
  }
  const std::uint32_t repLen = GetU32(data + 4);
  const std::uint32_t kind = GetU32(data + 8);
  if (repLen > size - HeaderBytes)
  {
    error = "stripe message truncated";
    return false;
  }
  report.Data = data + HeaderBytes;
  report.Size = repLen;
  const std::uint8_t* p = data + HeaderBytes + repLen;
  const std::size_t ps = size - HeaderBytes - repLen;
  switch (static_cast<StripeKind>(kind))
  {
    case StripeKind::Empty:
      error = ps == 0 ? "" : "empty stripe with trailing bytes";
      return ps == 0;
    case StripeKind::Raw:
      return this->PlaceRaw(p, ps, rawBytes, error, sb);
    case StripeKind::Tile:
      return this->PlaceTile(p, ps, rawBytes, error, sb);
  }
  error = "unknown stripe payload kind " + std::to_string(kind);
  return false;
}

//------------------------------------------------------------------------------
bool StripeImage::PlaceRaw(
  const std::uint8_t* p, std::size_t ps, double& rawBytes, std::string& error, StripeScratch& sb)
{
  if (ps < 12)
  {
    error = "raw stripe truncated";
    return false;
  }
  const std::uint32_t b = GetU32(p), e = GetU32(p + 4), w = GetU32(p + 8);
  if (w != static_cast<std::uint32_t>(this->Width) || b > e ||
      e > static_cast<std::uint32_t>(this->Height))
  {
    error = "raw stripe does not fit the image";
    return false;
  }
  const std::size_t px = static_cast<std::size_t>(e - b) * w;
  if (ps != 12 + 8 * px)
  {
    error = "raw stripe has the wrong size";
    return false;
  }
  rawBytes = 8.0 * static_cast<double>(px);
  sb.Depth.resize(px);
  std::memcpy(sb.Depth.data(), p + 12 + 4 * px, 4 * px);
  this->PlaceRows(static_cast<int>(b), static_cast<int>(e), p + 12, sb.Depth.data());
  return true;
}

//------------------------------------------------------------------------------
bool StripeImage::PlaceTile(
  const std::uint8_t* p, std::size_t ps, double& rawBytes, std::string& error, StripeScratch& sb)
{
  TileHeader th;
  std::string err;
  if (!DecodeTile(p, ps, th, sb.Values, sb.Mask, err, 1.0f, TileLimits(), &sb.Codec))
  {
    error = "stripe rejected: " + err;
    return false;
  }
  const int width = this->Width;
  if (th.Channels != 2 || th.X0 != 0 || th.Width != width || th.Y0 + th.Height > this->Height)
  {
    error = "stripe does not fit the image";
    return false;
  }
  rawBytes = 8.0 * static_cast<double>(th.Width) * th.Height;
  // uncovered pixels were decoded with depth 1 (the fill value); their colour is not used
  const std::size_t o = static_cast<std::size_t>(th.Y0) * width;
  for (int y = 0; y < th.Height; ++y)
  {
    const std::size_t row = static_cast<std::size_t>(y) * width;
    int first = -1, last = -1;
    for (int x = 0; x < width; ++x)
    {
      const std::size_t i = row + x;
      std::memcpy(&this->Colors[4 * (o + i)], &sb.Values[2 * i], 4);
      this->Depths[o + i] = sb.Values[2 * i + 1];
      if (sb.Mask[i])
      {
        first = first < 0 ? x : first;
        last = x;
      }
    }
    this->MarkRow(th.Y0 + y, first, last);
  }
  return true;
}
}
