// SPDX-License-Identifier: BSD-3-Clause
// The reference's Table 2.1: a teapot rotating about its main axis inside a vector volume,
// sort-first stripes on N MPI ranks, static vs time-based vs pixel-counting balancing. Run under
// mpirun (one process per rank, LP_NUM_THREADS=1 so that a rank's process CPU time is its own
// work).
//
//   mpirun -np N psl_bench_stripes --width 800 --height 800 --volume 128 --frames 36
//          --degrees 10 --modes static,time,pixel --json out.json [--zoom 1]
//          [--warmup 5] [--compress 1] [--time-rate 0.5] [--count-factor 5] [--link-replay]
//          [--seam-check 1]
//
// Per mode: `--warmup` frames at the start position (default 5, not recorded: shader compilation,
// and time-based balancing's convergence from static stripes, which the unit tests and the
// per-frame JSON with --warmup 0 show), then `frames` frames, the teapot turning by
// `degrees` about its vertical axis between frames. The root records, per frame and rank, the
// process CPU time of every stage, the bytes received from each rank and their raw size, and the
// wall-clock time of the whole frame (Render() + glFinish on the root; the frame ends with a
// collective, so every rank has finished). Writes one JSON document; Testing/Benchmarks/
// stripes_report.py turns the documents of several N into the table and the plot.
// --link-replay: after every frame the ranks send the root that frame's stripe bytes again, timed
// alone (LinkReplay.h; scripts/bench hosts, ranks on simulated hosts): "link_s", "link_bytes",
// and "link_latency_s", the same replay with one byte a sender.
#include "LinkReplay.h"
#include "PSLTestScenes.h"

#include "psl_clock.h"
#include "psl_image_metrics.h"

#include "psl_bricks.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMPIController.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLParallelSettings.h"
#include "vtkPSLPassTesting.h"
#include "vtkPSLStripeCompositer.h"
#include "vtkSmartPointer.h"

#include <fstream>
#include <iostream>
#include <sstream>

using namespace psltest;

namespace {
const char* const Stages[] = { "count", "delegate", "noise", "brick", "projection", "colors", "lic",
  "shade", "readback", "encode", "decode", "composite", "brick.project", "brick.pack",
  "brick.composite", "balance" };

// --bricked: rank `rank` of n generates and keeps only its k neighbouring bricks of the field.
void LoadLocalBricks(vtkParallelSurfaceLICPass* pass, int n, int rank, int fieldN, int k)
{
  psl::Extent whole;
  whole.Hi[0] = whole.Hi[1] = whole.Hi[2] = fieldN - 1;
  const std::vector<psl::Extent> all = psl::SplitExtent(whole, n * k);
  for (int j = 0; j < k; ++j)
  {
    const psl::Extent& mine = all[rank * k + j];
    int ue[6] = { mine.Lo[0], mine.Hi[0], mine.Lo[1], mine.Hi[1], mine.Lo[2], mine.Hi[2] };
    vtkSmartPointer<vtkImageData> brick = MakeTornado(fieldN, ue);
    if (j == 0)
    {
      pass->SetVectorVolume(brick);
    }
    else
    {
      pass->GetParallelSettings()->AddVectorBrick(brick);
    }
  }
  pass->GetParallelSettings()->BrickedVectorFieldOn();
}

// What the command line asks for.
struct Options
{
  int Frames = 36, Warmup = 5, FieldN = 128;
  double Degrees = 10;
  std::string Modes, JsonPath;
  bool LinkReplay = false, SeamCheck = true, Bricked = false;
};

// The last frame of a mode, for its comparison with the same frame rendered by the root alone.
struct LastFrame
{
  std::string Mode;
  std::vector<float> Image;
  int Width = 0, Height = 0;
  double Orientation[3] = { 0, 0, 0 };
};

// The root renders `lf` alone (bricked: from the whole field, which it generates for this check
// only, once) and compares; returns the JSON members of the comparison.
std::string CompareWithOneRank(Scene& sc, const LastFrame& lf, const Options& o, int n,
  vtkSmartPointer<vtkImageData>& wholeField)
{
  vtkParallelSurfaceLICPass* pass = sc.Pass;
  vtkSmartPointer<vtkImageData> brick = pass->GetVectorVolume();
  if (o.Bricked)
  {
    if (!wholeField)
    {
      wholeField = MakeTornado(o.FieldN);
    }
    pass->SetVectorVolume(wholeField);
    pass->GetParallelSettings()->BrickedVectorFieldOff();
  }
  double saved[3];
  sc.Actor->GetOrientation(saved);
  sc.Actor->SetOrientation(lf.Orientation[0], lf.Orientation[1], lf.Orientation[2]);
  pass->GetParallelSettings()->StripeCompositingOff();
  vtkPSLPassTesting::SetCaptureIntermediates(pass, true);
  sc.Window->Render();
  int w1, h1;
  const std::vector<float> single = ReadRGB(sc.Window, w1, h1);
  vtkFloatArray* depth = vtkPSLPassTesting::GetCapturedDepth(pass);
  const int w = lf.Width, h = lf.Height;
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h, 0);
  std::size_t covered = 0;
  for (std::size_t k = 0; k < mask.size() && static_cast<vtkIdType>(k) < depth->GetNumberOfTuples();
       ++k)
  {
    mask[k] = depth->GetValue(static_cast<vtkIdType>(k)) < 1.0f ? 1 : 0;
    covered += mask[k];
  }
  const psl::ErrorStats st =
    psl::CompareImages(lf.Image.data(), single.data(), mask.data(), w, h, 3);
  std::ostringstream out;
  out << ", \"" << lf.Mode << "_seam\": {\"covered_pixels\": " << covered
      << ", \"fraction_within_1\": " << st.FractionWithin << ", \"max\": " << st.Max * 255
      << ", \"worst_band_mean\": " << st.WorstBandMean * 255 << "}";
  vtkPSLPassTesting::SetCaptureIntermediates(pass, false);
  pass->GetParallelSettings()->StripeCompositingOn();
  sc.Actor->SetOrientation(saved);
  if (o.Bricked)
  {
    pass->SetVectorVolume(brick);
    pass->GetParallelSettings()->BrickedVectorFieldOn();
  }
  std::cerr << "np " << n << " " << lf.Mode << ": last frame against one rank: " << st.ToString()
            << "\nlast plan:\n"
            << pass->GetLastFrame()->GetStagePlan();
  return out.str();
}

// One timed frame: its wall time and, with --link-replay, the link's replays.
struct FrameRecord
{
  double Wall = 0;
  LinkReplayResult Link, Latency;
};

// Collective with --link-replay: the frame's stripe bytes again, then one byte a sender (the
// link's fixed cost of a frame's transfer).
void ReplayFrame(vtkMPIController* ctrl, vtkParallelSurfaceLICPass* pass, FrameRecord& rec)
{
  const int n = ctrl->GetNumberOfProcesses();
  std::vector<double> bytes(n, 0.0), one(n, 0.0);
  for (int r = 1; ctrl->GetLocalProcessId() == 0 && r < n; ++r)
  {
    bytes[r] = RankOf(pass, r).BytesReceived;
    one[r] = bytes[r] > 0 ? 1.0 : 0.0;
  }
  rec.Link = ReplayLink(ctrl, bytes);
  rec.Latency = ReplayLink(ctrl, one);
}

// The root's JSON of one frame: the boundaries and every rank's stage CPU times and bytes.
void WriteFrame(
  std::ostream& js, vtkParallelSurfaceLICPass* pass, int n, const FrameRecord& rec, bool linkReplay)
{
  js << "{\"wall\": " << rec.Wall;
  if (linkReplay)
  {
    js << ", \"link_s\": " << rec.Link.Seconds << ", \"link_bytes\": " << rec.Link.Bytes
       << ", \"link_latency_s\": " << rec.Latency.Seconds;
  }
  vtkNew<vtkIntArray> b;
  pass->GetLastFrame()->GetStripeBoundaries(b);
  js << ", \"boundaries\": [";
  for (vtkIdType i = 0; i < b->GetNumberOfTuples(); ++i)
  {
    js << (i ? ", " : "") << b->GetValue(i);
  }
  js << "], \"per_rank\": [";
  for (int r = 0; r < n; ++r)
  {
    js << (r ? ", " : "") << "{";
    bool first = true;
    for (const char* st : Stages)
    {
      double v = n > 1 ? StageOf(RankOf(pass, r).StageCPUSeconds, st)
                       : pass->GetLastFrame()->GetStageCPUTime(st);
      js << (first ? "" : ", ") << "\"" << st << "\": " << v;
      first = false;
    }
    const double licWall = n > 1 ? StageOf(RankOf(pass, r).StageSeconds, "lic")
                                 : pass->GetLastFrame()->GetStageTime("lic");
    js << ", \"lic_wall\": " << licWall;
    const vtkPSLRankStatistics& st = RankOf(pass, r);
    js << ", \"brick.bytes\": " << st.BrickBytes
       << ", \"volume.texture.bytes\": " << st.VolumeTextureBytes
       << ", \"volume.host.bytes\": " << st.VolumeHostBytes
       << ", \"rss.peak.bytes\": " << st.PeakRSSBytes;
    js << ", \"bytes\": " << (n > 1 ? RankOf(pass, r).BytesReceived : 0.0)
       << ", \"raw\": " << (n > 1 ? RankOf(pass, r).RawBytes : 0.0) << "}";
  }
  js << "]}";
}

// The warm-up and the timed frames of one balancing mode; the root writes them to `js`.
void RunMode(
  vtkMPIController* ctrl, Scene& sc, const Options& o, const std::string& mode, std::ostream& js)
{
  vtkParallelSurfaceLICPass* pass = sc.Pass;
  const int n = ctrl->GetNumberOfProcesses();
  pass->GetParallelSettings()->SetLoadBalancing(
    mode == "static" ? vtkPSLParallelSettings::STATIC_STRIPES
    : mode == "time" ? vtkPSLParallelSettings::TIME_BASED
                     : vtkPSLParallelSettings::PIXEL_COUNTING);
  sc.Actor->SetOrientation(0, 0, 0);
  for (int k = 0; k < o.Warmup; ++k)
  {
    sc.Window->Render(); // warm-up: shaders, targets, time-based balancing's first frames
  }
  js << "\"" << mode << "\": [";
  for (int f = 0; f < o.Frames; ++f)
  {
    sc.Actor->RotateZ(o.Degrees); // every rank turns its copy the same way
    FrameRecord rec;
    const double w0 = psl::WallSeconds();
    sc.Window->Render();
    sc.Window->WaitForCompletion();
    rec.Wall = psl::WallSeconds() - w0;
    if (o.LinkReplay && n > 1)
    {
      ReplayFrame(ctrl, pass, rec);
    }
    if (ctrl->GetLocalProcessId() == 0)
    {
      js << (f ? ", " : "");
      WriteFrame(js, pass, n, rec, o.LinkReplay);
    }
  }
  js << "]";
}

// The benchmark's options from the command line (the scene's into `opt`).
Options ReadOptions(int argc, char* argv[], SceneOptions& opt)
{
  opt.Width = std::stoi(Arg(argc, argv, "--width", "800"));
  opt.Height = std::stoi(Arg(argc, argv, "--height", "800"));
  opt.VolumeResolution = std::stoi(Arg(argc, argv, "--volume", "128"));
  Options o;
  o.Frames = std::stoi(Arg(argc, argv, "--frames", "36"));
  o.Degrees = std::stod(Arg(argc, argv, "--degrees", "10"));
  o.Modes = Arg(argc, argv, "--modes", "static,time,pixel");
  o.JsonPath = Arg(argc, argv, "--json", "");
  o.Warmup = std::stoi(Arg(argc, argv, "--warmup", "5"));
  o.LinkReplay = HasFlag(argc, argv, "--link-replay");
  // --seam-check 0: no comparison of each mode's last frame with a one-rank render (bricked, it
  // needs the whole field on the root)
  o.SeamCheck = Arg(argc, argv, "--seam-check", "1") != "0";
  // --bricked: every rank generates and keeps only its brick of the field (the analytic source
  // computes just the requested sub-extent), the scene's own volume is a token 8^3
  o.Bricked = HasFlag(argc, argv, "--bricked");
  o.FieldN = opt.VolumeResolution;
  if (o.Bricked)
  {
    opt.VolumeResolution = 8;
  }
  return o;
}

// The pass's settings of the benchmark (the recorded tables' where they differ from the defaults).
void ConfigurePass(vtkParallelSurfaceLICPass* pass, int argc, char* argv[])
{
  pass->MeasureStageTimesOn();
  pass->GetParallelSettings()->SetCompressStripes(Arg(argc, argv, "--compress", "1") != "0");
  // RK4, the integrator of the reference and of the recorded tables (the pass's default is RK2)
  pass->SetIntegrator(vtkParallelSurfaceLICPass::RK4);
  // --enhanced 0 and --zone-scale S: diagnostics of the stripes' overheads (single-pass LIC;
  // buffer zones S times their needed height: 0 gives seams)
  pass->SetEnhancedLIC(Arg(argc, argv, "--enhanced", "1") != "0");
  pass->GetParallelSettings()->SetBufferZoneScale(std::stod(Arg(argc, argv, "--zone-scale", "1")));
  // (0.5 and 5: the settings of the recorded tables; the pass's defaults are now 0.75 and 8)
  pass->GetParallelSettings()->SetTimeBalanceDamping(
    std::stod(Arg(argc, argv, "--time-rate", "0.5")));
  pass->GetParallelSettings()->SetPixelCountFactor(
    std::stoi(Arg(argc, argv, "--count-factor", "5")));
}

// Every mode of o.Modes in turn, each with its last frame compared with a one-rank render; the
// JSON document (complete on the root).
std::string RunModes(vtkMPIController* ctrl, Scene& sc, const Options& o, int width, int height)
{
  const int rank = ctrl->GetLocalProcessId(), n = ctrl->GetNumberOfProcesses();
  vtkParallelSurfaceLICPass* pass = sc.Pass;
  std::ostringstream js;
  js.precision(6);
  js << "{\"ranks\": " << n << ", \"width\": " << width << ", \"height\": " << height
     << ", \"volume\": " << o.FieldN << ", \"bricked\": " << (o.Bricked ? "true" : "false")
     << ", \"frames\": " << o.Frames << ", \"degrees\": " << o.Degrees
     << ", \"warmup\": " << o.Warmup << ", \"steps\": " << pass->GetNumberOfSteps()
     << ", \"step_size\": " << pass->GetStepSize() << ", \"modes\": {";
  std::vector<LastFrame> lastFrames;
  vtkSmartPointer<vtkImageData> wholeField;
  std::istringstream ms(o.Modes);
  std::string mode;
  bool firstMode = true;
  while (std::getline(ms, mode, ','))
  {
    js << (firstMode ? "" : ", ");
    firstMode = false;
    RunMode(ctrl, sc, o, mode, js);
    // seam check of the last frame: the root renders it alone and compares
    if (rank == 0 && o.SeamCheck)
    {
      LastFrame lf;
      lf.Mode = mode;
      lf.Image = ReadRGB(sc.Window, lf.Width, lf.Height);
      sc.Actor->GetOrientation(lf.Orientation);
      lastFrames.push_back(lf);
      // bricked above 256^3: after the last mode (the whole field is generated only then, so it
      // never counts in the timed frames' memory)
      if (!o.Bricked || o.FieldN <= 256)
      {
        js << CompareWithOneRank(sc, lastFrames.back(), o, n, wholeField);
        lastFrames.clear();
      }
    }
  }
  for (const LastFrame& lf : lastFrames)
  {
    js << CompareWithOneRank(sc, lf, o, n, wholeField);
  }
  js << "}}\n";
  return js.str();
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> ctrl;
  ctrl->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(ctrl);
  const int rank = ctrl->GetLocalProcessId();
  const int n = ctrl->GetNumberOfProcesses();
  {
    SceneOptions opt;
    const Options o = ReadOptions(argc, argv, opt);
    Scene sc;
    MakeScene(Arg(argc, argv, "--scene", "teapot"), opt, sc);
    // --zoom Z: the camera closer (Z > 1) or farther, for frames of other covered-pixel counts
    const double zoom = std::stod(Arg(argc, argv, "--zoom", "1"));
    if (zoom != 1.0)
    {
      sc.Renderer->GetActiveCamera()->Zoom(zoom);
      sc.Renderer->ResetCameraClippingRange();
    }
    if (o.Bricked)
    {
      // --bricks-per-rank K: the field in n*K bricks, rank r holding K neighbouring ones
      LoadLocalBricks(sc.Pass, n, rank, o.FieldN,
        std::max(1, std::stoi(Arg(argc, argv, "--bricks-per-rank", "1"))));
    }
    ConfigurePass(sc.Pass, argc, argv);
    const std::string js = RunModes(ctrl, sc, o, opt.Width, opt.Height);
    if (rank == 0)
    {
      if (o.JsonPath.empty())
      {
        std::cout << js;
      }
      else
      {
        std::ofstream(o.JsonPath) << js;
      }
    }
  }
  ctrl->Finalize();
  return 0;
}
