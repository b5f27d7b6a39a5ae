// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLParallelFrame.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkPSLGLUtilities.h"
#include "vtkPSLPixelCountStage.h"
#include "vtkPSLShadeStage.h"
#include "vtkParallelSurfaceLICPassInternals.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"

#include "psl_bricks.h"
#include "psl_clock.h"
#include "psl_contrast.h"
#include "psl_frame_settings.h"
#include "psl_rank_report.h"
#include "psl_stage_plan.h"
#include "psl_stripes.h"

#include <sstream>
#include <stdexcept>

#include <sys/resource.h>

//------------------------------------------------------------------------------
vtkPSLParallelFrame::vtkPSLParallelFrame(vtkPSLFrameSteps& steps, vtkPSLPassState& state)
  : P(steps)
  , I(state)
{}

//------------------------------------------------------------------------------
void vtkPSLParallelFrame::Render(const vtkRenderState* s, vtkRenderState* s2, psl::StagePlan& plan)
{
  // Every rank calls the compositer's collectives below in the same order, whatever fails.
  vtkPSLStripeCompositer* C = I.Compositer;
  const int rank = I.Parallel->GetController()->GetLocalProcessId();
  vtkRenderer* ren = s->GetRenderer();
  std::string error; // this rank's failure, if any
  C->SetController(I.Parallel->GetController());
  C->SetSleepWhileWaiting(P.SleepsWhileWaiting());
  I.ParallelActive = true;

  // ---- 1. the root's camera, viewport and settings drive the frame; 2. the stripes ----
  int W = 0, H = 0;
  this->BeginParallelFrame(ren, W, H, error, plan);
  this->AgreeOnTranslucentFrame(s2, plan);
  this->PlanParallelStripes(ren, W, H, error, plan);
  const psl::RowRange own = C->GetOwnRows(), proj = C->GetProjectedRows();

  // ---- 3. the root draws the other props of the whole frame (or every rank its own) ----
  if (rank == 0 || I.Parallel->GetOtherPropsOnEveryRank())
  {
    I.Tic(I.MeasureFrame);
    P.RenderDelegate(s2, true);
    I.Toc(I.MeasureFrame, "delegate");
    plan.Add("delegate", psl::StageStatus::Ran)
      << (I.Parallel->GetOtherPropsOnEveryRank()
             ? "ran (this rank's other props; an image compositor merges the ranks)"
             : "ran (root: the other props of the whole frame)");
  }
  else
  {
    plan.Add("delegate", psl::StageStatus::Skipped)
      << "skipped (non-root rank: the root draws the other props)";
  }

  // ---- 3b. sort-last: project this rank's bricks or pieces, exchange, depth-composite ----
  bool bricked = false;
  bool errorEverywhere = false; // a failure in the exchange leaves pieces missing in any stripe
  if (I.Settings.BrickedVectorField || I.Settings.DistributedSurfaces)
  {
    const bool before = error.empty();
    bricked = this->ExchangeBrickPieces(ren, W, H, error, plan);
    errorEverywhere = before && !error.empty();
  }
  else
  {
    plan.Add("bricking", psl::StageStatus::Skipped)
      << "skipped (BrickedVectorField and DistributedSurfaces off)";
  }

  // ---- 4. LIC of this rank's stripe (the contrast reductions are collective); with a
  // translucent LIC surface the root shades and composites into the LIC image ----
  const bool toImage =
    rank == 0 && I.Translucent->GetActive() && I.Translucent->BeginImage(I.Context, ren, error);
  const bool ran = this->RenderStripe(ren, own, proj, bricked, error, plan);
  C->JoinReductions(this->ExpectedReductions(), psl::ContrastHistogram::Bins);

  // ---- 5. read back the shaded stripe (non-root); 6. send it to the root with the report ----
  const bool send = this->ReadBackStripe(W, own, proj, ran, error, plan);
  psl::RankReport report = this->MakeReport(own, proj, ran, bricked, error, errorEverywhere);
  I.Tic(false);
  const std::vector<unsigned char>& rgba = I.Scratch.StripeRGBA;
  const std::vector<float>& depth = I.Scratch.StripeDepth;
  const bool gathered = C->GatherStripes(W, H, send ? own.Begin : 0, send ? own.End : 0,
    send ? rgba.data() : nullptr, send ? depth.data() : nullptr, report);
  I.Toc(false, "gather");
  if (rank != 0)
  {
    I.Times["encode"] = C->GetLastEncodeTime();
    I.CpuTimes["encode"] = C->GetLastEncodeCPUTime();
    plan.Add("send", psl::StageStatus::Ran)
      << "ran (" << C->GetLastBytesSent() << " bytes, raw " << C->GetLastRawBytes() << ", "
      << (C->GetCompressStripes() ? "compressed" : "uncompressed") << ")";
  }

  // ---- 7. root: composite the stripes, collect the reports, plan the next frame ----
  std::string status, warnings;
  std::vector<int> failedRows; // row ranges (begin, end) whose LIC failed
  if (rank == 0)
  {
    vtkPSLStripeCompositer::RootOutcome root;
    root.Error = error;
    root.ErrorEverywhere = errorEverywhere;
    root.Gathered = gathered;
    this->CompositeStripes(ren, W, H, root.CompositeError, plan);
    root.CpuTimes["composite"] = I.CpuTimes["composite"];
    root.WallTimes["composite"] = I.Times["composite"];
    C->FinishFrame(root, status, warnings, failedRows);
  }
  if (toImage)
  {
    I.Translucent->EndImage();
  }

  // ---- 8. every rank learns whether the frame failed anywhere, and its warnings ----
  C->BroadcastStatus(status, warnings, failedRows);
  this->ShareImage(plan);
  this->FinishParallelFrame(ren, s2, status, warnings, failedRows, plan);
}

//------------------------------------------------------------------------------
void vtkPSLParallelFrame::BeginParallelFrame(
  vtkRenderer* ren, int& W, int& H, std::string& error, psl::StagePlan& plan)
{
  const int rank = I.Parallel->GetController()->GetLocalProcessId();
  int w = 0, h = 0, x0 = 0, y0 = 0;
  I.Tiles.FrameViewport(ren, w, h, x0, y0);
  W = w;
  H = h;
  std::vector<double> settings(psl::FrameSettings::Count, 0.0);
  I.Settings.Write(settings.data());
  bool differed = false;
  I.Tic(false);
  I.Compositer->BeginFrame(
    ren->GetActiveCamera(), W, H, settings, I.Settings.LoadBalancing, differed);
  I.Toc(false, "sync");
  if (differed)
  {
    vtkWarningWithObjectMacro(
      P.Self(), "Rank " << rank << ": LIC settings differ from the root's; using the root's.");
    psl::FrameSettings root;
    root.Read(settings.data());
    I.Settings = root; // (not the setters: no Modified() inside a frame)
  }
  if (rank != 0 && (W != w || H != h))
  {
    error = "viewport " + std::to_string(w) + "x" + std::to_string(h) +
            " differs from the root's " + std::to_string(W) + "x" + std::to_string(H);
  }
  plan.Add("sort-first", psl::StageStatus::Note)
    << "on (rank " << rank << " of " << I.Parallel->GetController()->GetNumberOfProcesses() << ", "
    << W << "x" << H << ")";
}

//------------------------------------------------------------------------------
void vtkPSLParallelFrame::PlanParallelStripes(
  vtkRenderer* ren, int W, int H, std::string& error, psl::StagePlan& plan)
{
  vtkPSLStripeCompositer::StripeRequest r;
  r.Balancing = I.Settings.LoadBalancing;
  r.Distributed = I.Settings.DistributedSurfaces;
  r.Width = W;
  r.Height = H;
  r.MinimumHeight = I.Settings.MinimumStripeHeight;
  r.PixelCountFactor = I.Settings.PixelCountFactor;
  r.TimeBalanceDamping = I.Parallel->GetTimeBalanceDamping();
  // the enhanced LIC's first pass takes its halo rows from the neighbours (PlanHalo)
  const psl::LICMargins margins = psl::MarginsOf(I.Settings, true);
  r.ZoneRows = margins.Zone;
  r.HaloRows = margins.Halo;
  // the pixel count (root, or every rank with distributed surfaces) is the "count" stage; the
  // rest of the plan (its reduction and broadcast) is "sync"
  double countWall = 0, countCpu = 0;
  auto count = [&](
                 int cw, int ch, std::vector<double>& rows, std::string& method, std::string& err) {
    I.Tic(I.MeasureFrame);
    const double w0 = psl::WallSeconds(), c0 = psl::CpuSeconds();
    bool ok = !I.Failed("count", err) &&
              I.Stripe->GetCountStage()->Count(I.Context, ren, I.FrameActors, I.Surfaces,
                P.UsesVectorVolume(), P.GetVectorArrayName(), cw, ch, rows, err);
    method = I.Stripe->GetCountStage()->GetLastPath();
    I.Toc(I.MeasureFrame, "count");
    countWall += psl::WallSeconds() - w0;
    countCpu += psl::CpuSeconds() - c0;
    return ok;
  };
  const double w0 = psl::WallSeconds(), c0 = psl::CpuSeconds();
  I.Compositer->PlanStripes(r, count, error, plan);
  I.Times["sync"] += psl::WallSeconds() - w0 - countWall;
  I.CpuTimes["sync"] += psl::CpuSeconds() - c0 - countCpu;
}

//------------------------------------------------------------------------------
int vtkPSLParallelFrame::ExpectedReductions() const
{
  // one histogram reduction per stretch: the enhanced LIC's first pass, the LIC, the colour
  return (I.Settings.EnhancedLIC ? 1 : 0) + (psl::StretchesLIC(I.Settings) ? 1 : 0) +
         (I.Settings.EnhanceContrast == vtkParallelSurfaceLICPass::ENHANCE_CONTRAST_COLOR ||
           I.Settings.EnhanceContrast == vtkParallelSurfaceLICPass::ENHANCE_CONTRAST_BOTH);
}

//------------------------------------------------------------------------------
bool vtkPSLParallelFrame::RenderStripe(vtkRenderer* ren, const psl::RowRange& own,
  const psl::RowRange& proj, bool bricked, std::string& error, psl::StagePlan& plan)
{
  if (!error.empty())
  {
    plan.Add("projection", psl::StageStatus::Skipped) << "skipped (" << error << ")";
    plan.Add("lic", psl::StageStatus::Skipped);
    plan.Add("shade", psl::StageStatus::Skipped);
    return false;
  }
  if (own.Empty())
  {
    for (const char* stage : { "projection", "lic", "shade" })
    {
      plan.Add(stage, psl::StageStatus::Skipped) << "skipped (empty stripe)";
    }
    return false;
  }
  try
  {
    if (I.Failed("exception", error))
    {
      throw std::runtime_error(error);
    }
    const bool root = I.Parallel->GetController()->GetLocalProcessId() == 0;
    return P.RenderLICStages(ren, own, proj,
      bricked ? psl::FieldMode::FromField : psl::FieldMode::Project, !root, plan, error);
  }
  catch (const std::exception& e)
  {
    error = std::string("exception: ") + e.what();
    return false;
  }
}

//------------------------------------------------------------------------------
bool vtkPSLParallelFrame::ReadBackStripe(int W, const psl::RowRange& own, const psl::RowRange& proj,
  bool ran, std::string& error, psl::StagePlan& plan)
{
  const int rank = I.Parallel->GetController()->GetLocalProcessId();
  std::vector<unsigned char>& rgba = I.Scratch.StripeRGBA;
  std::vector<float>& depth = I.Scratch.StripeDepth;
  rgba.clear();
  depth.clear();
  if (rank != 0 && ran && error.empty() && !I.Failed("readback", error))
  {
    I.Tic(I.MeasureFrame);
    const int rows = own.End - own.Begin;
    rgba.resize(static_cast<std::size_t>(4) * W * rows);
    depth.resize(static_cast<std::size_t>(W) * rows);
    I.Stripe->GetShadeStage()->ReadStripe(
      W, own.Begin - proj.Begin, rows, rgba.data(), depth.data());
    I.Toc(I.MeasureFrame, "readback");
    plan.Add("readback", psl::StageStatus::Ran) << "ran (" << W << "x" << rows << " RGBA8 + depth)";
  }
  else if (rank == 0)
  {
    plan.Add("readback", psl::StageStatus::Skipped)
      << "skipped (root: its stripe is already in the framebuffer)";
  }
  else
  {
    plan.Add("readback", psl::StageStatus::Skipped)
      << "skipped (" << (error.empty() ? "nothing rendered" : error) << ")";
  }
  return rank != 0 && !rgba.empty();
}

//------------------------------------------------------------------------------
psl::RankReport vtkPSLParallelFrame::MakeReport(const psl::RowRange& own, const psl::RowRange& proj,
  bool ran, bool bricked, const std::string& error, bool errorEverywhere)
{
  psl::RankReport rep;
  rep.Rank = I.Parallel->GetController()->GetLocalProcessId();
  rep.OwnBegin = own.Begin;
  rep.OwnEnd = own.End;
  rep.ProjBegin = proj.Begin;
  rep.ProjEnd = proj.End;
  rep.CpuTimes = I.CpuTimes;
  rep.WallTimes = I.Times;
  if (I.Settings.LoadBalancing == vtkPSLParallelSettings::TIME_BASED && ran &&
      static_cast<int>(I.Stripe->GetRowCoverage().size()) == own.End - own.Begin &&
      !I.Stripe->GetRowCoverage().empty() && I.Stripe->GetRowCoverage()[0] >= 0)
  {
    rep.Profile = I.Stripe->GetRowCoverage();
  }
  // memory: the vector field this rank holds (3D textures and host arrays) and its peak RSS
  for (vtkImageData* v :
    (I.Settings.BrickedVectorField
        ? P.LocalBricks()
        : std::vector<vtkImageData*>(P.GetVectorVolume() ? 1 : 0, P.GetVectorVolume())))
  {
    int dims[3];
    v->GetDimensions(dims);
    rep.VolumeHostBytes += 12.0 * dims[0] * dims[1] * dims[2];
  }
  rep.VolumeTextureBytes = I.Surfaces->GetVolumeTextureBytes();
  rep.BrickBytes = bricked ? I.Compositer->GetLastPieceBytesSent() : 0.0;
  rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  rep.PeakRSSBytes = 1024.0 * static_cast<double>(ru.ru_maxrss);
  rep.Error = error;
  rep.ErrorEverywhere = !error.empty() && errorEverywhere;
  std::istringstream warnings(I.FrameWarnings);
  std::string line;
  while (std::getline(warnings, line))
  {
    rep.Warnings.push_back(line);
  }
  rep.LICProps = static_cast<int>(I.FrameActors.size());
  rep.EmptyLICProps = I.EmptyLICProps;
  return rep;
}

//------------------------------------------------------------------------------
void vtkPSLParallelFrame::CompositeStripes(
  vtkRenderer* ren, int W, int H, std::string& error, psl::StagePlan& plan)
{
  I.Tic(I.MeasureFrame);
  bool drawn = false;
  try
  {
    std::string injected;
    if (I.Failed("composite", injected))
    {
      throw std::runtime_error(injected);
    }
    int vw = 0, vh = 0, origin[2] = { 0, 0 };
    I.Tiles.FrameViewport(ren, vw, vh, origin[0], origin[1]);
    drawn =
      vw == W && vh == H && I.Stripe->GetShadeStage()->DrawAssembled(I.Compositer, origin, W, H);
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  I.Toc(I.MeasureFrame, "composite");
  plan.Add("composite", drawn ? psl::StageStatus::Ran : psl::StageStatus::Skipped)
    << (drawn ? "ran" : "skipped (no covered pixel from other ranks)") << " (rows "
    << I.Compositer->GetAssembledRowBegin() << ".." << I.Compositer->GetAssembledRowEnd() << ")";
}

//------------------------------------------------------------------------------
void vtkPSLParallelFrame::AgreeOnTranslucentFrame(const vtkRenderState* s2, psl::StagePlan& plan)
{
  // Collective. A translucent frame when a LIC prop is translucent, or when any rank has other
  // translucent geometry: ParaView composites the ranks' translucent pieces with each rank's
  // image (by depth, or in visibility order), so every rank must hold the LIC surfaces under its
  // own pieces, not the root alone.
  const bool lic = I.Translucent->GetActive();
  const bool any = I.Compositer->AnyRank(lic || vtkPSLTranslucentSurfaces::HasTranslucentProps(s2));
  I.Translucent->SetActive(any);
  if (any && !lic)
  {
    plan.Add("translucent", psl::StageStatus::Note)
      << "other translucent geometry on some rank: the LIC image to every rank, every rank draws "
         "its LIC surfaces by their mappers under its translucent pieces";
  }
}

//------------------------------------------------------------------------------
void vtkPSLParallelFrame::ShareImage(psl::StagePlan& plan)
{
  // Collective in translucent frames (every rank agreed on them): the root's LIC image to every
  // rank, whose skins draw its own LIC surfaces from it
  if (!I.Translucent->GetActive())
  {
    return;
  }
  const bool root = I.Parallel->GetController()->GetLocalProcessId() == 0;
  std::vector<unsigned char>& rgba = I.Scratch.ImageRGBA;
  std::vector<float>& depth = I.Scratch.ImageDepth;
  bool share = true;
  int size[2] = { 0, 0 };
  if (root)
  {
    I.Translucent->GetImageSize(size);
    I.Translucent->ReadImage(rgba, depth);
  }
  I.Tic(false);
  const bool shared = I.Compositer->BroadcastImage(share, size[0], size[1], rgba, depth);
  const bool written =
    shared && (root || I.Translucent->WriteImage(I.Context, size[0], size[1], rgba, depth));
  I.Toc(false, "image");
  plan.Add("image", written ? psl::StageStatus::Ran : psl::StageStatus::Failed)
    << (root ? "sent" : "received") << " the LIC image of the translucent frame (" << size[0] << "x"
    << size[1] << ")";
}

//------------------------------------------------------------------------------
void vtkPSLParallelFrame::FinishParallelFrame(vtkRenderer* ren, vtkRenderState* s2,
  const std::string& status, const std::string& warnings, const std::vector<int>& failedRows,
  psl::StagePlan& plan)
{
  const bool draws =
    I.Parallel->GetController()->GetLocalProcessId() == 0 || I.Parallel->GetOtherPropsOnEveryRank();
  I.Warning = warnings;
  I.Error = status;
  while (!I.Error.empty() && I.Error.back() == '\n')
  {
    I.Error.pop_back();
  }
  if (!I.Error.empty())
  {
    // the rows whose LIC failed, drawn without LIC by the root, and by every rank where every
    // rank draws its own props
    if (draws)
    {
      std::vector<std::pair<int, int>> rows;
      for (std::size_t k = 0; k + 1 < failedRows.size(); k += 2)
      {
        rows.emplace_back(failedRows[k], failedRows[k + 1]);
      }
      if (!I.Translucent->GetActive())
      {
        P.DrawPlainSurfaces(ren, rows, plan);
      }
    }
    plan.Add("frame", psl::StageStatus::Failed) << "failed on some rank(s): " << I.Error;
    if (I.Error != I.LastReportedError)
    {
      vtkErrorWithObjectMacro(
        P.Self(), "Parallel surface LIC frame failed (reported on every rank):\n"
                    << I.Error);
    }
  }
  if (draws)
  {
    P.DrawSkins(ren, I.Error.empty(), plan);
    P.RenderDelegate(s2, false);
  }
  I.Translucent->Finish();
  I.LastReportedError = I.Error;
  I.ParallelActive = false;
}

//------------------------------------------------------------------------------
bool vtkPSLParallelFrame::ExchangeBrickPieces(
  vtkRenderer* ren, int W, int H, std::string& error, psl::StagePlan& plan)
{
  // Every rank reaches every collective below, whatever fails locally.
  vtkPSLStripeCompositer* C = I.Compositer;
  const int rank = I.Parallel->GetController()->GetLocalProcessId();
  // Distributed surfaces: each rank projects its own pieces of the LIC surfaces, all of them
  // (with the whole vector volume, or point vectors), and the pieces are composited as below.
  const bool distributed = I.Settings.DistributedSurfaces;
  if (distributed && I.Settings.BrickedVectorField && rank == 0)
  {
    vtkWarningWithObjectMacro(P.Self(),
      "BrickedVectorField is ignored with DistributedSurfaces (a rank's surface "
      "pieces need not lie inside one brick); every rank uses its whole VectorVolume.");
  }
  // (1) every rank's bricks to everyone; all validate the same list
  const std::vector<vtkImageData*> mine =
    distributed ? std::vector<vtkImageData*>() : P.LocalBricks();
  std::vector<psl::BrickGrid> grids;
  std::size_t firstMine = 0;
  C->ShareBricks(vtkPSLSurfaceGeometry::DescribeBricks(mine), grids, firstMine);
  if (grids.empty() && !distributed)
  {
    plan.Add("bricking", psl::StageStatus::Skipped)
      << "skipped (no rank holds a vector volume brick)";
    return false;
  }
  psl::Extent whole;
  std::string verr;
  if (!distributed && !I.Surfaces->AssignBricks(mine, grids, firstMine, whole, verr))
  {
    // the same message on every rank (they validated the same list)
    error = error.empty() ? verr : error;
    if (rank == 0)
    {
      vtkErrorWithObjectMacro(P.Self(), << verr);
    }
    plan.Add("bricking", psl::StageStatus::Failed) << "failed (" << verr << ")";
    return true;
  }
  // (2) the rows this rank's bricks (or pieces) reach on screen, projected alone
  // (and the columns: the projection is scissored to them)
  psl::RowRange reach, columns{ 0, -1 };
  if (error.empty() && (!mine.empty() || distributed))
  {
    vtkNew<vtkMatrix4x4> wcdc;
    psl::gl::WorldToDevice(ren, wcdc);
    reach = I.Surfaces->RowsReached(I.FrameActors, wcdc->GetData(), H,
      distributed ? 0 : mine.size(), P.UsesVectorVolume(), P.GetVectorArrayName(), W, &columns);
  }
  // the whole exchange is the "brick" stage (the stages run inside it are not counted again)
  if (I.MeasureFrame)
  {
    glFinish();
  }
  const double brickWall0 = psl::WallSeconds(), brickCpu0 = psl::CpuSeconds();
  const auto savedTimes = I.Times;
  const auto savedCpuTimes = I.CpuTimes;
  I.ProjectColumns[0] = columns.Begin;
  I.ProjectColumns[1] = columns.End;
  const bool projected = this->ProjectPart(ren, reach, error);
  I.ProjectColumns[0] = 0;
  I.ProjectColumns[1] = -1;
  const double brickCpu1 = psl::CpuSeconds();
  // (3) the pieces to the stripes they reach, depth-composited into this stripe's field
  const int pieces = C->ExchangeField(I.Stripe->GetField(), reach, projected, W, error);
  I.Times = savedTimes;
  I.CpuTimes = savedCpuTimes;
  I.Times["brick"] += psl::WallSeconds() - brickWall0 - C->GetLastWaitTime();
  const double brickCpu = psl::CpuSeconds() - brickCpu0 - C->GetLastWaitCPUTime();
  I.CpuTimes["brick"] += brickCpu;
  // its parts: projection and readback, packing of the pieces, unpacking and compositing
  I.CpuTimes["brick.project"] += brickCpu1 - brickCpu0;
  I.CpuTimes["brick.pack"] += C->GetLastPackCPUTime();
  I.CpuTimes["brick.composite"] += brickCpu - (brickCpu1 - brickCpu0) - C->GetLastPackCPUTime();
  I.Times["sync"] += C->GetLastWaitTime();
  I.CpuTimes["sync"] += C->GetLastWaitCPUTime();
  std::ostream& entry = plan.Add("bricking", psl::StageStatus::Ran);
  if (distributed)
  {
    entry << "ran (distributed surfaces: this rank's pieces";
  }
  else
  {
    entry << "ran (" << mine.size() << " of " << grids.size() << " brick(s) here, whole "
          << whole.Lo[0] << ".." << whole.Hi[0] << " x " << whole.Lo[1] << ".." << whole.Hi[1]
          << " x " << whole.Lo[2] << ".." << whole.Hi[2];
  }
  const psl::RowRange proj = C->GetProjectedRows();
  entry << ", projected rows " << reach.Begin << ".." << reach.End << " x columns " << columns.Begin
        << ".." << columns.End << ", " << pieces << " piece(s) composited into rows " << proj.Begin
        << ".." << proj.End << ", " << C->GetLastPixelsTaken() << " pixels taken, "
        << C->GetLastPieceBytesSent() << " bytes sent)";
  return true;
}

//------------------------------------------------------------------------------
bool vtkPSLParallelFrame::ProjectPart(
  vtkRenderer* ren, const psl::RowRange& reach, std::string& error)
{
  // this rank's part of the field (its bricks, or its pieces of the surfaces), read back for the
  // exchange; its stages are not this frame's plan
  if (reach.Empty())
  {
    return false;
  }
  psl::StagePlan sub;
  std::string perr;
  bool projected = false;
  try
  {
    projected = P.RenderLICStages(ren, reach, reach, psl::FieldMode::ProjectOnly, false, sub, perr);
  }
  catch (const std::exception& ex)
  {
    perr = std::string("exception: ") + ex.what();
  }
  if (!perr.empty() && error.empty())
  {
    error = perr;
  }
  return projected;
}
