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
#include "vtkPSLPassTesting.h"

#include "psl_bricks.h"
#include "psl_image_metrics.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMPIController.h"
#include "vtkPSLStripeCompositer.h"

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
  const bool bricked = sc.Pass->GetBrickedVectorField();
  if (bricked)
  {
    sc.Pass->SetVectorVolume(WholeVolume);
    sc.Pass->BrickedVectorFieldOff();
  }
  sc.Pass->StripeCompositingOff();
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
  sc.Pass->GetLastContrastRange(ref.Range);
  vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, false);
  sc.Pass->StripeCompositingOn();
  if (bricked)
  {
    sc.Pass->SetVectorVolume(Brick);
    sc.Pass->BrickedVectorFieldOn();
  }
  return ref;
}

std::string Boundaries(vtkParallelSurfaceLICPass* pass)
{
  vtkNew<vtkIntArray> b;
  pass->GetLastStripeBoundaries(b);
  std::ostringstream os;
  for (vtkIdType i = 0; i < b->GetNumberOfTuples(); ++i)
  {
    os << (i ? "," : "") << b->GetValue(i);
  }
  return os.str();
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> ctrl;
  ctrl->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(ctrl);
  const int rank = ctrl->GetLocalProcessId();
  const int n = ctrl->GetNumberOfProcesses();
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
    vtkParallelSurfaceLICPass* pass = sc.Pass;
    pass->SetMinimumStripeHeight(1);
    const bool bricked = HasFlag(argc, argv, "--bricked");
    const bool enhanced = HasFlag(argc, argv, "--enhanced");
    pass->SetEnhancedLIC(enhanced);
    const int antiAlias = std::stoi(Arg(argc, argv, "--antialias", "0"));
    pass->SetAntiAlias(antiAlias);
    pass->SetEnhanceContrast(std::stoi(Arg(argc, argv, "--contrast", "1")));
    // --mask T: pixels of vector magnitude up to T drawn in red (the flag travels with the field)
    const double mask = std::stod(Arg(argc, argv, "--mask", "0"));
    pass->SetMaskThreshold(mask);
    pass->SetMaskIntensity(mask > 0 ? 1.0 : 0.0);
    pass->SetMaskColor(1.0, 0.0, 0.0);
    // --kernel K --phase P: the convolution kernel (2: animated) and the animation's phase
    pass->SetKernel(std::stoi(Arg(argc, argv, "--kernel", "0")));
    pass->SetAnimationPhase(std::stod(Arg(argc, argv, "--phase", "0")));
    const bool perlin = HasFlag(argc, argv, "--perlin-noise");
    pass->SetGenerateNoiseTexture(perlin); // Perlin grains of 8 px, repeating every 64
    pass->SetNoiseType(2);
    pass->SetNoiseGrainSize(8);
    pass->SetNoiseTextureSize(64);
    if (bricked)
    {
      // each rank keeps only its brick of the vector volume (one shared sample layer per face)
      if (!sc.Volume)
      {
        std::cerr << "--bricked needs a scene with a vector volume\n";
        ctrl->Finalize();
        return 1;
      }
      const psl::Extent whole = psltest::ImageExtent(sc.Volume);
      const psl::Extent mine = psl::SplitExtent(whole, n)[rank];
      Brick = psltest::ExtractBrick(sc.Volume, mine);
      WholeVolume = sc.Volume;
      pass->SetVectorVolume(Brick);
      pass->BrickedVectorFieldOn();
      std::cout << "rank " << rank << " brick " << mine.Lo[0] << ".." << mine.Hi[0] << " x "
                << mine.Lo[1] << ".." << mine.Hi[1] << " x " << mine.Lo[2] << ".." << mine.Hi[2]
                << " (" << mine.Count() << " of " << whole.Count() << " samples)" << std::endl;
    }

    double strongestSeam = 0; // worst band with the buffer zones off, over the cameras
    // The root renders, checks and prints; the other ranks only take part in the frames.
    auto check = [&](const Reference& ref, const std::string& what, bool expectSeam) {
      if (rank != 0)
      {
        return;
      }
      int w, h;
      const std::vector<float> img = ReadRGB(sc.Window, w, h);
      bool pass_ = false;
      psl::ErrorStats st;
      if (w == ref.W && h == ref.H)
      {
        st = psl::CompareImages(img.data(), ref.Image.data(), ref.Mask.data(), w, h, 3);
        if (expectSeam)
        {
          // a camera may have nothing covered near the stripe borders: the seam is required in
          // at least one of them (checked after the cameras); each case is printed
          strongestSeam = std::max(strongestSeam, st.WorstBandMean);
          pass_ = true;
        }
        else
        {
          // a comparison without covered pixels proves nothing
          pass_ = st.Count > 0 && st.FractionWithin >= 0.9999 && st.Max <= 16.0 / 255 &&
                  st.WorstBandMean <= 0.25 / 255;
        }
      }
      double bytes = 0, raw = 0;
      for (int r = 1; r < pass->GetLastNumberOfRanks(); ++r)
      {
        bytes += pass->GetLastRankValue(r, "bytes");
        raw += pass->GetLastRankValue(r, "raw");
      }
      double range[2];
      pass->GetLastContrastRange(range);
      std::cout << sceneName << (bricked ? " bricked" : "") << (enhanced ? " enhanced" : "")
                << (antiAlias ? " antialias " + std::to_string(antiAlias) : std::string())
                << (perlin ? " perlin noise" : "")
                << (mask > 0 ? " mask " + std::to_string(mask) : std::string()) << " np " << n
                << " " << what << ": " << st.ToString() << " contrast [" << range[0] << ", "
                << range[1] << "] vs one rank [" << ref.Range[0] << ", " << ref.Range[1]
                << "] stripes [" << Boundaries(pass) << "] bytes " << bytes << " (raw " << raw
                << ")" << (pass_ ? "  PASS" : "  FAIL") << std::endl;
      if (!pass_)
      {
        std::cout << pass->GetLastStagePlan();
      }
      failures += pass_ ? 0 : 1;
    };

    const char* modeName[] = { "static", "time-based", "pixel-counting" };
    // (90: the view looks along the brick faces normal to y)
    const std::vector<double> azimuths =
      bricked ? std::vector<double>{ 0.0, 45.0, 90.0 } : std::vector<double>{ 0.0, 40.0, 130.0 };
    for (double az : azimuths)
    {
      sc.Renderer->GetActiveCamera()->Azimuth(az);
      sc.Renderer->ResetCameraClippingRange();
      Reference ref;
      if (rank == 0)
      {
        ref = RenderReference(sc);
      }
      for (int mode = 0; mode < 3; ++mode)
      {
        pass->SetLoadBalancing(mode);
        const int frames = mode == vtkParallelSurfaceLICPass::TIME_BASED ? 4 : 1;
        for (int f = 0; f < frames; ++f)
        {
          sc.Window->Render();
          std::ostringstream what;
          what << "azimuth " << az << " " << modeName[mode];
          if (frames > 1)
          {
            what << " frame " << f;
          }
          check(ref, what.str(), false);
        }
      }
      if (n > 1)
      {
        pass->SetLoadBalancing(vtkParallelSurfaceLICPass::STATIC_STRIPES);
        pass->SetBufferZoneScale(0.0);
        sc.Window->Render();
        check(ref,
          "azimuth " + std::to_string(static_cast<int>(az)) +
            " static, buffer zones OFF (seam expected)",
          true);
        pass->SetBufferZoneScale(1.0);
      }
    }

    if (rank == 0 && n > 1)
    {
      const bool ok = strongestSeam > 1.0 / 255;
      std::cout << "buffer zones off: strongest seam (worst 8-row band over the cameras) "
                << strongestSeam * 255 << "/255, must exceed 1/255" << (ok ? "  PASS" : "  FAIL")
                << std::endl;
      failures += ok ? 0 : 1;
    }

    // Settings that differ on the other ranks: every rank uses the root's (psl::FrameSettings,
    // one broadcast), so the image equals the one-rank reference.
    if (n > 1)
    {
      Reference ref;
      if (rank == 0)
      {
        ref = RenderReference(sc);
      }
      pass->SetLoadBalancing(vtkParallelSurfaceLICPass::STATIC_STRIPES);
      const int steps = pass->GetNumberOfSteps();
      const double stepSize = pass->GetStepSize();
      const int integrator = pass->GetIntegrator();
      const double intensity = pass->GetLICIntensity();
      if (rank != 0)
      {
        pass->SetNumberOfSteps(steps / 2 + 1);
        pass->SetStepSize(2 * stepSize);
        pass->SetIntegrator(vtkParallelSurfaceLICPass::EULER);
        pass->SetLICIntensity(0.3);
      }
      sc.Window->Render();
      check(ref, "settings differing on the other ranks (the root's used)", false);
      pass->SetNumberOfSteps(steps);
      pass->SetStepSize(stepSize);
      pass->SetIntegrator(integrator);
      pass->SetLICIntensity(intensity);
    }

    // Empty stripes: a minimum height that only some ranks can get.
    if (n > 1)
    {
      Reference ref;
      if (rank == 0)
      {
        ref = RenderReference(sc);
      }
      pass->SetLoadBalancing(vtkParallelSurfaceLICPass::STATIC_STRIPES);
      pass->SetMinimumStripeHeight(opt.Height / 2 + 1);
      sc.Window->Render();
      check(ref, "minimum stripe height " + std::to_string(opt.Height / 2 + 1) + " (empty stripes)",
        false);
      pass->SetMinimumStripeHeight(1);
    }

    // Traffic: compressed stripes against raw, then uncompressed.
    if (n > 1)
    {
      Reference ref;
      if (rank == 0)
      {
        ref = RenderReference(sc);
      }
      // static stripes: every rank has rows to send (a balancer may leave a rank whose brick
      // alone costs more than the mean without rows, as under the sanitizers' slow-down)
      pass->SetLoadBalancing(vtkParallelSurfaceLICPass::STATIC_STRIPES);
      sc.Window->Render();
      double bytes = 0, raw = 0;
      for (int r = 1; rank == 0 && r < n; ++r)
      {
        bytes += pass->GetLastRankValue(r, "bytes");
        raw += pass->GetLastRankValue(r, "raw");
      }
      if (rank == 0)
      {
        const bool ok = bytes > 0 && bytes < raw;
        std::cout << "compressed stripes: " << bytes << " bytes sent vs " << raw << " raw ("
                  << (bytes > 0 ? raw / bytes : 0) << "x)" << (ok ? "  PASS" : "  FAIL")
                  << std::endl;
        failures += ok ? 0 : 1;
      }
      pass->CompressStripesOff();
      sc.Window->Render();
      check(ref, "uncompressed stripes", false);
      pass->CompressStripesOn();
    }

    // More ranks than rows (and tiny viewports): the middle rows of the view at the same pixel
    // scale (a narrower view angle), so that the teapot covers them.
    vtkCamera* cam = sc.Renderer->GetActiveCamera();
    const double angle = cam->GetViewAngle();
    for (int rows : { n > 1 ? n - 1 : 1, 7 })
    {
      sc.Window->SetSize(96, rows);
      const double pi = 3.14159265358979;
      cam->SetViewAngle(
        2.0 * std::atan(std::tan(angle * pi / 360.0) * rows / opt.Height) * 180.0 / pi);
      Reference ref;
      if (rank == 0)
      {
        ref = RenderReference(sc);
      }
      for (int mode = 0; mode < 3; ++mode)
      {
        pass->SetLoadBalancing(mode);
        sc.Window->Render();
        check(ref, "96x" + std::to_string(rows) + " viewport " + modeName[mode], false);
      }
    }
    sc.Window->SetSize(opt.Width, opt.Height);
    cam->SetViewAngle(angle);

    // One rank: no compositing, no traffic.
    if (n == 1)
    {
      sc.Window->Render();
      const std::string plan = pass->GetLastStagePlan();
      const bool ok = plan.find("sort-first: off (one rank") != std::string::npos &&
                      pass->GetCompositer()->GetLastBytesSent() == 0;
      std::cout << "one rank: " << plan.substr(0, plan.find('\n')) << (ok ? "  PASS" : "  FAIL")
                << std::endl;
      failures += ok ? 0 : 1;
    }

    // Injected failures: every rank finishes the frame and reports the failed rank.
    for (const char* stage : { "lic", "exception", "count" })
    {
      // the pixel count runs on the root only; the other stages need rows on the failing rank,
      // which static stripes guarantee (balancing may leave a rank whose brick alone costs more
      // than the mean without rows)
      const bool count = std::strcmp(stage, "count") == 0;
      const int bad = count ? 0 : n - 1;
      pass->SetLoadBalancing(count ? vtkParallelSurfaceLICPass::PIXEL_COUNTING
                                   : vtkParallelSurfaceLICPass::STATIC_STRIPES);
      vtkPSLPassTesting::InjectFailure(pass, stage, bad);
      sc.Window->Render();
      const std::string err = pass->GetLastError();
      const bool local = n == 1 || err.find("rank " + std::to_string(bad)) != std::string::npos;
      int okAll = local ? 1 : 0, okMin = 0;
      ctrl->AllReduce(&okAll, &okMin, 1, vtkCommunicator::MIN_OP);
      if (rank == 0)
      {
        std::cout << "injected failure in '" << stage << "' on rank " << bad
                  << ": error on every rank: " << (okMin ? "yes" : "no") << " (root: \""
                  << err.substr(0, err.find('\n')) << "\")" << (okMin ? "  PASS" : "  FAIL")
                  << std::endl;
      }
      failures += (rank == 0 && !okMin) ? 1 : 0;
      vtkPSLPassTesting::InjectFailure(pass, "");
    }
    // and the next frame is clean again
    sc.Window->Render();
    const bool clean = std::strlen(pass->GetLastError()) == 0;
    if (rank == 0)
    {
      std::cout << "frame after the failures: " << (clean ? "no error  PASS" : "error  FAIL")
                << std::endl;
      failures += clean ? 0 : 1;
    }
    // Bricked: more bricks than ranks (one rank holding none, one brick with its own origin), then
    // bricks that do not tile the field (overlap, gap, other spacing): the same clear error on
    // every rank, no hang, and a clean frame afterwards.
    if (bricked && n > 1)
    {
      const psl::Extent whole = psltest::ImageExtent(WholeVolume);
      auto extract = [&](const psl::Extent& e) { return psltest::ExtractBrick(WholeVolume, e); };
      // 2n+1 bricks dealt round-robin, the last rank's given to rank 0
      const int pieces = 2 * n + 1;
      const std::vector<psl::Extent> bricks = psl::SplitExtent(whole, pieces);
      std::vector<vtkSmartPointer<vtkImageData>> held;
      for (int k = 0; k < pieces; ++k)
      {
        const int owner = k % n == n - 1 ? 0 : k % n;
        if (owner == rank)
        {
          held.push_back(extract(bricks[k]));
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
      pass->RemoveAllVectorBricks();
      for (std::size_t k = 1; k < held.size(); ++k)
      {
        pass->AddVectorBrick(held[k]);
      }
      for (double az : { 30.0, 60.0 })
      {
        sc.Renderer->GetActiveCamera()->Azimuth(az);
        sc.Renderer->ResetCameraClippingRange();
        Reference ref;
        if (rank == 0)
        {
          ref = RenderReference(sc);
        }
        for (int mode :
          { vtkParallelSurfaceLICPass::STATIC_STRIPES, vtkParallelSurfaceLICPass::PIXEL_COUNTING })
        {
          pass->SetLoadBalancing(mode);
          sc.Window->Render();
          check(ref,
            std::to_string(pieces) + " bricks on " + std::to_string(n) + " ranks (rank " +
              std::to_string(n - 1) + " holds none), azimuth +" + std::to_string(int(az)) + " " +
              modeName[mode],
            false);
        }
      }
      const std::string plan = pass->GetLastStagePlan();
      const bool ran = plan.find("bricking: ran (" + std::to_string(held.size()) + " of " +
                                 std::to_string(pieces) + " brick(s)") != std::string::npos;
      int okAll = ran ? 1 : 0, okMin = 0;
      ctrl->AllReduce(&okAll, &okMin, 1, vtkCommunicator::MIN_OP);
      if (rank == 0)
      {
        std::cout << "every rank's plan counts its bricks: " << (okMin ? "yes  PASS" : "no  FAIL")
                  << std::endl;
        failures += okMin ? 0 : 1;
      }

      // bricks that do not tile the field
      const std::vector<psl::Extent> mineSplit = psl::SplitExtent(whole, n);
      struct Bad
      {
        const char* What;
        const char* Expect;
      };
      for (const Bad& bad : { Bad{ "overlap", "overlaps the brick of rank" },
             Bad{ "gap", "uncovered" }, Bad{ "spacing", "spacing" } })
      {
        psl::Extent e = mineSplit[rank];
        vtkSmartPointer<vtkImageData> b;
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
          // the last rank's brick gives up its shared layer and one layer of cells (a brick
          // missing at the volume's edge shrinks the whole instead: nothing can tell)
          for (int a = 0; a < 3; ++a)
          {
            e.Lo[a] = e.Lo[a] > whole.Lo[a] ? e.Lo[a] + 1 : e.Lo[a];
          }
        }
        b = extract(e);
        if (b && std::strcmp(bad.What, "spacing") == 0 && rank == 1)
        {
          double sp[3];
          b->GetSpacing(sp);
          b->SetSpacing(sp[0] * 1.5, sp[1], sp[2]);
        }
        pass->RemoveAllVectorBricks();
        pass->SetVectorVolume(b);
        sc.Window->Render();
        const std::string err = pass->GetLastError();
        const bool local = err.find(bad.Expect) != std::string::npos;
        int ok1 = local ? 1 : 0, okM = 0;
        ctrl->AllReduce(&ok1, &okM, 1, vtkCommunicator::MIN_OP);
        if (rank == 0)
        {
          std::cout << "mismatched bricks (" << bad.What
                    << "): the error on every rank: " << (okM ? "yes" : "no") << " (\""
                    << err.substr(0, err.find('\n')) << "\")" << (okM ? "  PASS" : "  FAIL")
                    << std::endl;
          failures += okM ? 0 : 1;
          // a sane image: the surfaces drawn without LIC
          int w, h;
          const std::vector<float> img = ReadRGB(sc.Window, w, h);
          std::size_t drawn = 0;
          for (std::size_t k = 0; k < img.size() / 3; ++k)
          {
            drawn += std::fabs(img[3 * k] - 0.1f) + std::fabs(img[3 * k + 2] - 0.15f) > 0.02f;
          }
          const bool plain =
            drawn > 1000 &&
            std::string(pass->GetLastStagePlan()).find("fallback:") != std::string::npos;
          std::cout << "mismatched bricks (" << bad.What << "): the surface drawn without LIC ("
                    << drawn << " pixels)" << (plain ? "  PASS" : "  FAIL") << std::endl;
          failures += plain ? 0 : 1;
        }
      }
      // and a valid split renders cleanly again
      Brick = extract(mineSplit[rank]);
      pass->SetVectorVolume(Brick);
      sc.Window->Render();
      const bool clean = std::strlen(pass->GetLastError()) == 0;
      int c1 = clean ? 1 : 0, cM = 0;
      ctrl->AllReduce(&c1, &cM, 1, vtkCommunicator::MIN_OP);
      if (rank == 0)
      {
        std::cout << "valid bricks again: " << (cM ? "no error  PASS" : "error  FAIL") << std::endl;
        failures += cM ? 0 : 1;
      }
    }
  }
  int all = 0;
  ctrl->AllReduce(&failures, &all, 1, vtkCommunicator::SUM_OP);
  ctrl->Finalize();
  return all ? 1 : 0;
}
