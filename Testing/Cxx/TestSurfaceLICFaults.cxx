// SPDX-License-Identifier: BSD-3-Clause
// Faults and bad input on 1..N MPI ranks (mpirun -np N TestSurfaceLICFaults). Every rank builds
// the same scene (the teapot with point vectors); the root renders the one-rank reference.
//  - A rank-local failure in every stage ("projection", "lic", "shade", "readback", "count" and
//    "composite" on the root, a thrown exception, a real OpenGL error, std::bad_alloc): every rank
//    finishes the frame
//    within 30 s with the error naming the failed rank; on the root the failed rank's rows show
//    the surface drawn without LIC (>= 95% of the reference's covered pixels there are not
//    background); the next frame is clean.
//  - Distributed surfaces (each rank holds a piece of the teapot, other props drawn on every rank,
//    as in ParaView): a clean frame equals the one-rank image of the whole surface (>= 99.9% of
//    covered pixels within 1/255, none above 16/255, no 8-row band above 0.25/255); a failure in
//    one rank's projection of its pieces: every rank draws its piece without LIC over the whole
//    image (its pieces are missing from every stripe); one rank's
//    piece without the vector array, with 2-component vectors, or with the vectors as cell data:
//    the warning naming that rank reaches every rank, no error, and that rank draws its piece
//    without LIC; one rank with an empty piece: no error, no warning; every rank empty: the warning
//    "every LIC surface is empty" on every rank and a background image. A clean frame follows.
// The exit code is the same on every rank.
#include "PSLTestScenes.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLParallelSettings.h"
#include "vtkPSLPassTesting.h"

#include "psl_clock.h"
#include "psl_image_metrics.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMPIController.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"

#include <cmath>
#include <cstring>
#include <iostream>
#include <sstream>

using namespace psltest;

namespace {
vtkMultiProcessController* Ctrl = nullptr;
int Rank = 0, Ranks = 1, Failures = 0;

bool IsBackground(const std::vector<float>& rgb, std::size_t k)
{
  return std::fabs(rgb[3 * k] - 0.1f) + std::fabs(rgb[3 * k + 2] - 0.15f) <= 0.02f;
}

// true on every rank if `ok` holds on every rank; the root prints the verdict
bool Verdict(bool ok, const std::string& what)
{
  int mine = ok ? 1 : 0, all = 0;
  Ctrl->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  if (Rank == 0)
  {
    std::cout << (all ? "PASS " : "FAIL ") << what << std::endl;
  }
  Failures += all ? 0 : 1;
  return all != 0;
}

// the polygons [r P / n, (r + 1) P / n) of a surface, with all its points and point data
vtkSmartPointer<vtkPolyData> Piece(vtkPolyData* whole, int r, int n)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(whole->GetPoints());
  out->GetPointData()->ShallowCopy(whole->GetPointData());
  vtkNew<vtkCellArray> polys;
  const vtkIdType total = whole->GetPolys()->GetNumberOfCells();
  const vtkIdType b = total * r / n, e = total * (r + 1) / n;
  vtkIdType npts;
  const vtkIdType* pts;
  vtkIdType k = 0;
  auto it = vtk::TakeSmartPointer(whole->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++k)
  {
    if (k >= b && k < e)
    {
      it->GetCurrentCell(npts, pts);
      polys->InsertNextCell(npts, pts);
    }
  }
  out->SetPolys(polys);
  return out;
}

// the fraction of the reference's covered pixels in rows [b, e) that are not background
double SurfaceFraction(
  const std::vector<float>& rgb, const std::vector<std::uint8_t>& mask, int w, int b, int e)
{
  std::size_t covered = 0, drawn = 0;
  for (int j = b; j < e; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * w + i;
      if (mask[k])
      {
        ++covered;
        drawn += IsBackground(rgb, k) ? 0 : 1;
      }
    }
  }
  return covered ? static_cast<double>(drawn) / covered : 1.0;
}

std::size_t SurfacePixels(const std::vector<float>& rgb)
{
  std::size_t n = 0;
  for (std::size_t k = 0; k < rgb.size() / 3; ++k)
  {
    n += IsBackground(rgb, k) ? 0 : 1;
  }
  return n;
}

// The scene of every check, its one-rank reference (the root's) and this rank's piece.
struct Context
{
  Scene& Sc;
  vtkParallelSurfaceLICPass* Pass;
  vtkPolyDataMapper* Mapper;
  vtkSmartPointer<vtkPolyData> Whole, Piece;
  std::vector<float> Ref;         // the root's one-rank image
  std::vector<std::uint8_t> Mask; // its covered pixels
  int W = 0, H = 0;
};

// The one-rank reference (root only: StripeCompositing off is not collective).
void RenderReference(Context& c)
{
  if (Rank != 0)
  {
    return;
  }
  c.Pass->GetParallelSettings()->StripeCompositingOff();
  vtkPSLPassTesting::SetCaptureIntermediates(c.Pass, true);
  c.Sc.Window->Render();
  c.Ref = ReadRGB(c.Sc.Window, c.W, c.H);
  vtkFloatArray* depth = vtkPSLPassTesting::GetCapturedDepth(c.Pass);
  c.Mask.resize(static_cast<std::size_t>(c.W) * c.H);
  for (std::size_t k = 0; k < c.Mask.size(); ++k)
  {
    c.Mask[k] = depth->GetValue(static_cast<vtkIdType>(k)) < 1.0f ? 1 : 0;
  }
  vtkPSLPassTesting::SetCaptureIntermediates(c.Pass, false);
  c.Pass->GetParallelSettings()->StripeCompositingOn();
}

struct Fault
{
  const char* Stage;
  bool RootOnly; // a stage only the root runs (the pixel count)
  bool NonRoot;  // a stage only non-root ranks run (the read-back of the stripe)
};

// Root: whether the failed rank's rows show the surface without LIC (and which rows).
bool FailedRowsPlain(Context& c, const Fault& f, int bad, std::string& detail)
{
  vtkNew<vtkIntArray> b;
  c.Pass->GetLastFrame()->GetStripeBoundaries(b);
  int rb = 0, re = c.H;
  // (a failed composite loses every stripe: the whole image falls back)
  if (Ranks > 1 && b->GetNumberOfTuples() == Ranks + 1 && std::strcmp(f.Stage, "composite") != 0)
  {
    rb = b->GetValue(bad);
    re = b->GetValue(bad + 1);
  }
  int w2, h2;
  const std::vector<float> img = ReadRGB(c.Sc.Window, w2, h2);
  const double frac = SurfaceFraction(img, c.Mask, c.W, rb, re);
  const char* fallback = c.Pass->GetLastFrame()->GetStageStatus("fallback");
  detail = "rows " + std::to_string(rb) + ".." + std::to_string(re) + ": " +
           std::to_string(100 * frac) + "% of the surface drawn";
  return frac >= 0.95 &&
         std::string(c.Pass->GetLastFrame()->GetStagePlan()).find("fallback:") !=
           std::string::npos &&
         fallback && std::string(fallback) == "ran";
}

// A rank-local failure in one stage: every rank reports it in time, the failed rows fall back.
void StageFault(Context& c, const Fault& f)
{
  if ((f.NonRoot || f.RootOnly) && Ranks == 1)
  {
    return; // no such stage on one rank
  }
  vtkParallelSurfaceLICPass* pass = c.Pass;
  const int bad = f.RootOnly ? 0 : Ranks - 1;
  pass->GetParallelSettings()->SetLoadBalancing(
    f.RootOnly ? vtkPSLParallelSettings::PIXEL_COUNTING : vtkPSLParallelSettings::STATIC_STRIPES);
  vtkPSLPassTesting::InjectFailure(pass, f.Stage, bad);
  const double t0 = psl::WallSeconds();
  c.Sc.Window->Render();
  const double seconds = psl::WallSeconds() - t0;
  const std::string err = pass->GetLastFrame()->GetError();
  const std::string tag = Ranks == 1 ? "" : "rank " + std::to_string(bad) + ":";
  const bool named = !err.empty() && err.find(tag) != std::string::npos;
  Verdict(named && seconds < 30.0, std::string("failure '") + f.Stage + "' on rank " +
                                     std::to_string(bad) + ": every rank reports it within 30 s (" +
                                     std::to_string(seconds) + " s; \"" +
                                     err.substr(0, err.find('\n')) + "\")");
  std::string detail;
  const bool plain = Rank == 0 ? FailedRowsPlain(c, f, bad, detail) : true;
  Verdict(plain, std::string("failure '") + f.Stage +
                   "': the failed rows show the surface without LIC (" + detail + ")");
  vtkPSLPassTesting::InjectFailure(pass, "");
}

// Rank-local failures in every stage, then a clean frame.
void StageFaults(Context& c)
{
  const Fault faults[] = { { "projection", false, false }, { "lic", false, false },
    { "shade", false, false }, { "readback", false, true }, { "exception", false, false },
    { "glerror", false, false }, { "alloc", false, false }, { "count", true, false },
    { "composite", true, false } };
  for (const Fault& f : faults)
  {
    StageFault(c, f);
  }
  c.Sc.Window->Render();
  Verdict(
    std::strlen(c.Pass->GetLastFrame()->GetError()) == 0, "the frame after the failures is clean");
}

// Distributed surfaces (each rank a piece): a clean frame equals the one-rank image.
void DistributedPieces(Context& c)
{
  vtkParallelSurfaceLICPass* pass = c.Pass;
  pass->GetParallelSettings()->SetLoadBalancing(vtkPSLParallelSettings::PIXEL_COUNTING);
  pass->GetParallelSettings()->DistributedSurfacesOn();
  pass->GetParallelSettings()->OtherPropsOnEveryRankOn();
  c.Piece = Piece(c.Whole, Rank, Ranks);
  c.Mapper->SetInputData(c.Piece);
  c.Sc.Window->Render();
  c.Sc.Window->Render(); // (pixel counting's shares settle)
  bool ok = std::strlen(pass->GetLastFrame()->GetError()) == 0 &&
            std::strlen(pass->GetLastFrame()->GetWarning()) == 0;
  std::string detail;
  if (Rank == 0)
  {
    int w2, h2;
    const std::vector<float> img = ReadRGB(c.Sc.Window, w2, h2);
    const psl::ErrorStats st =
      psl::CompareImages(img.data(), c.Ref.data(), c.Mask.data(), c.W, c.H, 3);
    ok = ok && st.FractionWithin >= 0.999 && st.Max <= 16.0 / 255 && st.WorstBandMean <= 0.25 / 255;
    detail = st.ToString();
  }
  Verdict(ok, "distributed pieces against the one-rank image: " + detail);
}

// A failure in one rank's projection of its pieces: they are missing from every stripe, so every
// rank draws its pieces without LIC over the whole image; the next frame is clean.
void DistributedProjectionFault(Context& c)
{
  vtkParallelSurfaceLICPass* pass = c.Pass;
  const int bad = Ranks - 1;
  vtkPSLPassTesting::InjectFailure(pass, "projection", bad);
  c.Sc.Window->Render();
  vtkPSLPassTesting::InjectFailure(pass, "");
  const std::string err = pass->GetLastFrame()->GetError();
  const std::string plan = pass->GetLastFrame()->GetStagePlan();
  const std::string tag = Ranks == 1 ? "" : "rank " + std::to_string(bad) + ":";
  int w2, h2;
  const std::size_t drawn = SurfacePixels(ReadRGB(c.Sc.Window, w2, h2));
  const bool ok = !err.empty() && err.find(tag) != std::string::npos &&
                  plan.find("fallback: the LIC surfaces drawn without LIC in rows 0.." +
                            std::to_string(h2)) != std::string::npos &&
                  drawn > 300;
  Verdict(ok, "distributed pieces, failure 'projection' on rank " + std::to_string(bad) +
                ": every rank reports it and draws its piece without LIC over the whole image (" +
                std::to_string(drawn) + " pixels here)");
  c.Sc.Window->Render();
  Verdict(
    std::strlen(pass->GetLastFrame()->GetError()) == 0, "the next distributed frame is clean");
}

struct BadVectorCase
{
  const char* Name;
  const char* Expect;
};

// This rank's piece with the vectors as `bd` says: missing, 2 components, or cell data.
vtkSmartPointer<vtkPolyData> PieceWithBadVectors(vtkPolyData* whole, const BadVectorCase& bd)
{
  vtkSmartPointer<vtkPolyData> p = Piece(whole, Rank, Ranks);
  vtkNew<vtkPointData> pdata; // without "Velocity"
  p->GetPointData()->ShallowCopy(pdata);
  if (std::strcmp(bd.Name, "2 components") == 0)
  {
    vtkNew<vtkDoubleArray> two;
    two->SetName("Velocity");
    two->SetNumberOfComponents(2);
    two->SetNumberOfTuples(p->GetNumberOfPoints());
    two->Fill(1.0);
    p->GetPointData()->AddArray(two);
  }
  else if (std::strcmp(bd.Name, "cell data") == 0)
  {
    vtkNew<vtkFloatArray> cv;
    cv->SetName("Velocity");
    cv->SetNumberOfComponents(3);
    cv->SetNumberOfTuples(p->GetNumberOfCells());
    cv->Fill(1.0);
    p->GetCellData()->AddArray(cv);
  }
  return p;
}

// One rank's piece with bad vectors: the warning naming it reaches every rank, no error, and
// that rank draws its piece without LIC.
void BadVectors(Context& c)
{
  const BadVectorCase bads[] = { { "missing", "no point array 'Velocity'" },
    { "2 components", "has 2 components" }, { "cell data", "it is cell data" } };
  const int badRank = Ranks - 1;
  for (const BadVectorCase& bd : bads)
  {
    c.Mapper->SetInputData(
      Rank == badRank ? PieceWithBadVectors(c.Whole, bd) : Piece(c.Whole, Rank, Ranks));
    c.Sc.Window->Render();
    const std::string warn = c.Pass->GetLastFrame()->GetWarning();
    const std::string tag = Ranks == 1 ? "" : "rank " + std::to_string(badRank) + ":";
    const bool reported = warn.find(tag) != std::string::npos &&
                          warn.find(bd.Expect) != std::string::npos &&
                          std::strlen(c.Pass->GetLastFrame()->GetError()) == 0;
    bool drawn = true;
    if (Rank == badRank)
    {
      int w2, h2;
      drawn = SurfacePixels(ReadRGB(c.Sc.Window, w2, h2)) > 500;
    }
    Verdict(reported && drawn,
      std::string("vectors ") + bd.Name + " on rank " + std::to_string(badRank) +
        ": the warning reaches every rank and the piece is drawn without LIC (\"" +
        warn.substr(0, warn.find('\n')) + "\")");
  }
}

// An empty rank (with several), then every rank empty, then a clean frame.
void EmptyPieces(Context& c)
{
  vtkParallelSurfaceLICPass* pass = c.Pass;
  const int badRank = Ranks - 1;
  vtkNew<vtkPolyData> empty;
  c.Mapper->SetInputData(Rank == badRank ? static_cast<vtkPolyData*>(empty) : c.Piece.Get());
  c.Sc.Window->Render();
  if (Ranks > 1)
  {
    bool ok = std::strlen(pass->GetLastFrame()->GetError()) == 0 &&
              std::strlen(pass->GetLastFrame()->GetWarning()) == 0;
    if (Rank == 0)
    {
      int w2, h2;
      ok = ok && SurfacePixels(ReadRGB(c.Sc.Window, w2, h2)) > 1000;
    }
    Verdict(ok, "rank " + std::to_string(badRank) + " with an empty piece: no error, no warning");
  }
  c.Mapper->SetInputData(empty);
  c.Sc.Window->Render();
  const std::string warn = pass->GetLastFrame()->GetWarning();
  bool ok = std::strlen(pass->GetLastFrame()->GetError()) == 0 &&
            warn.find("every LIC surface is empty") != std::string::npos;
  if (Rank == 0)
  {
    int w2, h2;
    ok = ok && SurfacePixels(ReadRGB(c.Sc.Window, w2, h2)) == 0;
  }
  Verdict(ok, "every rank empty: the warning on every rank, a background image (\"" +
                warn.substr(0, warn.find('\n')) + "\")");
  c.Mapper->SetInputData(c.Piece);
  c.Sc.Window->Render();
  Verdict(std::strlen(pass->GetLastFrame()->GetError()) == 0 &&
            std::strlen(pass->GetLastFrame()->GetWarning()) == 0,
    "a clean frame afterwards");
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> ctrl;
  ctrl->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(ctrl);
  Ctrl = ctrl;
  Rank = ctrl->GetLocalProcessId();
  Ranks = ctrl->GetNumberOfProcesses();
  {
    SceneOptions opt;
    opt.Width = 240;
    opt.Height = 220;
    Scene sc;
    MakeScene("teapot-points", opt, sc);
    sc.Pass->GetParallelSettings()->SetMinimumStripeHeight(1);
    Context c{ sc, sc.Pass, vtkPolyDataMapper::SafeDownCast(sc.Actor->GetMapper()), sc.Surface,
      nullptr };
    RenderReference(c);
    StageFaults(c);
    DistributedPieces(c);
    DistributedProjectionFault(c);
    BadVectors(c);
    EmptyPieces(c);
  }
  int all = 0;
  ctrl->AllReduce(&Failures, &all, 1, vtkCommunicator::MAX_OP);
  ctrl->Finalize();
  return all ? 1 : 0;
}
