// SPDX-License-Identifier: BSD-3-Clause
/**
 * The stripe compositer's per-frame state and helpers, shared by its two implementation files:
 * vtkPSLStripeCompositer.cxx (the frame, the stripes, the reductions, the gather) and
 * vtkPSLStripeCompositerSortLast.cxx (the bricks' or pieces' exchange and depth compositing).
 * Not installed.
 */
#ifndef vtkPSLStripeCompositerInternals_h
#define vtkPSLStripeCompositerInternals_h

#include "vtkPSLRankTransport.h"
#include "vtkPSLStripeCompositer.h"

#include "psl_rank_report.h"
#include "psl_stripe_balancing.h"
#include "psl_stripe_image.h"
#include "psl_stripes.h"
#include "psl_tile_codec.h"

#include <cstdint>
#include <vector>

struct vtkPSLStripeCompositer::FrameState
{
  psl::RowRange Own, Proj;
  std::vector<psl::RankReport> Reports;
  psl::StripeBalancing Balancing; // root: the balancers (time based, pixel counting)
  StripeRequest Request;          // the last PlanStripes()'s
  std::vector<std::vector<std::uint8_t>> PiecesOut, PiecesIn;
  std::vector<float> PieceDepth, PiecePayload, Payload, Depth;
  std::vector<int> From;
  psl::HaloPlan Halo; // the enhanced LIC's halo exchange of this frame
};

struct vtkPSLStripeCompositer::ScratchBuffers
{
  std::vector<std::uint8_t> Message, Gathered;
  psl::StripeScratch Codec;
  psl::StripeImage Image; // root: the assembled image
};

#endif
