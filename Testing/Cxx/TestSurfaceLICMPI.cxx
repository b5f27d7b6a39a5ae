// SPDX-License-Identifier: BSD-3-Clause
// Sort-first stripes across MPI ranks (run with mpirun -np 1..4). Every rank builds the same
// scene; the root renders the single-rank reference image with StripeCompositing off, then all
// ranks render the same frame in parallel and the root compares the assembled image with the
// reference:
//  - every balancing mode (static, time based over several frames, pixel counting), several
//    cameras: >= 99.99% of covered pixels within 1/255, none worse than 16/255, no 8-row band
//    with a mean above 0.25/255;
//  - buffer zones off (the reference's Figure 2.2): the seam must show (a band > 1/255 for at
//    least one camera; a camera may have nothing covered near the stripe borders);
//  - empty stripes (a minimum stripe height that leaves ranks without rows) and more ranks than
//    image rows: still equal to the reference;
//  - one rank: no compositing and no bytes sent;
//  - an injected failure on one rank (and a thrown exception): the frame completes on every rank
//    and every rank reports the error naming the failed rank;
//  - traffic: the compressed stripes are smaller than raw RGBA8 + depth.
// With --bricked every rank keeps only its brick of the vector volume (psl::SplitExtent, one
// shared sample layer per face) and the images must equal the one-rank image of the whole volume
// within the same bounds, including a camera looking along brick faces (azimuth 90); so must
// 2n+1 bricks on n ranks (several per rank, one rank with none, a brick with its own origin);
// bricks that overlap, leave a gap or have another spacing fail the frame on every rank with
// the same message and draw the surfaces without LIC, and a valid split renders cleanly again.
// With --enhanced the LIC is the enhanced LIC (two passes, a high-pass filter between them), with
// --antialias N followed by N anti-aliasing passes, with the same bounds: the buffer zones cover
// every step. With --kernel 2 --phase P the animated kernel at phase P (taken modulo 1).
// The exit code is the same on every rank.
#include "PSLTestScenes.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLParallelSettings.h"
#include "vtkPSLPassTesting.h"

#include "psl_bricks.h"
#include "psl_image_metrics.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMPIController.h"
#include "vtkPSLStripeCompositer.h"

#include "psl_frame_settings.h"

#include <cmath>
#include <cstring>
#include <iostream>
#include <sstream>

using namespace psltest;

namespace {
struct Reference
{
  std::vector<float> Image;
  std::vector<std::uint8_t> Mask;
  int W = 0, H = 0;
  double Range[2] = { 0, 1 }; // contrast range of the one-rank frame
};

// Root only: the single-rank image of the current camera and size.
// Bricked runs: the one-rank reference uses the whole volume, the parallel frames the brick.
vtkImageData* WholeVolume = nullptr;
vtkSmartPointer<vtkImageData> Brick;

Reference RenderReference(Scene& sc)
{
  Reference ref;
  const bool bricked = sc.Pass->GetParallelSettings()->GetBrickedVectorField();
  if (bricked)
  {
    sc.Pass->SetVectorVolume(WholeVolume);
    sc.Pass->GetParallelSettings()->BrickedVectorFieldOff();
  }
  sc.Pass->GetParallelSettings()->StripeCompositingOff();
  vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
  sc.Window->Render();
  ref.Image = ReadRGB(sc.Window, ref.W, ref.H);
  vtkFloatArray* depth = vtkPSLPassTesting::GetCapturedDepth(sc.Pass);
  ref.Mask.assign(static_cast<std::size_t>(ref.W) * ref.H, 0);
  if (depth->GetNumberOfTuples() == static_cast<vtkIdType>(ref.Mask.size()))
  {
    for (std::size_t k = 0; k < ref.Mask.size(); ++k)
    {
      ref.Mask[k] = depth->GetValue(static_cast<vtkIdType>(k)) < 1.0f ? 1 : 0;
    }
  }
  sc.Pass->GetLastFrame()->GetContrastRange(ref.Range);
  vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, false);
  sc.Pass->GetParallelSettings()->StripeCompositingOn();
  if (bricked)
  {
    sc.Pass->SetVectorVolume(Brick);
    sc.Pass->GetParallelSettings()->BrickedVectorFieldOn();
  }
  return ref;
}

std::string Boundaries(vtkParallelSurfaceLICPass* pass)
{
  vtkNew<vtkIntArray> b;
  pass->GetLastFrame()->GetStripeBoundaries(b);
  std::ostringstream os;
  for (vtkIdType i = 0; i < b->GetNumberOfTuples(); ++i)
  {
    os << (i ? "," : "") << b->GetValue(i);
  }
  return os.str();
}

const char* const ModeName[] = { "static", "time-based", "pixel-counting" };

// The checks of one run, each a method that every rank enters in the same order (every
// collective of the frames and of the checks is reached by every rank).
class MPITest
{
public:
  MPITest(vtkMPIController* ctrl, Scene& sc, const SceneOptions& opt, const std::string& name)
    : Ctrl(ctrl)
    , Rank(ctrl->GetLocalProcessId())
    , N(ctrl->GetNumberOfProcesses())
    , Sc(sc)
    , Pass(sc.Pass)
    , Opt(opt)
    , SceneName(name)
  {}

  bool Configure(int argc, char* argv[]);
  void Cameras();
  void SettingsOfTheRoot();
  void EmptyStripes();
  void Traffic();
  void TinyViewports();
  void OneRank();
  void InjectedFailures();
  void MoreBricksThanRanks();
  void MismatchedBricks();
  bool Bricked() const { return this->IsBricked; }
  int Failures() const { return this->Count; }

private:
  // The root's one-rank image of the current view (empty on the other ranks).
  Reference RootReference() { return this->Rank == 0 ? RenderReference(this->Sc) : Reference(); }
  void Check(const Reference& ref, const std::string& what, bool expectSeam);
  // Root: count a check and print its line.
  void Report(bool ok, const std::string& line)
  {
    std::cout << line << (ok ? "  PASS" : "  FAIL") << std::endl;
    this->Count += ok ? 0 : 1;
  }
  // Whether `ok` holds on every rank (a collective).
  bool OnEveryRank(bool ok)
  {
    int mine = ok ? 1 : 0, all = 0;
    this->Ctrl->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
    return all != 0;
  }
  std::string Label() const;

  vtkMPIController* Ctrl;
  const int Rank, N;
  Scene& Sc;
  vtkParallelSurfaceLICPass* Pass;
  const SceneOptions& Opt;
  const std::string SceneName;
  bool IsBricked = false, Enhanced = false, Perlin = false;
  int AntiAlias = 0;
  double Mask = 0;
  double StrongestSeam = 0; // worst band with the buffer zones off, over the cameras
  int Count = 0;            // failed checks (the root's)
};

//------------------------------------------------------------------------------
bool MPITest::Configure(int argc, char* argv[])
{
  vtkParallelSurfaceLICPass* pass = this->Pass;
  pass->GetParallelSettings()->SetMinimumStripeHeight(1);
  this->IsBricked = HasFlag(argc, argv, "--bricked");
  this->Enhanced = HasFlag(argc, argv, "--enhanced");
  pass->SetEnhancedLIC(this->Enhanced);
  this->AntiAlias = std::stoi(Arg(argc, argv, "--antialias", "0"));
  pass->SetAntiAlias(this->AntiAlias);
  pass->SetEnhanceContrast(std::stoi(Arg(argc, argv, "--contrast", "1")));
  // --mask T: pixels of vector magnitude up to T drawn in red (the flag travels with the field)
  this->Mask = std::stod(Arg(argc, argv, "--mask", "0"));
  pass->SetMaskThreshold(this->Mask);
  pass->SetMaskIntensity(this->Mask > 0 ? 1.0 : 0.0);
  pass->SetMaskColor(1.0, 0.0, 0.0);
  // --kernel K --phase P: the convolution kernel (2: animated) and the animation's phase
  pass->SetKernel(std::stoi(Arg(argc, argv, "--kernel", "0")));
  pass->SetAnimationPhase(std::stod(Arg(argc, argv, "--phase", "0")));
  this->Perlin = HasFlag(argc, argv, "--perlin-noise");
  pass->SetGenerateNoiseTexture(this->Perlin); // Perlin grains of 8 px, repeating every 64
  pass->SetNoiseType(2);
  pass->SetNoiseGrainSize(8);
  pass->SetNoiseTextureSize(64);
  if (!this->IsBricked)
  {
    return true;
  }
  // each rank keeps only its brick of the vector volume (one shared sample layer per face)
  if (!this->Sc.Volume)
  {
    std::cerr << "--bricked needs a scene with a vector volume\n";
    return false;
  }
  const psl::Extent whole = psltest::ImageExtent(this->Sc.Volume);
  const psl::Extent mine = psl::SplitExtent(whole, this->N)[this->Rank];
  Brick = psltest::ExtractBrick(this->Sc.Volume, mine);
  WholeVolume = this->Sc.Volume;
  pass->SetVectorVolume(Brick);
  pass->GetParallelSettings()->BrickedVectorFieldOn();
  std::cout << "rank " << this->Rank << " brick " << mine.Lo[0] << ".." << mine.Hi[0] << " x "
            << mine.Lo[1] << ".." << mine.Hi[1] << " x " << mine.Lo[2] << ".." << mine.Hi[2] << " ("
            << mine.Count() << " of " << whole.Count() << " samples)" << std::endl;
  return true;
}

//------------------------------------------------------------------------------
std::string MPITest::Label() const
{
  return this->SceneName + (this->IsBricked ? " bricked" : "") +
         (this->Enhanced ? " enhanced" : "") +
         (this->AntiAlias ? " antialias " + std::to_string(this->AntiAlias) : std::string()) +
         (this->Perlin ? " perlin noise" : "") +
         (this->Mask > 0 ? " mask " + std::to_string(this->Mask) : std::string()) + " np " +
         std::to_string(this->N);
}

//------------------------------------------------------------------------------
// The root compares the frame just rendered with `ref` and prints the result; the other ranks
// only took part in the frame.
void MPITest::Check(const Reference& ref, const std::string& what, bool expectSeam)
{
  if (this->Rank != 0)
  {
    return;
  }
  vtkParallelSurfaceLICPass* pass = this->Pass;
  int w, h;
  const std::vector<float> img = ReadRGB(this->Sc.Window, w, h);
  bool ok = false;
  psl::ErrorStats st;
  if (w == ref.W && h == ref.H)
  {
    st = psl::CompareImages(img.data(), ref.Image.data(), ref.Mask.data(), w, h, 3);
    if (expectSeam)
    {
      // a camera may have nothing covered near the stripe borders: the seam is required in at
      // least one of them (checked after the cameras); each case is printed
      this->StrongestSeam = std::max(this->StrongestSeam, st.WorstBandMean);
      ok = true;
    }
    else
    {
      // a comparison without covered pixels proves nothing
      ok = st.Count > 0 && st.FractionWithin >= 0.9999 && st.Max <= 16.0 / 255 &&
           st.WorstBandMean <= 0.25 / 255;
    }
  }
  double bytes = 0, raw = 0;
  for (int r = 1; r < pass->GetLastFrame()->GetNumberOfRanks(); ++r)
  {
    bytes += RankOf(pass, r).BytesReceived;
    raw += RankOf(pass, r).RawBytes;
  }
  double range[2];
  pass->GetLastFrame()->GetContrastRange(range);
  std::ostringstream line;
  line << this->Label() << " " << what << ": " << st.ToString() << " contrast [" << range[0] << ", "
       << range[1] << "] vs one rank [" << ref.Range[0] << ", " << ref.Range[1] << "] stripes ["
       << Boundaries(pass) << "] bytes " << bytes << " (raw " << raw << ")";
  this->Report(ok, line.str());
  if (!ok)
  {
    std::cout << pass->GetLastFrame()->GetStagePlan();
  }
}

//------------------------------------------------------------------------------
// Every balancing mode at several cameras, then the buffer zones off (the seam must show).
void MPITest::Cameras()
{
  vtkParallelSurfaceLICPass* pass = this->Pass;
  // (90: the view looks along the brick faces normal to y)
  const std::vector<double> azimuths = this->IsBricked ? std::vector<double>{ 0.0, 45.0, 90.0 }
                                                       : std::vector<double>{ 0.0, 40.0, 130.0 };
  for (double az : azimuths)
  {
    this->Sc.Renderer->GetActiveCamera()->Azimuth(az);
    this->Sc.Renderer->ResetCameraClippingRange();
    const Reference ref = this->RootReference();
    for (int mode = 0; mode < 3; ++mode)
    {
      pass->GetParallelSettings()->SetLoadBalancing(mode);
      const int frames = mode == vtkPSLParallelSettings::TIME_BASED ? 4 : 1;
      for (int f = 0; f < frames; ++f)
      {
        this->Sc.Window->Render();
        std::ostringstream what;
        what << "azimuth " << az << " " << ModeName[mode];
        if (frames > 1)
        {
          what << " frame " << f;
        }
        this->Check(ref, what.str(), false);
      }
    }
    if (this->N > 1)
    {
      pass->GetParallelSettings()->SetLoadBalancing(vtkPSLParallelSettings::STATIC_STRIPES);
      pass->GetParallelSettings()->SetBufferZoneScale(0.0);
      this->Sc.Window->Render();
      this->Check(ref,
        "azimuth " + std::to_string(static_cast<int>(az)) +
          " static, buffer zones OFF (seam expected)",
        true);
      pass->GetParallelSettings()->SetBufferZoneScale(1.0);
    }
  }
  if (this->Rank == 0 && this->N > 1)
  {
    std::ostringstream line;
    line << "buffer zones off: strongest seam (worst 8-row band over the cameras) "
         << this->StrongestSeam * 255 << "/255, must exceed 1/255";
    this->Report(this->StrongestSeam > 1.0 / 255, line.str());
  }
}

//------------------------------------------------------------------------------
// Settings that differ on the other ranks: every rank uses the root's (psl::FrameSettings, one
// broadcast), so the image equals the one-rank reference.
void MPITest::SettingsOfTheRoot()
{
  if (this->N <= 1)
  {
    return;
  }
  vtkParallelSurfaceLICPass* pass = this->Pass;
  const Reference ref = this->RootReference();
  pass->GetParallelSettings()->SetLoadBalancing(vtkPSLParallelSettings::STATIC_STRIPES);
  const int steps = pass->GetNumberOfSteps();
  const double stepSize = pass->GetStepSize();
  const int integrator = pass->GetIntegrator();
  const double intensity = pass->GetLICIntensity();
  if (this->Rank != 0)
  {
    pass->SetNumberOfSteps(steps / 2 + 1);
    pass->SetStepSize(2 * stepSize);
    pass->SetIntegrator(vtkParallelSurfaceLICPass::EULER);
    pass->SetLICIntensity(0.3);
  }
  this->Sc.Window->Render();
  this->Check(ref, "settings differing on the other ranks (the root's used)", false);
  pass->SetNumberOfSteps(steps);
  pass->SetStepSize(stepSize);
  pass->SetIntegrator(integrator);
  pass->SetLICIntensity(intensity);
}

//------------------------------------------------------------------------------
// Empty stripes: a minimum height that only some ranks can get.
void MPITest::EmptyStripes()
{
  if (this->N <= 1)
  {
    return;
  }
  const Reference ref = this->RootReference();
  this->Pass->GetParallelSettings()->SetLoadBalancing(vtkPSLParallelSettings::STATIC_STRIPES);
  this->Pass->GetParallelSettings()->SetMinimumStripeHeight(this->Opt.Height / 2 + 1);
  this->Sc.Window->Render();
  this->Check(ref,
    "minimum stripe height " + std::to_string(this->Opt.Height / 2 + 1) + " (empty stripes)",
    false);
  this->Pass->GetParallelSettings()->SetMinimumStripeHeight(1);
}

//------------------------------------------------------------------------------
// Traffic: compressed stripes against raw, then uncompressed.
void MPITest::Traffic()
{
  if (this->N <= 1)
  {
    return;
  }
  vtkParallelSurfaceLICPass* pass = this->Pass;
  const Reference ref = this->RootReference();
  // static stripes: every rank has rows to send (a balancer may leave a rank whose brick alone
  // costs more than the mean without rows, as under the sanitizers' slow-down)
  pass->GetParallelSettings()->SetLoadBalancing(vtkPSLParallelSettings::STATIC_STRIPES);
  this->Sc.Window->Render();
  if (this->Rank == 0)
  {
    double bytes = 0, raw = 0;
    for (int r = 1; r < this->N; ++r)
    {
      bytes += RankOf(pass, r).BytesReceived;
      raw += RankOf(pass, r).RawBytes;
    }
    std::ostringstream line;
    line << "compressed stripes: " << bytes << " bytes sent vs " << raw << " raw ("
         << (bytes > 0 ? raw / bytes : 0) << "x)";
    this->Report(bytes > 0 && bytes < raw, line.str());
  }
  pass->GetParallelSettings()->CompressStripesOff();
  this->Sc.Window->Render();
  this->Check(ref, "uncompressed stripes", false);
  pass->GetParallelSettings()->CompressStripesOn();
}

//------------------------------------------------------------------------------
// More ranks than rows (and tiny viewports): the middle rows of the view at the same pixel scale
// (a narrower view angle), so that the teapot covers them.
void MPITest::TinyViewports()
{
  vtkCamera* cam = this->Sc.Renderer->GetActiveCamera();
  const double angle = cam->GetViewAngle();
  for (int rows : { this->N > 1 ? this->N - 1 : 1, 7 })
  {
    this->Sc.Window->SetSize(96, rows);
    const double pi = 3.14159265358979;
    cam->SetViewAngle(
      2.0 * std::atan(std::tan(angle * pi / 360.0) * rows / this->Opt.Height) * 180.0 / pi);
    const Reference ref = this->RootReference();
    for (int mode = 0; mode < 3; ++mode)
    {
      this->Pass->GetParallelSettings()->SetLoadBalancing(mode);
      this->Sc.Window->Render();
      this->Check(ref, "96x" + std::to_string(rows) + " viewport " + ModeName[mode], false);
    }
  }
  this->Sc.Window->SetSize(this->Opt.Width, this->Opt.Height);
  cam->SetViewAngle(angle);
}

//------------------------------------------------------------------------------
// One rank: no compositing, no traffic.
void MPITest::OneRank()
{
  if (this->N != 1)
  {
    return;
  }
  this->Sc.Window->Render();
  const std::string plan = this->Pass->GetLastFrame()->GetStagePlan();
  this->Report(plan.find("sort-first: off (one rank") != std::string::npos &&
                 this->Pass->GetLastFrame()->GetRecord().BytesSent == 0,
    "one rank: " + plan.substr(0, plan.find('\n')));
}

//------------------------------------------------------------------------------
// Injected failures: every rank finishes the frame and reports the failed rank; the next frame
// is clean again.
void MPITest::InjectedFailures()
{
  vtkParallelSurfaceLICPass* pass = this->Pass;
  for (const char* stage : { "lic", "exception", "count" })
  {
    // the pixel count runs on the root only; the other stages need rows on the failing rank,
    // which static stripes guarantee (balancing may leave a rank whose brick alone costs more
    // than the mean without rows)
    const bool count = std::strcmp(stage, "count") == 0;
    const int bad = count ? 0 : this->N - 1;
    pass->GetParallelSettings()->SetLoadBalancing(
      count ? vtkPSLParallelSettings::PIXEL_COUNTING : vtkPSLParallelSettings::STATIC_STRIPES);
    vtkPSLPassTesting::InjectFailure(pass, stage, bad);
    this->Sc.Window->Render();
    const std::string err = pass->GetLastFrame()->GetError();
    const bool local = this->N == 1 || err.find("rank " + std::to_string(bad)) != std::string::npos;
    const bool everywhere = this->OnEveryRank(local);
    if (this->Rank == 0)
    {
      std::ostringstream line;
      line << "injected failure in '" << stage << "' on rank " << bad
           << ": error on every rank: " << (everywhere ? "yes" : "no") << " (root: \""
           << err.substr(0, err.find('\n')) << "\")";
      this->Report(everywhere, line.str());
    }
    vtkPSLPassTesting::InjectFailure(pass, "");
  }
  this->Sc.Window->Render();
  const bool clean = std::strlen(pass->GetLastFrame()->GetError()) == 0;
  if (this->Rank == 0)
  {
    this->Report(clean, std::string("frame after the failures: ") + (clean ? "no error" : "error"));
  }
}

//------------------------------------------------------------------------------
// Bricked: 2n+1 bricks dealt round-robin (the last rank's given to rank 0, so it holds none; one
// brick with its own origin) against the one-rank image of the whole field.
void MPITest::MoreBricksThanRanks()
{
  if (!this->IsBricked || this->N <= 1)
  {
    return;
  }
  vtkParallelSurfaceLICPass* pass = this->Pass;
  const psl::Extent whole = psltest::ImageExtent(WholeVolume);
  const int pieces = 2 * this->N + 1;
  const std::vector<psl::Extent> bricks = psl::SplitExtent(whole, pieces);
  std::vector<vtkSmartPointer<vtkImageData>> held;
  for (int k = 0; k < pieces; ++k)
  {
    const int owner = k % this->N == this->N - 1 ? 0 : k % this->N;
    if (owner == this->Rank)
    {
      held.push_back(psltest::ExtractBrick(WholeVolume, bricks[k]));
    }
  }
  if (!held.empty())
  {
    // the last brick of this rank with its own origin (index 0 at its corner)
    vtkImageData* last = held.back();
    int e[6];
    last->GetExtent(e);
    double o[3], sp[3];
    last->GetOrigin(o);
    last->GetSpacing(sp);
    for (int a = 0; a < 3; ++a)
    {
      o[a] += e[2 * a] * sp[a];
    }
    last->SetExtent(0, e[1] - e[0], 0, e[3] - e[2], 0, e[5] - e[4]);
    last->SetOrigin(o);
  }
  Brick = held.empty() ? nullptr : held[0];
  pass->SetVectorVolume(Brick);
  pass->GetParallelSettings()->RemoveAllVectorBricks();
  for (std::size_t k = 1; k < held.size(); ++k)
  {
    pass->GetParallelSettings()->AddVectorBrick(held[k]);
  }
  for (double az : { 30.0, 60.0 })
  {
    this->Sc.Renderer->GetActiveCamera()->Azimuth(az);
    this->Sc.Renderer->ResetCameraClippingRange();
    const Reference ref = this->RootReference();
    for (int mode :
      { vtkPSLParallelSettings::STATIC_STRIPES, vtkPSLParallelSettings::PIXEL_COUNTING })
    {
      pass->GetParallelSettings()->SetLoadBalancing(mode);
      this->Sc.Window->Render();
      this->Check(ref,
        std::to_string(pieces) + " bricks on " + std::to_string(this->N) + " ranks (rank " +
          std::to_string(this->N - 1) + " holds none), azimuth +" + std::to_string(int(az)) + " " +
          ModeName[mode],
        false);
    }
  }
  const std::string plan = pass->GetLastFrame()->GetStagePlan();
  const bool ran = plan.find("bricking: ran (" + std::to_string(held.size()) + " of " +
                             std::to_string(pieces) + " brick(s)") != std::string::npos;
  const bool everywhere = this->OnEveryRank(ran);
  if (this->Rank == 0)
  {
    this->Report(everywhere,
      std::string("every rank's plan counts its bricks: ") + (everywhere ? "yes" : "no"));
  }
}

//------------------------------------------------------------------------------
// Bricked: bricks that do not tile the field (overlap, gap, other spacing) fail the frame on
// every rank with the same clear error, no hang, the surfaces drawn without LIC; a valid split
// renders cleanly again.
void MPITest::MismatchedBricks()
{
  if (!this->IsBricked || this->N <= 1)
  {
    return;
  }
  vtkParallelSurfaceLICPass* pass = this->Pass;
  const int rank = this->Rank, n = this->N;
  const psl::Extent whole = psltest::ImageExtent(WholeVolume);
  const std::vector<psl::Extent> mineSplit = psl::SplitExtent(whole, n);
  struct Bad
  {
    const char* What;
    const char* Expect;
  };
  for (const Bad& bad : { Bad{ "overlap", "overlaps the brick of rank" }, Bad{ "gap", "uncovered" },
         Bad{ "spacing", "spacing" } })
  {
    psl::Extent e = mineSplit[rank];
    if (std::strcmp(bad.What, "overlap") == 0 && rank == n - 1)
    {
      // the last rank also takes a layer of cells of its neighbour
      for (int a = 0; a < 3; ++a)
      {
        e.Lo[a] = std::max(whole.Lo[a], e.Lo[a] - 1);
      }
    }
    if (std::strcmp(bad.What, "gap") == 0 && rank == n - 1)
    {
      // the last rank's brick gives up its shared layer and one layer of cells (a brick missing
      // at the volume's edge shrinks the whole instead: nothing can tell)
      for (int a = 0; a < 3; ++a)
      {
        e.Lo[a] = e.Lo[a] > whole.Lo[a] ? e.Lo[a] + 1 : e.Lo[a];
      }
    }
    vtkSmartPointer<vtkImageData> b = psltest::ExtractBrick(WholeVolume, e);
    if (b && std::strcmp(bad.What, "spacing") == 0 && rank == 1)
    {
      double sp[3];
      b->GetSpacing(sp);
      b->SetSpacing(sp[0] * 1.5, sp[1], sp[2]);
    }
    pass->GetParallelSettings()->RemoveAllVectorBricks();
    pass->SetVectorVolume(b);
    this->Sc.Window->Render();
    const std::string err = pass->GetLastFrame()->GetError();
    const bool everywhere = this->OnEveryRank(err.find(bad.Expect) != std::string::npos);
    if (rank == 0)
    {
      this->Report(everywhere, std::string("mismatched bricks (") + bad.What +
                                 "): the error on every rank: " + (everywhere ? "yes" : "no") +
                                 " (\"" + err.substr(0, err.find('\n')) + "\")");
      // a sane image: the surfaces drawn without LIC
      int w, h;
      const std::vector<float> img = ReadRGB(this->Sc.Window, w, h);
      std::size_t drawn = 0;
      for (std::size_t k = 0; k < img.size() / 3; ++k)
      {
        drawn += std::fabs(img[3 * k] - 0.1f) + std::fabs(img[3 * k + 2] - 0.15f) > 0.02f;
      }
      this->Report(
        drawn > 1000 &&
          std::string(pass->GetLastFrame()->GetStagePlan()).find("fallback:") != std::string::npos,
        std::string("mismatched bricks (") + bad.What + "): the surface drawn without LIC (" +
          std::to_string(drawn) + " pixels)");
    }
  }
  Brick = psltest::ExtractBrick(WholeVolume, mineSplit[rank]);
  pass->SetVectorVolume(Brick);
  this->Sc.Window->Render();
  const bool clean = this->OnEveryRank(std::strlen(pass->GetLastFrame()->GetError()) == 0);
  if (rank == 0)
  {
    this->Report(clean, std::string("valid bricks again: ") + (clean ? "no error" : "error"));
  }
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> ctrl;
  ctrl->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(ctrl);
  int failures = 0;
  {
    const std::string sceneName = Arg(argc, argv, "--scene", "teapot");
    SceneOptions opt;
    opt.Width = 320;
    opt.Height = 300;
    Scene sc;
    if (!MakeScene(sceneName, opt, sc))
    {
      ctrl->Finalize();
      return 1;
    }
    MPITest test(ctrl, sc, opt, sceneName);
    if (!test.Configure(argc, argv))
    {
      ctrl->Finalize();
      return 1;
    }
    test.Cameras();
    test.SettingsOfTheRoot();
    test.EmptyStripes();
    test.Traffic();
    test.TinyViewports();
    test.OneRank();
    test.InjectedFailures();
    test.MoreBricksThanRanks();
    test.MismatchedBricks();
    failures = test.Failures();
  }
  int all = 0;
  ctrl->AllReduce(&failures, &all, 1, vtkCommunicator::SUM_OP);
  ctrl->Finalize();
  return all ? 1 : 0;
}
