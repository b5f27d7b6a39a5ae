// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLStripeCompositer.h"
#include "vtkPSLStripeCompositerInternals.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkUnsignedCharArray.h"

#include "psl_bricks.h"
#include "psl_clock.h"
#include "psl_field.h"
#include "psl_lic_reference.h"
#include "psl_pixel_balancer.h"
#include "psl_rank_report.h"
#include "psl_stage_plan.h"
#include "psl_stripe_image.h"
#include "psl_stripes.h"
#include "psl_tile_codec.h"

#include <algorithm>
#include <cstring>
#include <ostream>

namespace {
// Rows of the blocks a rasteriser shades together (llvmpipe: 4x4 stamps, run as 4x2 halves).
// Stripe boundaries and buffer zones are multiples of it, so that no stripe pays for rows of its
// neighbours (about 5% of the LIC stage of a 40-row stripe otherwise, measured).
constexpr int BlockRows = 2;

// The frame header's slots (BeginFrame()).
enum HeaderSlot
{
  H_W = 0,
  H_H,
  H_CAM, // 16 camera values: position, focal point, view up, view angle, clipping range,
         // parallel projection, parallel scale, (2 spare)
  H_HAVE_NEXT = H_CAM + 16,
  H_SETTINGS // then the settings, then n + 1 boundaries
};

}

vtkStandardNewMacro(vtkPSLStripeCompositer);

vtkPSLStripeCompositer::vtkPSLStripeCompositer()
  : Scratch(new ScratchBuffers)
  , Frame(new FrameState)
  , Transport(new vtkPSLRankTransport)
{}
vtkPSLStripeCompositer::~vtkPSLStripeCompositer() = default;

//------------------------------------------------------------------------------
vtkPSLRankTransport& vtkPSLStripeCompositer::Ranks()
{
  this->Transport->Use(this->Controller, this->SleepWhileWaiting);
  return *this->Transport;
}

//------------------------------------------------------------------------------
bool vtkPSLStripeCompositer::GatherStripes(int width, int height, int rowBegin, int rowEnd,
  const unsigned char* rgba, const float* depth, psl::RankReport& report)
{
  vtkPSLRankTransport& net = this->Ranks();
  const int n = net.GetSize();
  const int rank = net.GetRank();
  width = std::max(width, 0);
  height = std::max(height, 0);
  rowBegin = std::min(std::max(rowBegin, 0), height);
  rowEnd = std::min(std::max(rowEnd, rowBegin), height);
  if (!rgba || !depth)
  {
    rowEnd = rowBegin;
  }
  ScratchBuffers& sb = *this->Scratch;
  this->LastBytesSent = 0;
  this->LastRawBytes = 8.0 * static_cast<double>(rowEnd - rowBegin) * width;
  this->LastEncodeTime = this->LastEncodeCPUTime = 0;
  this->LastDecodeTime = this->LastDecodeCPUTime = 0;
  this->Errors.clear();
  this->Frame->Reports.assign(n, psl::RankReport());
  this->BytesReceived.assign(n, 0.0);
  this->RawBytes.assign(n, 0.0);
  if (rank == 0)
  {
    sb.Image.Begin(width, height);
  }
  if (n <= 1)
  {
    // one process: place the local stripe, nothing travels
    this->Frame->Reports[0] = report;
    this->RawBytes[0] = this->LastRawBytes;
    sb.Image.PlaceRows(rowBegin, rowEnd, rgba, depth);
    sb.Image.Finish();
    return true;
  }
  // every rank except the root encodes its stripe (the root's own is placed directly)
  sb.Message.clear();
  if (rank != 0)
  {
    const double t0 = psl::WallSeconds(), c0 = psl::CpuSeconds();
    std::string error;
    const psl::StripeKind kind = psl::EncodeStripePayload(
      width, rowBegin, rowEnd, rgba, depth, this->CompressStripes, sb.Codec, error);
    this->LastEncodeTime = psl::WallSeconds() - t0;
    this->LastEncodeCPUTime = psl::CpuSeconds() - c0;
    report.CpuTimes["encode"] = this->LastEncodeCPUTime;
    report.WallTimes["encode"] = this->LastEncodeTime;
    if (!error.empty())
    {
      report.AddError(error);
    }
    psl::FrameStripeMessage(kind, report.Serialize(), sb.Codec, sb.Message);
    this->LastBytesSent = static_cast<double>(sb.Message.size());
  }
  this->Trace("GatherStripes");
  // the gather (collective on every path)
  std::vector<vtkIdType> sizes, offsets;
  net.GatherToRoot(sb.Message, sb.Gathered, sizes, offsets);
  if (rank != 0)
  {
    return true;
  }
  // the root places its own stripe, then decodes and places the others'
  const double t0 = psl::WallSeconds(), c0 = psl::CpuSeconds();
  this->Frame->Reports[0] = report;
  this->RawBytes[0] = this->LastRawBytes;
  sb.Image.PlaceRows(rowBegin, rowEnd, rgba, depth);
  bool ok = true;
  for (int r = 1; r < n; ++r)
  {
    this->BytesReceived[r] = static_cast<double>(sizes[r]);
    ok = this->Place(r, sb.Gathered.data() + offsets[r], static_cast<std::size_t>(sizes[r])) && ok;
  }
  sb.Image.Finish();
  this->LastDecodeTime = psl::WallSeconds() - t0;
  this->LastDecodeCPUTime = psl::CpuSeconds() - c0;
  return ok;
}

//------------------------------------------------------------------------------
bool vtkPSLStripeCompositer::Place(int rank, const std::uint8_t* data, std::size_t size)
{
  // the report first (a stripe whose pixels are rejected still reports its rank's stage times
  // and errors), then the pixels
  ScratchBuffers& sb = *this->Scratch;
  psl::StripeReport where;
  std::string error;
  const bool placed =
    sb.Image.PlaceMessage(data, size, where, this->RawBytes[rank], error, sb.Codec);
  std::string why;
  const bool reported = where.Data && psl::RankReport::Deserialize(
                                        where.Data, where.Size, this->Frame->Reports[rank], why);
  if (!placed || !reported)
  {
    this->Errors +=
      "rank " + std::to_string(rank) + ": " +
      (placed ? "report rejected: " + (why.empty() ? std::string("missing") : why) : error) + "\n";
  }
  return placed && reported;
}

//------------------------------------------------------------------------------
const std::vector<unsigned char>& vtkPSLStripeCompositer::GetAssembledRGBA() const
{
  return this->Scratch->Image.RGBA();
}
const std::vector<float>& vtkPSLStripeCompositer::GetAssembledDepth() const
{
  return this->Scratch->Image.Depth();
}
int vtkPSLStripeCompositer::GetAssembledRowBegin() const
{
  return this->Scratch->Image.RowBegin();
}
int vtkPSLStripeCompositer::GetAssembledRowEnd() const
{
  return this->Scratch->Image.RowEnd();
}
int vtkPSLStripeCompositer::GetAssembledColumnBegin() const
{
  return this->Scratch->Image.ColumnBegin();
}
int vtkPSLStripeCompositer::GetAssembledColumnEnd() const
{
  return this->Scratch->Image.ColumnEnd();
}
const std::vector<int>& vtkPSLStripeCompositer::GetAssembledRowSpans() const
{
  return this->Scratch->Image.RowSpans();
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
  const int n = this->Ranks().GetSize();
  const int rank = this->Ranks().GetRank();
  const bool valid = rgba && zBuf && rgba->GetNumberOfComponents() == 4 &&
                     static_cast<int>(this->Boundaries.size()) == n + 1 &&
                     this->Boundaries.back() > 0 &&
                     rgba->GetNumberOfTuples() == zBuf->GetNumberOfTuples() &&
                     zBuf->GetNumberOfTuples() % this->Boundaries.back() == 0;
  if (!valid)
  {
    vtkErrorMacro("CompositeBuffer needs RGBA unsigned char and float depth buffers of equal size "
                  "and SetStripeBoundaries() with one stripe per process; sending nothing.");
    psl::RankReport report;
    report.Rank = rank;
    report.Error = "invalid CompositeBuffer arguments";
    this->GatherStripes(0, 0, 0, 0, nullptr, nullptr, report);
    return;
  }
  const int h = this->Boundaries.back();
  const int w = static_cast<int>(zBuf->GetNumberOfTuples() / h);
  const int b = this->Boundaries[rank], e = this->Boundaries[rank + 1];
  const std::size_t o = static_cast<std::size_t>(b) * w;
  psl::RankReport report;
  report.Rank = rank;
  report.OwnBegin = b;
  report.OwnEnd = e;
  this->GatherStripes(w, h, b, e, rgba->GetPointer(0) + 4 * o, zBuf->GetPointer(0) + o, report);
  if (rank == 0)
  {
    // covered pixels of every stripe replace the root's; background pixels (depth 1) keep the
    // root's values (only covered pixels travel)
    unsigned char* pc = rgba->GetPointer(0);
    float* pz = zBuf->GetPointer(0);
    const psl::StripeImage& image = this->Scratch->Image;
    const std::size_t end = static_cast<std::size_t>(image.RowEnd()) * w;
    for (std::size_t i = static_cast<std::size_t>(image.RowBegin()) * w; i < end; ++i)
    {
      if (image.Depth()[i] < 1.0f)
      {
        pz[i] = image.Depth()[i];
        std::memcpy(pc + 4 * i, &image.RGBA()[4 * i], 4);
      }
    }
  }
}

//------------------------------------------------------------------------------
const psl::RowRange& vtkPSLStripeCompositer::GetOwnRows() const
{
  return this->Frame->Own;
}
const psl::RowRange& vtkPSLStripeCompositer::GetProjectedRows() const
{
  return this->Frame->Proj;
}
const psl::RankReport& vtkPSLStripeCompositer::GetReport(int rank) const
{
  static const psl::RankReport none;
  return rank >= 0 && rank < static_cast<int>(this->Frame->Reports.size())
           ? this->Frame->Reports[rank]
           : none;
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::BeginFrame(vtkCamera* cam, int& width, int& height,
  std::vector<double>& settings, int balancing, bool& settingsDiffered)
{
  ++this->FrameCount;
  this->Trace("BeginFrame");
  vtkPSLRankTransport& net = this->Ranks();
  const int n = net.GetSize();
  const int rank = net.GetRank();
  const int nSettings = static_cast<int>(settings.size());
  const int hBoundaries = H_SETTINGS + nSettings;
  std::vector<double> header(hBoundaries + n + 1, 0.0);
  FrameState& F = *this->Frame;
  if (rank == 0)
  {
    header[H_W] = width;
    header[H_H] = height;
    cam->GetPosition(&header[H_CAM]);
    cam->GetFocalPoint(&header[H_CAM + 3]);
    cam->GetViewUp(&header[H_CAM + 6]);
    header[H_CAM + 9] = cam->GetViewAngle();
    cam->GetClippingRange(&header[H_CAM + 10]);
    header[H_CAM + 12] = cam->GetParallelProjection();
    header[H_CAM + 13] = cam->GetParallelScale();
    std::copy(settings.begin(), settings.end(), header.begin() + H_SETTINGS);
    const std::vector<int>& next = F.Balancing.TimePlan();
    const bool haveNext =
      balancing == TIME_BASED && F.Balancing.HasTimePlan(n) && next.back() == height;
    header[H_HAVE_NEXT] = haveNext;
    for (int r = 0; haveNext && r <= n; ++r)
    {
      header[hBoundaries + r] = next[r];
    }
  }
  this->ReductionsDone = 0;
  net.WaitForAll();
  net.Broadcast(header.data(), static_cast<vtkIdType>(header.size()));
  width = static_cast<int>(header[H_W]);
  height = static_cast<int>(header[H_H]);
  settingsDiffered = false;
  // the root's plan for this frame (time based), used by PlanStripes()
  std::vector<int> next;
  if (header[H_HAVE_NEXT] != 0)
  {
    for (int r = 0; r <= n; ++r)
    {
      next.push_back(static_cast<int>(header[hBoundaries + r]));
    }
  }
  F.Balancing.SetTimePlan(next);
  if (rank == 0)
  {
    return;
  }
  cam->SetPosition(&header[H_CAM]);
  cam->SetFocalPoint(&header[H_CAM + 3]);
  cam->SetViewUp(&header[H_CAM + 6]);
  cam->SetViewAngle(header[H_CAM + 9]);
  cam->SetClippingRange(&header[H_CAM + 10]);
  cam->SetParallelProjection(header[H_CAM + 12] != 0);
  cam->SetParallelScale(header[H_CAM + 13]);
  const std::vector<double> root(header.begin() + H_SETTINGS, header.begin() + hBoundaries);
  settingsDiffered = root != settings;
  settings = root;
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::PlanStripes(
  const StripeRequest& r, const CountFunction& count, std::string& error, psl::StagePlan& plan)
{
  FrameState& F = *this->Frame;
  const int n = this->Ranks().GetSize();
  const int rank = this->Ranks().GetRank();
  const int minH = std::max(1, r.MinimumHeight);
  F.Request = r;
  this->Width = r.Width;
  std::vector<int> b;
  if (r.Balancing == PIXEL_COUNTING)
  {
    b = this->PixelCountBoundaries(r, count, error, plan);
  }
  else if (r.Balancing == TIME_BASED && F.Balancing.HasTimePlan(n))
  {
    b = F.Balancing.TimePlan();
    plan.Add("balance", psl::StageStatus::Note)
      << "time based (damping " << r.TimeBalanceDamping << ", from the last frame's stage times)";
  }
  else
  {
    b = psl::StaticBoundaries(r.Height, n, minH);
    plan.Add("balance", psl::StageStatus::Note)
      << (r.Balancing == TIME_BASED ? "time based, first frame: static" : "static")
      << " (equal heights)";
  }
  // stripes start and end on the rasteriser's blocks of rows of their render targets
  if (r.Height >= 4 * n)
  {
    b = psl::AlignBoundaries(b, BlockRows);
  }
  this->Boundaries = b;
  F.Own = psl::StripeRows(b, rank);
  this->Zone = psl::AlignUp(std::max(0, r.ZoneRows), BlockRows);
  F.Proj = psl::ProjectedRows(b, rank, this->Zone);
  F.Halo = psl::PlanHalo(b, rank, std::min(r.HaloRows, this->Zone));
  plan.Add("stripe", psl::StageStatus::Note)
    << "rows " << F.Own.Begin << ".." << F.Own.End << ", projected " << F.Proj.Begin << ".."
    << F.Proj.End << " (buffer zone " << this->Zone << " rows where a neighbour exists)";
  if (r.HaloRows > 0)
  {
    plan.Add("halo", psl::StageStatus::Note)
      << "the enhanced LIC's first pass: " << r.HaloRows << " rows beyond the stripe from "
      << F.Halo.Receives.size() << " transfer(s), " << F.Halo.Sends.size()
      << " sent (instead of computing them)";
  }
}

//------------------------------------------------------------------------------
std::vector<int> vtkPSLStripeCompositer::PixelCountBoundaries(
  const StripeRequest& r, const CountFunction& count, std::string& error, psl::StagePlan& plan)
{
  this->Trace("PlanStripes (pixel counting)");
  // Replicated surfaces: the root alone renders the down-sampled count and broadcasts the
  // boundaries (the other ranks skip the count). Distributed surfaces: every rank counts its own
  // pieces and the root sums the counts (a reduction every rank joins, failed or not).
  vtkPSLRankTransport& net = this->Ranks();
  FrameState& F = *this->Frame;
  const int n = net.GetSize();
  const int rank = net.GetRank();
  const int f = std::max(1, r.PixelCountFactor);
  const int cw = std::max(1, (r.Width + f - 1) / f);
  const int ch = std::max(1, (r.Height + f - 1) / f);
  std::vector<double> bb(n + 1, 0.0), rows(ch, 0.0);
  std::string method;
  if ((rank == 0 || r.Distributed) && error.empty() && !count(cw, ch, rows, method, error))
  {
    rows.assign(ch, 0.0);
  }
  if (r.Distributed)
  {
    std::vector<double> sum(ch, 0.0);
    net.WaitForAll();
    net.SumToRoot(rows.data(), sum.data(), ch);
    rows.swap(sum);
  }
  if (rank == 0)
  {
    double total = 0;
    for (double v : rows)
    {
      total += v;
    }
    const std::vector<int> bi =
      F.Balancing.PixelCountPlan(rows, cw, r.Width, r.Height, n, r.MinimumHeight);
    std::copy(bi.begin(), bi.end(), bb.begin());
    plan.Add("balance", psl::StageStatus::Note)
      << "pixel counting (" << (r.Distributed ? "every rank its pieces, summed" : "root") << ": "
      << cw << "x" << ch << " unshaded " << method << " render, 1/" << f << " per dimension, "
      << total << " covered; measured correction up to " << F.Balancing.LargestCorrection()
      << " px a rank)";
  }
  else if (!r.Distributed)
  {
    plan.Add("count", psl::StageStatus::Skipped)
      << "skipped (the root counts; every rank holds the whole scene)";
  }
  net.WaitForAll();
  net.Broadcast(bb.data(), n + 1);
  if (rank != 0)
  {
    plan.Add("balance", psl::StageStatus::Note) << "pixel counting (boundaries from the root)";
  }
  return std::vector<int>(bb.begin(), bb.end());
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::AllReduceHistogram(
  unsigned long long* counts, int n, psl::HaloRows* halo)
{
  this->Trace("AllReduceHistogram");
  const bool first = this->ReductionsDone++ == 0;
  vtkPSLRankTransport& net = this->Ranks();
  if (net.GetSize() <= 1)
  {
    return;
  }
  std::vector<unsigned long long> in(counts, counts + n);
  net.WaitForAll();
  net.SumToAll(in.data(), counts, n);
  if (first)
  {
    this->ExchangeHalo(halo);
  }
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::ExchangeHalo(psl::HaloRows* halo)
{
  // Point to point, the same plan on every rank (psl::PlanHalo): every send has its receive.
  const psl::HaloPlan& plan = this->Frame->Halo;
  if (plan.Sends.empty() && plan.Receives.empty())
  {
    return;
  }
  this->Trace("ExchangeHalo");
  const int w = this->Frame->Request.Width;
  const int ownBegin = this->Frame->Own.Begin;
  const int tag = 0x50534c48; // "PSLH"
  psl::HaloRows none;
  psl::HaloRows& h = halo ? *halo : none;
  h.Received = plan.Receives;
  h.Data.assign(plan.Receives.size(), std::vector<float>());
  std::vector<std::vector<float>> uncovered(h.Own ? 0 : plan.Sends.size());
  std::vector<vtkPSLRankTransport::Receive> receives;
  std::vector<vtkPSLRankTransport::Send> sends;
  for (std::size_t i = 0; i < plan.Receives.size(); ++i)
  {
    const psl::RowTransfer& t = plan.Receives[i];
    h.Data[i].resize(static_cast<std::size_t>(t.Rows.Size()) * w);
    receives.push_back({ t.Peer, h.Data[i].data(), h.Data[i].size() * sizeof(float) });
  }
  for (std::size_t i = 0; i < plan.Sends.size(); ++i)
  {
    const psl::RowTransfer& t = plan.Sends[i];
    const int len = t.Rows.Size() * w;
    const float* data = nullptr;
    if (h.Own)
    {
      data = h.Own + static_cast<std::size_t>(t.Rows.Begin - ownBegin) * w;
    }
    else
    {
      uncovered[i].assign(static_cast<std::size_t>(len), -1.0f);
      data = uncovered[i].data();
    }
    sends.push_back({ t.Peer, data, static_cast<std::size_t>(len) * sizeof(float) });
  }
  this->Ranks().Exchange(receives, sends, tag);
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::JoinReductions(int expected, int n)
{
  // collectives this rank did not reach (failure or empty stripe): join them with no data
  while (this->ReductionsDone < expected)
  {
    std::vector<unsigned long long> none(n, 0);
    this->AllReduceHistogram(none.data(), n);
  }
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::FinishFrame(
  const RootOutcome& root, std::string& status, std::string& warnings, std::vector<int>& failedRows)
{
  FrameState& F = *this->Frame;
  const int n = static_cast<int>(F.Reports.size());
  const int W = this->Width;
  const int H = this->Boundaries.empty() ? 0 : this->Boundaries.back();
  status.clear();
  warnings.clear();
  failedRows.clear();
  bool allRowsFailed = false; // a piece or a stripe lost on the way: every row
  if (!root.CompositeError.empty())
  {
    // reported to every rank with the frame's status, never thrown past a collective
    status += "rank 0: composite failed: " + root.CompositeError + "\n";
    allRowsFailed = true;
  }
  if (!root.Error.empty())
  {
    status += "rank 0: " + root.Error + "\n";
    failedRows.insert(failedRows.end(), { F.Own.Begin, F.Own.End });
    allRowsFailed = allRowsFailed || root.ErrorEverywhere;
  }
  this->RankStats.assign(n, vtkPSLRankStatistics());
  std::vector<std::vector<double>> profiles(n);
  double props = 0, empty = 0;
  for (int r = 0; r < n; ++r)
  {
    const psl::RankReport& rep = F.Reports[r];
    vtkPSLRankStatistics& st = this->RankStats[r];
    st.OwnRows[0] = rep.OwnBegin;
    st.OwnRows[1] = rep.OwnEnd;
    st.ProjectedRows[0] = rep.ProjBegin;
    st.ProjectedRows[1] = rep.ProjEnd;
    st.StageSeconds = rep.WallTimes;
    st.StageCPUSeconds = rep.CpuTimes;
    st.BrickBytes = rep.BrickBytes;
    st.VolumeTextureBytes = rep.VolumeTextureBytes;
    st.VolumeHostBytes = rep.VolumeHostBytes;
    st.PeakRSSBytes = rep.PeakRSSBytes;
    for (const std::string& wline : rep.Warnings)
    {
      warnings += "rank " + std::to_string(r) + ": " + wline + "\n";
    }
    profiles[r].assign(rep.Profile.begin(), rep.Profile.end());
    props += rep.LICProps;
    empty += rep.EmptyLICProps;
    st.BytesReceived =
      r < static_cast<int>(this->BytesReceived.size()) ? this->BytesReceived[r] : 0.0;
    // what the stripe would take raw (RGBA8 + float depth of every owned pixel)
    st.RawBytes = r == 0 ? 0.0 : 8.0 * W * (rep.OwnEnd - rep.OwnBegin);
    if (r > 0 && !rep.Error.empty())
    {
      status += "rank " + std::to_string(r) + ": " + rep.Error + "\n";
      const psl::RowRange rr = psl::StripeRows(this->Boundaries, r);
      failedRows.insert(failedRows.end(), { rr.Begin, rr.End });
      // (a failed exchange: its pieces are missing from every stripe they reach)
      allRowsFailed = allRowsFailed || rep.ErrorEverywhere;
    }
  }
  if (props == 0 && empty > 0 && warnings.empty())
  {
    warnings =
      "Surface LIC: every LIC surface is empty on every rank (nothing to draw with LIC).\n";
  }
  if (n > 0)
  {
    vtkPSLRankStatistics& st = this->RankStats[0];
    for (const auto& kv : root.CpuTimes)
    {
      st.StageCPUSeconds[kv.first] = kv.second;
    }
    for (const auto& kv : root.WallTimes)
    {
      st.StageSeconds[kv.first] = kv.second;
    }
    st.StageCPUSeconds["decode"] = this->LastDecodeCPUTime;
    st.StageSeconds["decode"] = this->LastDecodeTime;
  }
  if (!root.Gathered)
  {
    status += this->Errors;
    allRowsFailed = true; // a stripe that could not be received or decoded
  }
  if (allRowsFailed)
  {
    failedRows = { 0, H };
  }
  this->UpdateBalancers(profiles);
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::UpdateBalancers(const std::vector<std::vector<double>>& measured)
{
  // the balancer's own cost: the root's stage "balance"
  const double wall0 = psl::WallSeconds(), cpu0 = psl::CpuSeconds();
  FrameState& F = *this->Frame;
  const StripeRequest& req = F.Request;
  const int n = static_cast<int>(this->RankStats.size());
  std::vector<std::map<std::string, double>*> cpu(n);
  for (int r = 0; r < n; ++r)
  {
    cpu[r] = &this->RankStats[r].StageCPUSeconds;
  }
  const std::vector<double> work =
    F.Balancing.Update(req.Balancing == PIXEL_COUNTING, req.Balancing == TIME_BASED,
      this->Boundaries, cpu, measured, req.Width, req.TimeBalanceDamping, req.MinimumHeight);
  for (int r = 0; r < n; ++r)
  {
    this->RankStats[r].WorkSeconds = work[r];
  }
  if (n > 0)
  {
    this->RankStats[0].StageCPUSeconds["balance"] = psl::CpuSeconds() - cpu0;
    this->RankStats[0].StageSeconds["balance"] = psl::WallSeconds() - wall0;
  }
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::BroadcastStatus(
  std::string& status, std::string& warnings, std::vector<int>& failedRows)
{
  this->Trace("BroadcastStatus");
  vtkPSLRankTransport& net = this->Ranks();
  const int rank = net.GetRank();
  const std::size_t cap = std::size_t(1) << 20;
  auto cut = [cap](std::string& s) {
    if (s.size() > cap)
    {
      const std::size_t left = s.size() - cap;
      s.resize(cap);
      s += "\n(" + std::to_string(left) + " more bytes left out)\n";
    }
  };
  if (rank == 0)
  {
    cut(status);
    cut(warnings);
  }
  // the lengths first, then the texts and the rows whole
  vtkIdType lens[3] = { static_cast<vtkIdType>(status.size()),
    static_cast<vtkIdType>(warnings.size()), static_cast<vtkIdType>(failedRows.size()) };
  net.WaitForAll();
  net.Broadcast(lens, 3);
  std::vector<char> text(static_cast<std::size_t>(lens[0] + lens[1]) + 1, 0);
  if (rank == 0)
  {
    std::copy(status.begin(), status.end(), text.begin());
    std::copy(warnings.begin(), warnings.end(), text.begin() + lens[0]);
  }
  failedRows.resize(static_cast<std::size_t>(lens[2]));
  if (lens[0] + lens[1] > 0)
  {
    net.Broadcast(text.data(), lens[0] + lens[1]);
  }
  if (lens[2] > 0)
  {
    net.Broadcast(failedRows.data(), lens[2]);
  }
  status.assign(text.data(), static_cast<std::size_t>(lens[0]));
  warnings.assign(text.data() + lens[0], static_cast<std::size_t>(lens[1]));
  this->Trace("frame done");
}

//------------------------------------------------------------------------------
bool vtkPSLStripeCompositer::AnyRank(bool flag)
{
  return this->Ranks().AnyRank(flag);
}

//------------------------------------------------------------------------------
bool vtkPSLStripeCompositer::BroadcastImage(
  bool& share, int& w, int& h, std::vector<unsigned char>& rgba, std::vector<float>& depth)
{
  vtkPSLRankTransport& net = this->Ranks();
  const bool root = net.GetRank() == 0;
  const std::size_t n = static_cast<std::size_t>(std::max(w, 0)) * std::max(h, 0);
  int header[3] = { share && (!root || (rgba.size() == 4 * n && depth.size() == n)) ? 1 : 0, w, h };
  net.Broadcast(header, 3);
  share = header[0] != 0;
  w = header[1];
  h = header[2];
  if (!share)
  {
    return false;
  }
  const std::size_t count = static_cast<std::size_t>(w) * h;
  rgba.resize(4 * count);
  depth.resize(count);
  net.Broadcast(rgba.data(), static_cast<vtkIdType>(rgba.size()));
  net.Broadcast(depth.data(), static_cast<vtkIdType>(depth.size()));
  return true;
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::Trace(const char* what)
{
  vtkVLogF(CollectiveLogVerbosity, "frame %lld: %s", this->FrameCount, what);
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
  os << indent << "SleepWhileWaiting: " << this->SleepWhileWaiting << "\n";
  os << indent << "Stripe boundaries:";
  for (int v : this->Boundaries)
  {
    os << " " << v;
  }
  os << " (buffer zone " << this->Zone << " rows)\n";
  os << indent << "LastPieceBytesSent: " << this->LastPieceBytesSent << "\n";
}
