// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLStripeCompositer.h"

#include "vtkFloatArray.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkUnsignedCharArray.h"

#include "psl_clock.h"
#include "psl_tile_codec.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace {
// Message framing: "PSLS", report length, payload kind, report bytes, payload.
constexpr std::uint32_t KindEmpty = 0;
constexpr std::uint32_t KindTile = 1;
constexpr std::uint32_t KindRaw = 2;
constexpr std::size_t FrameHeader = 12;

void PutU32(std::vector<std::uint8_t>& out, std::size_t at, std::uint32_t v)
{
  for (int k = 0; k < 4; ++k)
  {
    out[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
  }
}

std::uint32_t GetU32(const std::uint8_t* p)
{
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
}

vtkStandardNewMacro(vtkPSLStripeCompositer);

//------------------------------------------------------------------------------
struct vtkPSLStripeCompositer::ScratchBuffers
{
  std::vector<std::uint8_t> Message, Payload, Gathered, Mask;
  std::vector<float> Values, Depth;
  psl::TileScratch Codec;
};

vtkPSLStripeCompositer::vtkPSLStripeCompositer()
  : Scratch(new ScratchBuffers)
{}
vtkPSLStripeCompositer::~vtkPSLStripeCompositer() = default;

//------------------------------------------------------------------------------
std::string vtkPSLStripeCompositer::GetReport(int rank) const
{
  return rank >= 0 && rank < static_cast<int>(this->Reports.size()) ? this->Reports[rank]
                                                                    : std::string();
}

double vtkPSLStripeCompositer::GetBytesReceivedFrom(int rank) const
{
  return rank >= 0 && rank < static_cast<int>(this->BytesReceived.size())
           ? this->BytesReceived[rank]
           : 0.0;
}

double vtkPSLStripeCompositer::GetRawBytesOf(int rank) const
{
  return rank >= 0 && rank < static_cast<int>(this->RawBytes.size()) ? this->RawBytes[rank] : 0.0;
}

//------------------------------------------------------------------------------
bool vtkPSLStripeCompositer::GatherStripes(int width, int height, int rowBegin, int rowEnd,
  const unsigned char* rgba, const float* depth, const std::string& report)
{
  vtkMultiProcessController* ctrl = this->Controller;
  const int n = ctrl ? ctrl->GetNumberOfProcesses() : 1;
  const int rank = ctrl ? ctrl->GetLocalProcessId() : 0;
  width = std::max(width, 0);
  height = std::max(height, 0);
  rowBegin = std::min(std::max(rowBegin, 0), height);
  rowEnd = std::min(std::max(rowEnd, rowBegin), height);
  if (!rgba || !depth)
  {
    rowEnd = rowBegin;
  }
  const std::size_t rows = static_cast<std::size_t>(rowEnd - rowBegin);
  const std::size_t px = rows * static_cast<std::size_t>(width);
  this->LastBytesSent = 0;
  this->LastRawBytes = 8.0 * static_cast<double>(px);
  this->LastEncodeTime = 0;
  this->LastEncodeCPUTime = 0;
  this->LastDecodeTime = 0;
  this->LastDecodeCPUTime = 0;
  this->Errors.clear();
  this->Reports.assign(n, std::string());
  this->BytesReceived.assign(n, 0.0);
  this->RawBytes.assign(n, 0.0);
  if (rank == 0)
  {
    // The buffers keep their contents between frames; only rows that receive a stripe are
    // written, and the rows of the assembled range that none wrote are reset at the end.
    const std::size_t px = static_cast<std::size_t>(width) * height;
    if (this->Depth.size() != px)
    {
      this->RGBA.assign(px * 4, 0);
      this->Depth.assign(px, 1.0f);
    }
    this->RowWritten.assign(height, 0);
    this->RowSpans.assign(2 * static_cast<std::size_t>(height), 0);
    this->RowsReceived[0] = height;
    this->RowsReceived[1] = 0;
    this->ColumnsReceived[0] = width;
    this->ColumnsReceived[1] = 0;
  }

  if (n <= 1 || !ctrl)
  {
    // one process: place the local stripe, nothing travels
    this->Reports[0] = report;
    this->RawBytes[0] = this->LastRawBytes;
    this->PlaceRows(rowBegin, rowEnd, width, rgba, depth);
    this->FinishRows(width);
    return true;
  }

  // ---- encode (every rank except the root; the root's stripe is placed directly) ----
  ScratchBuffers& sb = *this->Scratch;
  std::vector<std::uint8_t>& msg = sb.Message;
  msg.clear();
  std::string localError;
  if (rank != 0)
  {
    const double t0 = psl::WallSeconds();
    const double c0 = psl::CpuSeconds();
    std::vector<std::uint8_t>& payload = sb.Payload;
    payload.clear();
    std::uint32_t kind = KindEmpty;
    try
    {
      if (px && this->CompressStripes)
      {
        // only the rows that have covered pixels travel (background rows and pixels are skipped)
        int r0 = 0, tileRows = 0;
        psl::PackCoveredRows(depth, width, static_cast<int>(rows), { { rgba, 4 }, { depth, 4 } },
          sb.Values, sb.Mask, r0, tileRows);
        std::vector<float>& values = sb.Values;
        std::vector<std::uint8_t>& mask = sb.Mask;
        psl::TileHeader th;
        th.X0 = 0;
        th.Y0 = rowBegin + r0;
        th.Width = width;
        th.Height = tileRows;
        th.Channels = 2;
        std::string err;
        if (psl::EncodeTile(
              th, values.data(), mask.data(), payload, err, psl::TileEncodeOptions(), &sb.Codec))
        {
          kind = KindTile;
        }
        else
        {
          localError = "stripe encoding failed: " + err;
          payload.clear();
        }
      }
      else if (px)
      {
        payload.resize(12 + 8 * px);
        PutU32(payload, 0, static_cast<std::uint32_t>(rowBegin));
        PutU32(payload, 4, static_cast<std::uint32_t>(rowEnd));
        PutU32(payload, 8, static_cast<std::uint32_t>(width));
        std::memcpy(payload.data() + 12, rgba, 4 * px);
        std::memcpy(payload.data() + 12 + 4 * px, depth, 4 * px);
        kind = KindRaw;
      }
    }
    catch (const std::exception& e)
    {
      localError = std::string("stripe encoding failed: ") + e.what();
      payload.clear();
      kind = KindEmpty;
    }
    this->LastEncodeTime = psl::WallSeconds() - t0;
    this->LastEncodeCPUTime = psl::CpuSeconds() - c0;
    std::ostringstream times;
    times.precision(9);
    times << "\ncpu.encode=" << this->LastEncodeCPUTime << "\nwall.encode=" << this->LastEncodeTime
          << "\n";
    std::string rep = report + times.str();
    if (!localError.empty())
    {
      rep += "error=" + localError + "\n";
    }
    msg.resize(FrameHeader + rep.size() + payload.size());
    msg[0] = 'P';
    msg[1] = 'S';
    msg[2] = 'L';
    msg[3] = 'S';
    PutU32(msg, 4, static_cast<std::uint32_t>(rep.size()));
    PutU32(msg, 8, kind);
    std::memcpy(msg.data() + FrameHeader, rep.data(), rep.size());
    if (!payload.empty())
    {
      std::memcpy(msg.data() + FrameHeader + rep.size(), payload.data(), payload.size());
    }
    this->LastBytesSent = static_cast<double>(msg.size());
  }

  // ---- gather (collective on every path) ----
  vtkIdType mySize = static_cast<vtkIdType>(msg.size());
  std::vector<vtkIdType> sizes(rank == 0 ? n : 1, 0);
  ctrl->Gather(&mySize, sizes.data(), 1, 0);
  std::vector<vtkIdType> offsets(rank == 0 ? n : 1, 0);
  std::vector<std::uint8_t>& all = sb.Gathered;
  if (rank == 0)
  {
    vtkIdType total = 0;
    for (int r = 0; r < n; ++r)
    {
      offsets[r] = total;
      total += sizes[r];
    }
    all.resize(static_cast<std::size_t>(std::max<vtkIdType>(total, 1)));
  }
  std::uint8_t dummy = 0;
  ctrl->GatherV(msg.empty() ? &dummy : msg.data(), rank == 0 ? all.data() : nullptr, mySize,
    sizes.data(), offsets.data(), 0);
  if (rank != 0)
  {
    return true;
  }

  // ---- root: place its own stripe, then decode and place the others ----
  const double t0 = psl::WallSeconds();
  const double c0 = psl::CpuSeconds();
  this->Reports[0] = report;
  this->RawBytes[0] = this->LastRawBytes;
  this->PlaceRows(rowBegin, rowEnd, width, rgba, depth);
  bool ok = true;
  for (int r = 1; r < n; ++r)
  {
    this->BytesReceived[r] = static_cast<double>(sizes[r]);
    ok =
      this->Place(r, all.data() + offsets[r], static_cast<std::size_t>(sizes[r]), width, height) &&
      ok;
  }
  this->FinishRows(width);
  this->LastDecodeTime = psl::WallSeconds() - t0;
  this->LastDecodeCPUTime = psl::CpuSeconds() - c0;
  return ok;
}

//------------------------------------------------------------------------------
bool vtkPSLStripeCompositer::Place(
  int rank, const std::uint8_t* data, std::size_t size, int width, int height)
{
  auto fail = [&](const std::string& why) {
    this->Errors += "rank " + std::to_string(rank) + ": " + why + "\n";
    return false;
  };
  if (size < FrameHeader || std::memcmp(data, "PSLS", 4) != 0)
  {
    return fail("stripe message malformed (" + std::to_string(size) + " bytes)");
  }
  const std::uint32_t repLen = GetU32(data + 4);
  const std::uint32_t kind = GetU32(data + 8);
  if (repLen > size - FrameHeader)
  {
    return fail("stripe message truncated");
  }
  this->Reports[rank].assign(reinterpret_cast<const char*>(data + FrameHeader), repLen);
  const std::uint8_t* p = data + FrameHeader + repLen;
  const std::size_t ps = size - FrameHeader - repLen;
  if (kind == KindEmpty)
  {
    return ps == 0 ? true : fail("empty stripe with trailing bytes");
  }
  if (kind == KindRaw)
  {
    if (ps < 12)
    {
      return fail("raw stripe truncated");
    }
    const std::uint32_t b = GetU32(p), e = GetU32(p + 4), w = GetU32(p + 8);
    if (w != static_cast<std::uint32_t>(width) || b > e || e > static_cast<std::uint32_t>(height))
    {
      return fail("raw stripe does not fit the image");
    }
    const std::size_t px = static_cast<std::size_t>(e - b) * w;
    if (ps != 12 + 8 * px)
    {
      return fail("raw stripe has the wrong size");
    }
    this->RawBytes[rank] = 8.0 * static_cast<double>(px);
    std::vector<float>& d = this->Scratch->Depth;
    d.resize(px);
    std::memcpy(d.data(), p + 12 + 4 * px, 4 * px);
    this->PlaceRows(static_cast<int>(b), static_cast<int>(e), width, p + 12, d.data());
    return true;
  }
  if (kind != KindTile)
  {
    return fail("unknown stripe payload kind " + std::to_string(kind));
  }
  psl::TileHeader th;
  std::vector<float>& values = this->Scratch->Values;
  std::vector<std::uint8_t>& mask = this->Scratch->Mask;
  std::string err;
  if (!psl::DecodeTile(
        p, ps, th, values, mask, err, 1.0f, psl::TileLimits(), &this->Scratch->Codec))
  {
    return fail("stripe rejected: " + err);
  }
  if (th.Channels != 2 || th.X0 != 0 || th.Width != width || th.Y0 + th.Height > height)
  {
    return fail("stripe does not fit the image");
  }
  const std::size_t px = static_cast<std::size_t>(th.Width) * th.Height;
  this->RawBytes[rank] = 8.0 * static_cast<double>(px);
  // uncovered pixels were decoded with depth 1 (the fill value); their colour is not used
  const std::size_t o = static_cast<std::size_t>(th.Y0) * width;
  for (int y = 0; y < th.Height; ++y)
  {
    const std::size_t row = static_cast<std::size_t>(y) * width;
    int first = -1, last = -1;
    for (int x = 0; x < width; ++x)
    {
      const std::size_t i = row + x;
      std::memcpy(&this->RGBA[4 * (o + i)], &values[2 * i], 4);
      this->Depth[o + i] = values[2 * i + 1];
      if (mask[i])
      {
        first = first < 0 ? x : first;
        last = x;
      }
    }
    this->MarkRow(th.Y0 + y, first, last);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::MarkRow(int y, int firstCovered, int lastCovered)
{
  this->RowWritten[y] = 1;
  this->RowSpans[2 * y] = firstCovered >= 0 ? firstCovered : 0;
  this->RowSpans[2 * y + 1] = firstCovered >= 0 ? lastCovered + 1 : 0;
  if (firstCovered >= 0)
  {
    this->RowsReceived[0] = std::min(this->RowsReceived[0], y);
    this->RowsReceived[1] = std::max(this->RowsReceived[1], y + 1);
    this->ColumnsReceived[0] = std::min(this->ColumnsReceived[0], firstCovered);
    this->ColumnsReceived[1] = std::max(this->ColumnsReceived[1], lastCovered + 1);
  }
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::PlaceRows(
  int rowBegin, int rowEnd, int width, const unsigned char* rgba, const float* depth)
{
  for (int y = rowBegin; y < rowEnd; ++y)
  {
    const std::size_t src = static_cast<std::size_t>(y - rowBegin) * width;
    const std::size_t dst = static_cast<std::size_t>(y) * width;
    std::memcpy(&this->RGBA[4 * dst], rgba + 4 * src, 4 * static_cast<std::size_t>(width));
    int first = -1, last = -1;
    for (int x = 0; x < width; ++x)
    {
      const float d = depth[src + x];
      const bool c = d < 1.0f;
      this->Depth[dst + x] = c ? d : 1.0f; // uncovered (or NaN): 1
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
void vtkPSLStripeCompositer::FinishRows(int width)
{
  // rows of the assembled range that no stripe wrote this frame hold an older frame: clear them
  for (int y = this->RowsReceived[0]; y < this->RowsReceived[1]; ++y)
  {
    if (!this->RowWritten[y])
    {
      std::fill_n(&this->Depth[static_cast<std::size_t>(y) * width], width, 1.0f);
      this->RowSpans[2 * y] = this->RowSpans[2 * y + 1] = 0;
    }
  }
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::SetStripeBoundaries(const int* boundaries, int count)
{
  this->Boundaries.assign(boundaries, boundaries + std::max(count, 0));
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::CompositeBuffer(
  vtkDataArray* pBuf, vtkFloatArray* zBuf, vtkDataArray*, vtkFloatArray*)
{
  auto* rgba = vtkUnsignedCharArray::SafeDownCast(pBuf);
  const int n = this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
  const int rank = this->Controller ? this->Controller->GetLocalProcessId() : 0;
  const bool valid = rgba && zBuf && rgba->GetNumberOfComponents() == 4 &&
                     static_cast<int>(this->Boundaries.size()) == n + 1 &&
                     this->Boundaries.back() > 0 &&
                     rgba->GetNumberOfTuples() == zBuf->GetNumberOfTuples() &&
                     zBuf->GetNumberOfTuples() % this->Boundaries.back() == 0;
  if (!valid)
  {
    vtkErrorMacro("CompositeBuffer needs RGBA unsigned char and float depth buffers of equal size "
                  "and SetStripeBoundaries() with one stripe per process; sending nothing.");
    this->GatherStripes(0, 0, 0, 0, nullptr, nullptr, "error=invalid CompositeBuffer arguments");
    return;
  }
  const int h = this->Boundaries.back();
  const int w = static_cast<int>(zBuf->GetNumberOfTuples() / h);
  const int b = this->Boundaries[rank], e = this->Boundaries[rank + 1];
  const std::size_t o = static_cast<std::size_t>(b) * w;
  this->GatherStripes(w, h, b, e, rgba->GetPointer(0) + 4 * o, zBuf->GetPointer(0) + o, "");
  if (rank == 0)
  {
    // covered pixels of every stripe replace the root's; background pixels (depth 1) keep the
    // root's values (only covered pixels travel)
    unsigned char* pc = rgba->GetPointer(0);
    float* pz = zBuf->GetPointer(0);
    const std::size_t end = static_cast<std::size_t>(this->RowsReceived[1]) * w;
    for (std::size_t i = static_cast<std::size_t>(this->RowsReceived[0]) * w; i < end; ++i)
    {
      if (this->Depth[i] < 1.0f)
      {
        pz[i] = this->Depth[i];
        std::memcpy(pc + 4 * i, &this->RGBA[4 * i], 4);
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CompressStripes: " << this->CompressStripes << "\n";
  os << indent << "LastBytesSent: " << this->LastBytesSent << "\n";
  os << indent << "LastRawBytes: " << this->LastRawBytes << "\n";
  os << indent << "LastEncodeTime: " << this->LastEncodeTime << "\n";
  os << indent << "LastDecodeTime: " << this->LastDecodeTime << "\n";
}
