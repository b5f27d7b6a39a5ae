// SPDX-License-Identifier: BSD-3-Clause
// vtkPSLStripeCompositer, sort-last: every rank's bricks to everyone, the pieces of the projected
// field to the stripes they reach, their depth compositing (the rest: vtkPSLStripeCompositer.cxx).
#include "vtkPSLStripeCompositer.h"
#include "vtkPSLStripeCompositerInternals.h"

#include "psl_bricks.h"
#include "psl_clock.h"
#include "psl_field.h"
#include "psl_tile_codec.h"

#include <algorithm>
#include <cstring>

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::ShareBricks(
  const std::vector<double>& mine, std::vector<psl::BrickGrid>& grids, std::size_t& firstMine)
{
  this->Trace("ShareBricks");
  vtkPSLRankTransport& net = this->Ranks();
  const int n = net.GetSize();
  const int rank = net.GetRank();
  const int per = 12;
  std::vector<vtkIdType> lens, offs;
  std::vector<double> all;
  net.AllGatherVariable(mine, all, lens, offs);
  grids.clear();
  firstMine = 0;
  for (int r = 0; r < n; ++r)
  {
    if (r == rank)
    {
      firstMine = grids.size();
    }
    for (vtkIdType k = 0; k < lens[r] / per; ++k)
    {
      const double* d = all.data() + offs[r] + per * k;
      psl::BrickGrid g;
      g.Rank = r;
      for (int a = 0; a < 3; ++a)
      {
        g.E.Lo[a] = static_cast<int>(d[2 * a]);
        g.E.Hi[a] = static_cast<int>(d[2 * a + 1]);
        g.Origin[a] = d[6 + a];
        g.Spacing[a] = d[9 + a];
      }
      grids.push_back(g);
    }
  }
}

//------------------------------------------------------------------------------
void vtkPSLStripeCompositer::PackPieces(
  const psl::ProjectedField& field, const psl::RowRange& reach, int W, std::string& error)
{
  // one piece for every stripe the projection reaches: its projected rows, covered pixels only
  FrameState& F = *this->Frame;
  ScratchBuffers& sb = *this->Scratch;
  const int n = this->Ranks().GetSize();
  F.PiecesOut.resize(n);
  for (int t = 0; t < n; ++t)
  {
    F.PiecesOut[t].clear();
    const psl::RowRange pt = psl::ProjectedRows(this->Boundaries, t, this->Zone);
    int r0 = std::max(pt.Begin, reach.Begin), r1 = std::min(pt.End, reach.End);
    if (r1 <= r0)
    {
      continue;
    }
    // only the rows with covered pixels travel
    const std::size_t off = static_cast<std::size_t>(W) * (r0 - reach.Begin);
    int first = 0, tileRows = 0;
    if (!psl::PackCoveredRows(field.Depth.data() + off, W, r1 - r0,
          { { field.Vectors.data() + 2 * off, 8 }, { field.Colors.data() + 4 * off, 4 },
            { field.Depth.data() + off, 4 } },
          sb.Codec.Values, sb.Codec.Mask, first, tileRows))
    {
      continue;
    }
    psl::TileHeader th;
    th.Y0 = r0 + first;
    th.Width = W;
    th.Height = tileRows;
    th.Channels = 4;
    std::string err;
    if (!psl::EncodeTile(th, sb.Codec.Values.data(), sb.Codec.Mask.data(), F.PiecesOut[t], err,
          psl::TileEncodeOptions(), &sb.Codec.Codec))
    {
      F.PiecesOut[t].clear();
      error = "brick piece encoding failed: " + err;
    }
  }
}

//------------------------------------------------------------------------------
int vtkPSLStripeCompositer::ExchangeField(
  psl::ProjectedField& field, const psl::RowRange& reach, bool projected, int W, std::string& error)
{
  this->Trace("ExchangeField");
  vtkPSLRankTransport& net = this->Ranks();
  FrameState& F = *this->Frame;
  const int n = net.GetSize();
  const int rank = net.GetRank();
  const double pack0 = psl::CpuSeconds();
  // (cleared, not reallocated: the pieces keep their capacity from frame to frame)
  F.PiecesOut.resize(n);
  for (auto& o : F.PiecesOut)
  {
    o.clear();
  }
  if (projected)
  {
    this->PackPieces(field, reach, W, error);
  }
  // sizes to everyone, then the pieces point to point (waiting is not the pieces' work)
  const double waitWall0 = psl::WallSeconds(), waitCpu0 = psl::CpuSeconds();
  this->LastPackCPUTime = waitCpu0 - pack0;
  std::vector<vtkIdType> sizes(n), matrix(static_cast<std::size_t>(n) * n);
  for (int t = 0; t < n; ++t)
  {
    sizes[t] = static_cast<vtkIdType>(F.PiecesOut[t].size());
  }
  net.AllGather(sizes.data(), matrix.data(), n);
  F.PiecesIn.resize(n);
  for (auto& i : F.PiecesIn)
  {
    i.clear();
  }
  std::vector<vtkPSLRankTransport::Receive> receives;
  std::vector<vtkPSLRankTransport::Send> sends;
  const int tag = 0x50534c50; // "PSLP"
  double bytesSent = 0;
  for (int s = 0; s < n; ++s)
  {
    const vtkIdType len = matrix[static_cast<std::size_t>(s) * n + rank];
    if (s != rank && len > 0)
    {
      F.PiecesIn[s].resize(static_cast<std::size_t>(len));
      receives.push_back({ s, F.PiecesIn[s].data(), F.PiecesIn[s].size() });
    }
  }
  for (int t = 0; t < n; ++t)
  {
    if (t != rank && !F.PiecesOut[t].empty())
    {
      sends.push_back({ t, F.PiecesOut[t].data(), F.PiecesOut[t].size() });
      bytesSent += static_cast<double>(F.PiecesOut[t].size());
    }
  }
  net.Exchange(receives, sends, tag);
  this->LastWaitTime = psl::WallSeconds() - waitWall0;
  this->LastWaitCPUTime = psl::CpuSeconds() - waitCpu0;
  F.PiecesIn[rank].swap(F.PiecesOut[rank]);
  this->LastPieceBytesSent = bytesSent;
  return this->CompositePieces(field, W, error);
}

//------------------------------------------------------------------------------
int vtkPSLStripeCompositer::CompositePieces(psl::ProjectedField& field, int W, std::string& error)
{
  // depth-composite the pieces into this stripe's projected field
  FrameState& F = *this->Frame;
  ScratchBuffers& sb = *this->Scratch;
  const int pb = F.Proj.Begin, pe = F.Proj.End;
  const std::size_t px = static_cast<std::size_t>(W) * std::max(pe - pb, 0);
  F.Payload.assign(3 * px, 0.0f);
  F.Depth.assign(px, 1.0f);
  F.From.assign(px, -1);
  int pieces = 0;
  std::size_t taken = 0;
  for (int s = 0; s < static_cast<int>(F.PiecesIn.size()); ++s)
  {
    if (F.PiecesIn[s].empty())
    {
      continue;
    }
    psl::TileHeader th;
    std::string err;
    if (!psl::DecodeTile(F.PiecesIn[s].data(), F.PiecesIn[s].size(), th, sb.Codec.Values,
          sb.Codec.Mask, err, 1.0f, psl::TileLimits(), &sb.Codec.Codec) ||
        th.Channels != 4 || th.Width != W || th.Y0 < pb || th.Y0 + th.Height > pe)
    {
      error += (error.empty() ? "" : "; ") + std::string("piece from rank ") + std::to_string(s) +
               " rejected" + (err.empty() ? "" : ": " + err);
      continue;
    }
    const std::size_t tpx = static_cast<std::size_t>(W) * th.Height;
    F.PieceDepth.resize(tpx);
    F.PiecePayload.resize(3 * tpx);
    for (std::size_t i = 0; i < tpx; ++i)
    {
      F.PieceDepth[i] = sb.Codec.Mask[i] ? sb.Codec.Values[4 * i + 3] : 1.0f;
      std::memcpy(&F.PiecePayload[3 * i], &sb.Codec.Values[4 * i], 3 * sizeof(float));
    }
    const std::size_t o = static_cast<std::size_t>(W) * (th.Y0 - pb);
    taken += psl::DepthComposite(F.Depth.data() + o, F.Payload.data() + 3 * o, F.From.data() + o,
      tpx, F.PieceDepth.data(), F.PiecePayload.data(), 3, s);
    ++pieces;
  }
  field.Vectors.resize(2 * px);
  field.Colors.resize(4 * px);
  field.Depth.assign(F.Depth.begin(), F.Depth.end()); // a copy: both keep their capacity
  for (std::size_t i = 0; i < px; ++i)
  {
    field.Vectors[2 * i] = F.Payload[3 * i];
    field.Vectors[2 * i + 1] = F.Payload[3 * i + 1];
    std::memcpy(&field.Colors[4 * i], &F.Payload[3 * i + 2], 4);
  }
  this->LastPixelsTaken = static_cast<double>(taken);
  return pieces;
}
