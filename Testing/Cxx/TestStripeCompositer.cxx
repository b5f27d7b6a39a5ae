// SPDX-License-Identifier: BSD-3-Clause
// vtkPSLStripeCompositer on its own (no GL): with vtkDummyController (--dummy, one process) and
// with MPI on N ranks (mpirun -np N TestStripeCompositer). Every rank builds synthetic data whose
// composited result is known, and every check is an exact comparison:
//  - CompositeBuffer() (the vtkCompositer interface): each rank's full-size RGBA + depth buffers,
//    with covered pixels only in some rows; on the root, every stripe's covered pixels are the
//    owning rank's, the root's own background pixels are kept.
//  - GatherStripes() with reports: the root reads every rank's report back (rank, rows, stage
//    times, warnings, errors), byte for byte.
//  - PlanStripes() (static): the boundaries tile the image, own rows and projected rows agree
//    with psl_stripes.h, the zone is the buffer zone of the steps.
//  - ExchangeField(): every rank projects a field over the whole image whose depth depends on the
//    rank and the pixel; each rank's composited projected rows hold, at every pixel, the payload
//    of the rank with the smallest depth.
//  - AllReduceHistogram() sums over the ranks; JoinReductions() makes the missing calls.
//  - BroadcastStatus(): a 5,000-byte status, warnings and failed rows reach every rank whole.
// The exit code is the same on every rank.
#include "vtkDummyController.h"
#include "vtkFloatArray.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPSLStripeCompositer.h"
#include "vtkUnsignedCharArray.h"

#include "psl_field.h"
#include "psl_lic_reference.h"
#include "psl_rank_report.h"
#include "psl_stage_plan.h"
#include "psl_stripes.h"

#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

namespace {
vtkMultiProcessController* Ctrl = nullptr;
int Rank = 0, Ranks = 1, Failures = 0;
const int W = 37, H = 64;

// true on every rank if `ok` holds on every rank; the root prints the verdict
bool Verdict(bool ok, const std::string& what)
{
  int mine = ok ? 1 : 0, all = mine;
  if (Ranks > 1)
  {
    Ctrl->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  }
  if (Rank == 0)
  {
    std::cout << (all ? "PASS " : "FAIL ") << what << std::endl;
  }
  Failures += all ? 0 : 1;
  return all != 0;
}

// rank r covers pixel (x, y) when (x + 3 y + r) % 4 != 0, with colour (r, x, y, 255)
bool Covers(int r, int x, int y)
{
  return (x + 3 * y + r) % 4 != 0;
}

void TestCompositeBuffer(vtkPSLStripeCompositer* c)
{
  const std::vector<int> b = psl::StaticBoundaries(H, Ranks, 1);
  c->SetStripeBoundaries(b.data(), static_cast<int>(b.size()));
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(W * H);
  vtkNew<vtkFloatArray> depth;
  depth->SetNumberOfTuples(W * H);
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const int i = y * W + x;
      const bool cov = Covers(Rank, x, y);
      const unsigned char v[4] = { static_cast<unsigned char>(Rank), static_cast<unsigned char>(x),
        static_cast<unsigned char>(y), 255 };
      rgba->SetTypedTuple(i, v);
      depth->SetValue(i, cov ? 0.25f + 0.001f * Rank : 1.0f);
    }
  }
  c->CompositeBuffer(rgba, depth, nullptr, nullptr);
  bool ok = true;
  if (Rank == 0)
  {
    for (int y = 0; y < H && ok; ++y)
    {
      int owner = 0;
      while (y >= b[owner + 1])
      {
        ++owner;
      }
      for (int x = 0; x < W && ok; ++x)
      {
        const int i = y * W + x;
        unsigned char v[4];
        rgba->GetTypedTuple(i, v);
        // a stripe's covered pixels are its owner's; its uncovered ones keep the root's
        const int expect = Covers(owner, x, y) ? owner : 0;
        const float d =
          Covers(owner, x, y) ? 0.25f + 0.001f * owner : (Covers(0, x, y) ? 0.25f : 1.0f);
        ok = v[0] == expect && v[1] == x && v[2] == y && depth->GetValue(i) == d;
      }
    }
  }
  Verdict(ok, "CompositeBuffer: every stripe's covered pixels are its owner's");
}

void TestReports(vtkPSLStripeCompositer* c)
{
  psl::RankReport rep;
  rep.Rank = Rank;
  rep.OwnBegin = 3 * Rank;
  rep.OwnEnd = 3 * Rank + 2;
  rep.CpuTimes["lic"] = 0.5 + Rank;
  rep.Warnings = { "warning of rank " + std::to_string(Rank), std::string(3000, 'w') };
  rep.Error = Rank == Ranks - 1 ? "failure of the last rank" : "";
  rep.Profile = { Rank, Rank + 1 };
  std::vector<unsigned char> rgba(4 * W * 2, 7);
  std::vector<float> depth(W * 2, 0.5f);
  const bool gathered =
    c->GatherStripes(W, H, rep.OwnBegin, rep.OwnEnd, rgba.data(), depth.data(), rep);
  bool ok = gathered;
  for (int r = 0; Rank == 0 && r < Ranks && ok; ++r)
  {
    const psl::RankReport& got = c->GetReport(r);
    ok = got.Rank == r && got.OwnBegin == 3 * r && got.OwnEnd == 3 * r + 2 &&
         got.CpuTimes.at("lic") == 0.5 + r && got.Warnings.size() == 2 &&
         got.Warnings[0] == "warning of rank " + std::to_string(r) &&
         got.Warnings[1] == std::string(3000, 'w') &&
         got.Error == (r == Ranks - 1 ? "failure of the last rank" : "") &&
         got.Profile == std::vector<int>({ r, r + 1 }) &&
         (r == 0 || got.CpuTimes.count("encode") == 1);
  }
  Verdict(ok, "GatherStripes: every rank's report reaches the root whole");
}

void TestPlanAndExchange(vtkPSLStripeCompositer* c)
{
  vtkPSLStripeCompositer::StripeRequest req;
  req.Balancing = vtkPSLStripeCompositer::STATIC;
  req.Width = W;
  req.Height = H;
  req.ZoneRows = psl::BufferZoneRows(6, 0.5, 1.0, 1.0);
  psl::StagePlan plan;
  std::string error;
  c->PlanStripes(req, nullptr, error, plan);
  const std::vector<int>& b = c->GetBoundaries();
  const int zone = psl::AlignUp(req.ZoneRows, 2);
  const psl::RowRange own = psl::StripeRows(b, Rank), proj = psl::ProjectedRows(b, Rank, zone);
  Verdict(static_cast<int>(b.size()) == Ranks + 1 && b.front() == 0 && b.back() == H &&
            c->GetZone() == zone && c->GetOwnRows().Begin == own.Begin &&
            c->GetOwnRows().End == own.End && c->GetProjectedRows().Begin == proj.Begin &&
            c->GetProjectedRows().End == proj.End && plan.Find("balance") &&
            plan.Find("balance")->Text == "static (equal heights)" && plan.Find("stripe"),
    "PlanStripes: static boundaries, own and projected rows, buffer zone, the plan's entries");

  // every rank's field over the whole image; depth (r + 1 + ((x + y + 2 r) % 5)) / 16: the owner
  // of a pixel is the rank with the smallest depth, the lowest rank on a tie
  auto depthOf = [](int r, int x, int y) {
    return (x * y + r) % 7 == 0 ? 1.0f : (1 + r + ((x + y + 2 * r) % 5)) / 16.0f;
  };
  psl::ProjectedField field;
  field.Resize(static_cast<std::size_t>(W) * H);
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      field.Depth[i] = depthOf(Rank, x, y);
      field.Vectors[2 * i] = static_cast<float>(Rank);
      field.Vectors[2 * i + 1] = static_cast<float>(x + 1000 * y);
      const unsigned char col[4] = { static_cast<unsigned char>(Rank), 1, 2, 3 };
      std::memcpy(&field.Colors[4 * i], col, 4);
    }
  }
  error.clear();
  c->ExchangeField(field, psl::RowRange{ 0, H }, true, W, error);
  bool ok = error.empty() && field.Depth.size() == static_cast<std::size_t>(W) * proj.Size();
  for (int y = proj.Begin; y < proj.End && ok; ++y)
  {
    for (int x = 0; x < W && ok; ++x)
    {
      int best = -1;
      float d = 1.0f;
      for (int r = 0; r < Ranks; ++r)
      {
        if (depthOf(r, x, y) < d)
        {
          d = depthOf(r, x, y);
          best = r;
        }
      }
      const std::size_t i = static_cast<std::size_t>(y - proj.Begin) * W + x;
      ok = field.Depth[i] == d &&
           (best < 0 || (field.Vectors[2 * i] == best && field.Vectors[2 * i + 1] == x + 1000 * y &&
                          field.Colors[4 * i] == best));
    }
  }
  Verdict(ok, "ExchangeField: the nearest rank's payload at every pixel of the projected rows");
}

void TestReductionsAndStatus(vtkPSLStripeCompositer* c)
{
  std::vector<unsigned long long> h = { 1, static_cast<unsigned long long>(Rank), 5 };
  c->AllReduceHistogram(h.data(), 3);
  const unsigned long long n = Ranks;
  const unsigned long long sum = n * (n - 1) / 2;
  bool ok = h[0] == n && h[1] == sum && h[2] == 5 * n;
  // the last rank "fails" before its second reduction: JoinReductions makes it up
  if (Rank != Ranks - 1)
  {
    h = { 2, 2, 2 };
    c->AllReduceHistogram(h.data(), 3);
    ok = ok && h[0] == 2 * (n - 1);
  }
  c->JoinReductions(2, 3);
  Verdict(ok, "AllReduceHistogram sums over the ranks; JoinReductions joins the missing call");

  std::string status, warnings;
  std::vector<int> rows;
  if (Rank == 0)
  {
    status = std::string(5000, 's') + "end";
    warnings = "rank 1: a warning\n";
    rows = { 0, 8, 16, 24 };
  }
  c->BroadcastStatus(status, warnings, rows);
  Verdict(status == std::string(5000, 's') + "end" && warnings == "rank 1: a warning\n" &&
            rows == std::vector<int>({ 0, 8, 16, 24 }),
    "BroadcastStatus: a 5,000-byte status, the warnings and the failed rows, whole");
}
}

int main(int argc, char* argv[])
{
  const bool dummy = argc > 1 && std::string(argv[1]) == "--dummy";
  vtkNew<vtkDummyController> dummyCtrl;
  vtkNew<vtkMPIController> mpi;
  if (dummy)
  {
    dummyCtrl->Initialize(&argc, &argv);
    Ctrl = dummyCtrl;
  }
  else
  {
    mpi->Initialize(&argc, &argv);
    Ctrl = mpi;
  }
  vtkMultiProcessController::SetGlobalController(Ctrl);
  Rank = Ctrl->GetLocalProcessId();
  Ranks = Ctrl->GetNumberOfProcesses();
  vtkNew<vtkPSLStripeCompositer> c;
  c->SetController(Ctrl);
  TestCompositeBuffer(c);
  c->SetCompressStripes(false);
  TestCompositeBuffer(c);
  c->SetCompressStripes(true);
  TestReports(c);
  TestPlanAndExchange(c);
  TestReductionsAndStatus(c);
  if (Rank == 0)
  {
    std::cout << (Failures ? "FAILED" : "PASSED") << " (" << Ranks << " rank(s)"
              << (dummy ? ", vtkDummyController" : "") << ")" << std::endl;
  }
  Ctrl->Finalize();
  return Failures ? 1 : 0;
}
