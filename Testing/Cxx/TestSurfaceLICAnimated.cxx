// SPDX-License-Identifier: BSD-3-Clause
// The animated LIC (Kernel ANIMATED, AnimationPhase) on one rank:
//  - periodic: phases 0, 1 and -3 give the same image, and so do 0.25 and 1.25;
//  - consecutive frames of a 10-frame loop (phases 0 and 0.1) differ: mean > 2/255 over the
//    covered pixels;
//  - the texture moves along the flow: between phases 0.1 k and 0.1 k + 0.2 (k = 0 .. 9, the
//    whole cycle) the displacement of each 24 px block of the LIC (psl::BlockShift, normalised
//    cross-correlation of the LIC smoothed by a 3x3 binomial filter) is parallel to the block's
//    projected vectors, pointing downstream, within 10 degrees on at least 90% of the blocks where
//    the field is coherent (at least 100 blocks); with normalised vectors its median length is
//    within 50% of the kernel's (NumberOfSteps + 1) x StepSize x 0.2 px (a uniform speed);
//  - with NormalizeVectors off the speed follows the vector magnitude: the fastest third of the
//    blocks moves farther than the slowest third, by their speed ratio within 30% (a speed ratio
//    of at least 1.5; blocks whose expected shift is 1 to 4 px, the range the correlation
//    measures).
//   TestSurfaceLICAnimated --scene teapot|slice
#include "PSLTestScenes.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLPassTesting.h"

#include "psl_image_metrics.h"

#include "vtkFloatArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace psltest;

namespace {
struct Motion
{
  int Blocks = 0;              // blocks with a coherent field and a measured shift
  int Parallel = 0;            // ... whose shift is within 10 degrees of the field, downstream
  std::vector<double> Lengths; // the shifts' lengths, px
  std::vector<double> Speeds;  // the blocks' mean image-space speeds, px per unit time
};

// The captured LIC, smoothed by the 3x3 binomial filter (as particle image velocimetry smooths
// its images: the correlation peak of a texture with 1 px features otherwise locks to whole
// pixels).
std::vector<float> SmoothedLIC(Scene& sc, int w, int h)
{
  vtkFloatArray* lic = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
  std::vector<float> in(lic->GetPointer(0), lic->GetPointer(0) + lic->GetNumberOfValues());
  std::vector<float> out = in;
  for (int y = 1; y + 1 < h; ++y)
  {
    for (int x = 1; x + 1 < w; ++x)
    {
      double sum = 0;
      for (int j = -1; j <= 1; ++j)
      {
        for (int i = -1; i <= 1; ++i)
        {
          sum +=
            (i == 0 ? 2 : 1) * (j == 0 ? 2 : 1) * in[static_cast<std::size_t>(y + j) * w + x + i];
        }
      }
      out[static_cast<std::size_t>(y) * w + x] = static_cast<float>(sum / 16);
    }
  }
  return out;
}

// The block's field: whether it and its search margin are covered, its mean unit direction
// (coherence: its length) and its mean speed.
bool BlockField(const psl::VectorImage& f, int x0, int y0, int size, int grow, double u[2],
  double& coherence, double& speed)
{
  u[0] = u[1] = speed = 0;
  const double n = static_cast<double>(size) * size;
  for (int y = y0 - grow; y < y0 + size + grow; ++y)
  {
    for (int x = x0 - grow; x < x0 + size + grow; ++x)
    {
      const std::size_t k = static_cast<std::size_t>(y) * f.Width + x;
      if (!f.Covered[k])
      {
        return false;
      }
      const double vx = f.Vectors[2 * k], vy = f.Vectors[2 * k + 1], len = std::hypot(vx, vy);
      if (len > 0 && x >= x0 && x < x0 + size && y >= y0 && y < y0 + size)
      {
        u[0] += vx / len / n;
        u[1] += vy / len / n;
        speed += len / n;
      }
    }
  }
  coherence = std::hypot(u[0], u[1]);
  return true;
}

// The LIC's motion between phases p0 and p1, over 24 px blocks where the field's direction is
// coherent (its unit vectors' mean at least 0.97 long); blocks whose expected shift (`expected`
// px per unit of speed, 0: any) is outside [1, 4] px are left out.
void MeasureMotion(Scene& sc, double p0, double p1, double perSpeed, Motion& m)
{
  sc.Pass->SetAnimationPhase(p0);
  sc.Window->Render();
  const psl::VectorImage f = CapturedField(sc);
  const int w = f.Width, h = f.Height, size = 24, maxShift = 7, grow = maxShift + 1;
  const std::vector<float> a = SmoothedLIC(sc, w, h);
  sc.Pass->SetAnimationPhase(p1);
  sc.Window->Render();
  const std::vector<float> b = SmoothedLIC(sc, w, h);
  if (w == 0 || a.size() != b.size() || a.size() != static_cast<std::size_t>(w) * h)
  {
    return;
  }
  for (int y0 = grow; y0 + size + grow <= h; y0 += size)
  {
    for (int x0 = grow; x0 + size + grow <= w; x0 += size)
    {
      double u[2], coherence, speed, d[2];
      if (!BlockField(f, x0, y0, size, grow, u, coherence, speed) || coherence < 0.97 ||
          (perSpeed > 0 && (perSpeed * speed < 1 || perSpeed * speed > 4)) ||
          !psl::BlockShift(a.data(), b.data(), w, h, x0, y0, size, maxShift, d))
      {
        continue;
      }
      const double dl = std::hypot(d[0], d[1]);
      const double cosine = dl > 0 ? (d[0] * u[0] + d[1] * u[1]) / (dl * coherence) : 0.0;
      ++m.Blocks;
      m.Parallel += cosine >= std::cos(10.0 * 3.14159265358979 / 180.0) ? 1 : 0;
      m.Lengths.push_back(dl);
      m.Speeds.push_back(speed);
    }
  }
}

// MeasureMotion() over the pairs of phases (0.1 k, 0.1 k + 0.2), k = 0 .. 9: every part of the
// cycle, the cross-fades of the pulses included.
Motion MotionOverCycle(Scene& sc, double perSpeed)
{
  Motion m;
  for (int k = 0; k < 10; ++k)
  {
    MeasureMotion(sc, 0.1 * k, 0.1 * k + 0.2, perSpeed, m);
  }
  return m;
}

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0;
  }
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The median shift and the median speed of the slowest and the fastest third of the blocks.
void Terciles(const Motion& m, double slow[2], double fast[2])
{
  std::vector<std::size_t> order(m.Speeds.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  std::sort(order.begin(), order.end(),
    [&](std::size_t i, std::size_t j) { return m.Speeds[i] < m.Speeds[j]; });
  const std::size_t third = order.size() / 3;
  std::vector<double> ss, sv, fs, fv;
  for (std::size_t k = 0; k < third; ++k)
  {
    ss.push_back(m.Lengths[order[k]]);
    sv.push_back(m.Speeds[order[k]]);
    fs.push_back(m.Lengths[order[order.size() - 1 - k]]);
    fv.push_back(m.Speeds[order[order.size() - 1 - k]]);
  }
  slow[0] = Median(ss);
  slow[1] = Median(sv);
  fast[0] = Median(fs);
  fast[1] = Median(fv);
}

// Phases taken modulo 1, and consecutive frames differing.
int CheckPeriodic(Scene& sc, const std::vector<std::uint8_t>& mask)
{
  int failures = 0;
  auto image = [&](double phase) {
    sc.Pass->SetAnimationPhase(phase);
    sc.Window->Render();
    int w, h;
    return ReadRGB(sc.Window, w, h);
  };
  const int w = sc.Window->GetSize()[0], h = sc.Window->GetSize()[1];
  const std::vector<float> i0 = image(0.0), i1 = image(1.0), im3 = image(-3.0);
  const std::vector<float> q = image(0.25), q1 = image(1.25), next = image(0.1);
  const psl::ErrorStats s1 = psl::CompareImages(i0.data(), i1.data(), mask.data(), w, h, 3);
  const psl::ErrorStats s3 = psl::CompareImages(i0.data(), im3.data(), mask.data(), w, h, 3);
  const psl::ErrorStats sq = psl::CompareImages(q.data(), q1.data(), mask.data(), w, h, 3);
  const psl::ErrorStats sn = psl::CompareImages(i0.data(), next.data(), mask.data(), w, h, 3);
  failures +=
    ReportCheck("phase 1 against phase 0: " + s1.ToString(), s1.Count > 1000 && s1.Max == 0);
  failures +=
    ReportCheck("phase -3 against phase 0: " + s3.ToString(), s3.Count > 1000 && s3.Max == 0);
  failures +=
    ReportCheck("phase 1.25 against phase 0.25: " + sq.ToString(), sq.Count > 1000 && sq.Max == 0);
  failures += ReportCheck("phase 0.1 against phase 0 (consecutive frames of a 10-frame loop): " +
                            sn.ToString() + " (expected to differ)",
    sn.Count > 1000 && sn.Mean > 2.0 / 255);
  return failures;
}
}

int main(int argc, char* argv[])
{
  Scene sc;
  std::string sceneName;
  if (!MakeSceneFromArgs(argc, argv, sc, sceneName))
  {
    return 1;
  }
  sc.Pass->SetKernel(vtkParallelSurfaceLICPass::ANIMATED);
  sc.Pass->SetNumberOfSteps(40);
  sc.Pass->SetStepSize(0.25);
  vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
  sc.Window->Render();
  const psl::VectorImage f = CapturedField(sc);
  int failures = CheckPeriodic(sc, f.Covered);
  const std::string png = Arg(argc, argv, "--png", "");
  if (!png.empty())
  {
    for (double ph : { 0.0, 0.25 })
    {
      sc.Pass->SetAnimationPhase(ph);
      sc.Window->Render();
      SavePNG(sc.Window, png + "_" + std::to_string(ph).substr(0, 4) + ".png");
    }
    sc.Pass->SetKernel(vtkParallelSurfaceLICPass::BOX);
    sc.Window->Render();
    SavePNG(sc.Window, png + "_box.png");
    sc.Pass->SetKernel(vtkParallelSurfaceLICPass::ANIMATED);
  }

  // the motion with normalised vectors: uniform speed, (40 + 1) x 0.25 x 0.2 = 2.05 px
  const double expected = (40 + 1) * 0.25 * 0.2;
  const Motion m = MotionOverCycle(sc, 0.0);
  const double share = m.Blocks ? static_cast<double>(m.Parallel) / m.Blocks : 0.0;
  const double med = Median(m.Lengths);
  failures +=
    ReportCheck(sceneName + " normalised vectors, phase steps of 0.2 over the cycle: " +
                  std::to_string(m.Parallel) + " of " + std::to_string(m.Blocks) +
                  " coherent blocks moved downstream within 10 degrees of the field (" +
                  std::to_string(100 * share) + "%), median shift " + std::to_string(med) +
                  " px (kernel " + std::to_string(expected) + " px)",
      m.Blocks >= 100 && share >= 0.9 && med > 0.5 * expected && med < 1.5 * expected);

  // unnormalised: the speed follows the magnitude (a step in units of time that moves the median
  // pixel by the same 2.05 px)
  sc.Pass->SetNormalizeVectors(false);
  sc.Window->Render();
  const psl::VectorImage raw = CapturedField(sc);
  std::vector<double> speeds;
  for (std::size_t k = 0; k < raw.Covered.size(); ++k)
  {
    if (raw.Covered[k])
    {
      speeds.push_back(std::hypot(raw.Vectors[2 * k], raw.Vectors[2 * k + 1]));
    }
  }
  const double step = 0.25 / std::max(1e-6, Median(speeds));
  sc.Pass->SetStepSize(step);
  const Motion u = MotionOverCycle(sc, (40 + 1) * step * 0.2);
  double slow[2] = { 0, 0 }, fast[2] = { 0, 0 };
  Terciles(u, slow, fast);
  const double speedRatio = slow[1] > 0 ? fast[1] / slow[1] : 0.0;
  const double shiftRatio = slow[0] > 0 ? fast[0] / slow[0] : 0.0;
  failures += ReportCheck(
    sceneName + " vectors not normalised (step " + std::to_string(step) + " units of time), " +
      std::to_string(u.Blocks) + " blocks: the fastest third (median " + std::to_string(fast[1]) +
      " px per unit time) moved " + std::to_string(fast[0]) + " px, the slowest (" +
      std::to_string(slow[1]) + ") " + std::to_string(slow[0]) + " px: shift ratio " +
      std::to_string(shiftRatio) + " for a speed ratio " + std::to_string(speedRatio),
    u.Blocks >= 50 && speedRatio >= 1.5 && shiftRatio >= 0.7 * speedRatio &&
      shiftRatio <= 1.3 * speedRatio);
  std::cout << "stage plan of the last frame:\n" << sc.Pass->GetLastFrame()->GetStagePlan();
  return failures == 0 ? 0 : 1;
}
