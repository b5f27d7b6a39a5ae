// The in situ mini-simulation: a temperature advected by a time-periodic flow (a pair of
// convection rolls whose dividing line oscillates, the "double gyre", in the x-z plane, with a
// weak cross-flow along y) and diffused, on a 3D structured grid split over the MPI ranks in slabs
// along z, with explicit finite differences (first-order upwind advection, central diffusion,
// forward Euler) and a real halo exchange of the temperature between neighbouring ranks
// (MPI_Sendrecv of one plane each way). Hot bottom (T = 1), cold top (T = 0), no flux through
// the sides. Each output step (--substeps solver steps) goes to Catalyst (psl_insitu_adaptor).
//
//   mpirun -np N psl_insitu_sim --script S.py --output DIR [--steps 10] [--grid 96 8 48]
//        [--substeps 4] [--no-vectors-step K] [--empty-step K] [--empty-ranks 1,3]
//
// --no-vectors-step K: step K's piece has no "velocity" on any rank (bad input for the script);
// --empty-step K: step K's piece is empty on the ranks of --empty-ranks (default 1).
// --disable-xdisplay-test: ParaView's option of that name (psl_insitu_adaptor.h says why).
// Rank 0 writes DIR/timings.csv: per step the solver's and Catalyst's time (MPI_Wtime, the
// maximum over the ranks), and prints a summary. The exit code is 0 unless MPI itself fails.
#include "psl_insitu_adaptor.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace {
struct Options
{
  int Steps = 10;
  int Grid[3] = { 96, 8, 48 };
  int Substeps = 4;
  std::string Output = "insitu_out";
  std::string Script;
  int NoVectorsStep = -1;
  int EmptyStep = -1;
  std::set<int> EmptyRanks = { 1 };
  bool SkipXDisplayTest = false;
};

bool ParseOptions(int argc, char** argv, Options& o)
{
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    const bool more = a + 1 < argc;
    if (arg == "--steps" && more)
      o.Steps = std::atoi(argv[++a]);
    else if (arg == "--grid" && a + 3 < argc)
      for (int d = 0; d < 3; ++d)
        o.Grid[d] = std::atoi(argv[++a]);
    else if (arg == "--substeps" && more)
      o.Substeps = std::atoi(argv[++a]);
    else if (arg == "--output" && more)
      o.Output = argv[++a];
    else if (arg == "--script" && more)
      o.Script = argv[++a];
    else if (arg == "--no-vectors-step" && more)
      o.NoVectorsStep = std::atoi(argv[++a]);
    else if (arg == "--disable-xdisplay-test")
      o.SkipXDisplayTest = true;
    else if (arg == "--empty-step" && more)
      o.EmptyStep = std::atoi(argv[++a]);
    else if (arg == "--empty-ranks" && more)
    {
      o.EmptyRanks.clear();
      for (char* t = std::strtok(argv[++a], ","); t; t = std::strtok(nullptr, ","))
        o.EmptyRanks.insert(std::atoi(t));
    }
    else
      return false;
  }
  return o.Steps >= 0 && o.Substeps >= 1 && o.Grid[0] >= 2 && o.Grid[1] >= 2 && o.Grid[2] >= 3;
}

// The flow: a double gyre in x-z (x in [0, 2], z in [0, 1]) with a period of 4 time units and a
// cross-flow along y that does not depend on y (divergence-free).
void Velocity(double x, double z, double t, double* v)
{
  const double pi = 3.14159265358979323846;
  const double a = 0.12, eps = 0.25, omega = 2.0 * pi / 4.0;
  const double s = eps * std::sin(omega * t);
  const double f = s * x * x + (1.0 - 2.0 * s) * x;
  const double df = 2.0 * s * x + 1.0 - 2.0 * s;
  v[0] = -pi * a * std::sin(pi * f) * std::cos(pi * z);
  v[1] = 0.1 * a * std::cos(pi * x) * std::sin(pi * z);
  v[2] = pi * a * std::cos(pi * f) * std::sin(pi * z) * df;
}

// One rank's slab: its owned planes K0..K1 of the global grid, stored with a halo plane below
// and above (local planes 0 and Nz + 1).
class Slab
{
public:
  Slab(const int grid[3], MPI_Comm comm);
  void Step(double dt); // one solver step: the update, the halo exchange, the new velocity
  void ComputeVelocity(double t); // the velocity at every stored point at time t
  PslInSituPiece Piece(bool vectors, bool empty);
  double Time = 0.0;
  double Dt = 0.0;

private:
  void ExchangeHalos();
  size_t Index(int i, int j, int kl) const
  {
    return (size_t(kl) * this->N[1] + j) * this->N[0] + i;
  }
  MPI_Comm Comm;
  int Rank = 0, Size = 1;
  int N[3];   // global points
  int K0, K1; // owned global planes
  int Nz;     // owned plane count
  double H[3];
  double Kappa = 0.002;
  std::vector<double> T, Next, V;
};

Slab::Slab(const int grid[3], MPI_Comm comm)
  : Comm(comm)
{
  MPI_Comm_rank(comm, &this->Rank);
  MPI_Comm_size(comm, &this->Size);
  std::copy(grid, grid + 3, this->N);
  const double length[3] = { 2.0, 0.25, 1.0 };
  for (int d = 0; d < 3; ++d)
    this->H[d] = length[d] / (this->N[d] - 1);
  const int base = this->N[2] / this->Size, extra = this->N[2] % this->Size;
  this->K0 = this->Rank * base + std::min(this->Rank, extra);
  this->Nz = base + (this->Rank < extra ? 1 : 0);
  this->K1 = this->K0 + this->Nz - 1;
  const size_t plane = size_t(this->N[0]) * this->N[1];
  this->T.assign(plane * (this->Nz + 2), 0.0);
  this->V.assign(3 * plane * (this->Nz + 2), 0.0);
  // a linear profile from the hot bottom to the cold top, with a bump that breaks the symmetry
  for (int kl = 1; kl <= this->Nz; ++kl)
    for (int j = 0; j < this->N[1]; ++j)
      for (int i = 0; i < this->N[0]; ++i)
      {
        const double x = i * this->H[0], z = (this->K0 + kl - 1) * this->H[2];
        const double bump = 0.3 * std::exp(-40.0 * ((x - 0.6) * (x - 0.6) + (z - 0.5) * (z - 0.5)));
        this->T[this->Index(i, j, kl)] = std::min(1.0, 1.0 - z + bump);
      }
  // a stable step for the global grid (the same on any number of ranks)
  const double umax = 3.14159265358979323846 * 0.12 * 1.5;
  const double hmin = std::min(this->H[0], std::min(this->H[1], this->H[2]));
  this->Dt = std::min(0.4 * hmin / umax, 0.15 * hmin * hmin / this->Kappa);
  this->Next = this->T;
  this->ExchangeHalos();
  this->ComputeVelocity(0.0);
}

void Slab::ExchangeHalos()
{
  const int plane = this->N[0] * this->N[1];
  const int up = this->Rank + 1 < this->Size ? this->Rank + 1 : MPI_PROC_NULL;
  const int down = this->Rank > 0 ? this->Rank - 1 : MPI_PROC_NULL;
  // my top owned plane up, my lower halo from below; my bottom owned plane down, the upper halo
  // from above
  MPI_Sendrecv(&this->T[this->Index(0, 0, this->Nz)], plane, MPI_DOUBLE, up, 1,
    &this->T[this->Index(0, 0, 0)], plane, MPI_DOUBLE, down, 1, this->Comm, MPI_STATUS_IGNORE);
  MPI_Sendrecv(&this->T[this->Index(0, 0, 1)], plane, MPI_DOUBLE, down, 2,
    &this->T[this->Index(0, 0, this->Nz + 1)], plane, MPI_DOUBLE, up, 2, this->Comm,
    MPI_STATUS_IGNORE);
}

void Slab::ComputeVelocity(double t)
{
  for (int kl = 0; kl <= this->Nz + 1; ++kl)
    for (int j = 0; j < this->N[1]; ++j)
      for (int i = 0; i < this->N[0]; ++i)
        Velocity(
          i * this->H[0], (this->K0 + kl - 1) * this->H[2], t, &this->V[3 * this->Index(i, j, kl)]);
}

void Slab::Step(double dt)
{
  const int nx = this->N[0], ny = this->N[1];
  const double* h = this->H;
  for (int kl = 1; kl <= this->Nz; ++kl)
  {
    const int k = this->K0 + kl - 1;
    if (k == 0 || k == this->N[2] - 1)
      continue; // the hot bottom and the cold top keep their temperature
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        const size_t c = this->Index(i, j, kl);
        const double t0 = this->T[c];
        // neighbours; the sides reflect (no flux), z comes from the halo where needed
        const double nb[6] = { this->T[this->Index(i > 0 ? i - 1 : 1, j, kl)],
          this->T[this->Index(i < nx - 1 ? i + 1 : nx - 2, j, kl)],
          this->T[this->Index(i, j > 0 ? j - 1 : 1, kl)],
          this->T[this->Index(i, j < ny - 1 ? j + 1 : ny - 2, kl)],
          this->T[this->Index(i, j, kl - 1)], this->T[this->Index(i, j, kl + 1)] };
        double rate = 0.0;
        for (int d = 0; d < 3; ++d)
        {
          const double u = this->V[3 * c + d];
          const double grad = u > 0 ? (t0 - nb[2 * d]) / h[d] : (nb[2 * d + 1] - t0) / h[d];
          rate += -u * grad + this->Kappa * (nb[2 * d] + nb[2 * d + 1] - 2.0 * t0) / (h[d] * h[d]);
        }
        this->Next[c] = t0 + dt * rate;
      }
  }
  // (both arrays hold the fixed planes; the halos come from the neighbours)
  std::swap(this->T, this->Next);
  this->Time += dt;
  this->ExchangeHalos();
  this->ComputeVelocity(this->Time);
}

PslInSituPiece Slab::Piece(bool vectors, bool empty)
{
  PslInSituPiece p;
  const int whole[6] = { 0, this->N[0] - 1, 0, this->N[1] - 1, 0, this->N[2] - 1 };
  std::copy(whole, whole + 6, p.WholeExtent);
  // the owned planes and the upper neighbour's first plane (the halo), so that the pieces share
  // a plane of points and no cell is missing between them
  const int top = std::min(this->K1 + 1, this->N[2] - 1);
  const int extent[6] = { 0, this->N[0] - 1, 0, this->N[1] - 1, this->K0,
    empty ? this->K0 - 1 : top };
  std::copy(extent, extent + 6, p.Extent);
  for (int d = 0; d < 3; ++d)
  {
    p.Origin[d] = 0.0;
    p.Spacing[d] = this->H[d];
  }
  p.Temperature = empty ? nullptr : &this->T[this->Index(0, 0, 1)];
  p.Velocity = empty || !vectors ? nullptr : &this->V[3 * this->Index(0, 0, 1)];
  return p;
}

void WriteTimings(
  const Options& o, const std::vector<double>& solve, const std::vector<double>& catalyst)
{
  const std::string path = o.Output + "/timings.csv";
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
  {
    std::fprintf(stderr, "psl_insitu: cannot write %s\n", path.c_str());
    return;
  }
  std::fprintf(f, "step,solve_s,catalyst_s\n");
  double s = 0, c = 0;
  for (size_t k = 0; k < solve.size(); ++k)
  {
    std::fprintf(f, "%zu,%.6f,%.6f\n", k, solve[k], catalyst[k]);
    s += solve[k];
    c += catalyst[k];
  }
  std::fclose(f);
  const double n = solve.empty() ? 1.0 : double(solve.size());
  std::printf("psl_insitu: %zu steps, mean solver step %.4f s, mean Catalyst step %.4f s (max over "
              "ranks), timings in %s\n",
    solve.size(), s / n, c / n, path.c_str());
}
} // namespace

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  Options o;
  if (!ParseOptions(argc, argv, o) || o.Grid[2] < size)
  {
    if (rank == 0)
      std::fprintf(stderr,
        "usage: psl_insitu_sim --script S.py --output DIR [--steps N] [--grid NX "
        "NY NZ (NZ >= ranks)] [--substeps S] [--no-vectors-step K] [--empty-step "
        "K] [--empty-ranks R,R] [--disable-xdisplay-test]\n");
    MPI_Finalize();
    return 2;
  }
  if (rank == 0)
    mkdir(o.Output.c_str(), 0755);
  MPI_Barrier(MPI_COMM_WORLD);
  Slab slab(o.Grid, MPI_COMM_WORLD);
  PslInSituAdaptor adaptor;
  // the script's output folder (catalyst_sim_lic.py reads it)
  setenv("PSL_INSITU_OUTPUT", o.Output.c_str(), 1);
  if (!o.Script.empty())
    adaptor.Initialize(MPI_COMM_WORLD, o.Script, o.SkipXDisplayTest);
  std::vector<double> solve, catalyst;
  for (int step = 0; step < o.Steps; ++step)
  {
    double t0 = MPI_Wtime();
    for (int s = 0; s < o.Substeps; ++s)
      slab.Step(slab.Dt);
    double t1 = MPI_Wtime();
    const bool empty = step == o.EmptyStep && o.EmptyRanks.count(rank);
    if (!adaptor.CoProcess(slab.Piece(step != o.NoVectorsStep, empty), slab.Time, step))
      std::fprintf(
        stderr, "psl_insitu: rank %d: Catalyst failed at step %d; continuing\n", rank, step);
    double t2 = MPI_Wtime();
    double mine[2] = { t1 - t0, t2 - t1 }, most[2];
    MPI_Reduce(mine, most, 2, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    solve.push_back(most[0]);
    catalyst.push_back(most[1]);
  }
  adaptor.Finalize();
  if (rank == 0)
    WriteTimings(o, solve, catalyst);
  MPI_Finalize();
  return 0;
}
