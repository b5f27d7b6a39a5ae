// psl_flowfields.cxx: analytic vector fields. See psl_flowfields.h for the formulas.
#include "psl_flowfields.h"

#include <cmath>

namespace psl {
namespace {

constexpr double TwoPi = 6.283185307179586476925286766559;

// Crawfis' tornado at a point of [0,1]^3 (formula in the header).
void Tornado(const double p[3], double time, double v[3])
{
  const double x = p[0];
  const double y = p[1];
  const double z = p[2];
  const double xc = 0.5 + 0.1 * std::sin(0.04 * time + 10.0 * z);
  const double yc = 0.5 + 0.1 * std::cos(0.03 * time + 3.0 * z);
  const double r = 0.1 + 0.4 * z * z + 0.1 * z * std::sin(8.0 * z);
  const double r2 = 0.2 + 0.1 * z;
  const double dx = x - xc;
  const double dy = y - yc;
  const double d = std::sqrt(dx * dx + dy * dy);
  const double offset = std::fabs(r - d);
  const double damping = offset > r2 ? 0.8 - offset : 1.0;
  double z0 = 0.1 * (0.1 - d * z);
  if (z0 < 0.0)
  {
    z0 = 0.0;
  }
  const double e = std::sqrt(d * d + z0 * z0);
  const double small = 1e-11;
  const double k = (r + r2 - e) * damping / (e + small) / (1.0 + z);
  v[0] = k * dy + 0.1 * dx;
  v[1] = -k * dx + 0.1 * dy;
  v[2] = k * z0;
}

} // namespace

const char* FlowFieldName(FlowField f)
{
  switch (f)
  {
    case FlowField::Tornado:
      return "Tornado";
    case FlowField::ABC:
      return "ABC";
    case FlowField::RigidRotation:
      return "RigidRotation";
    case FlowField::Saddle:
      return "Saddle";
    case FlowField::SpiralSink:
      return "SpiralSink";
  }
  return "";
}

bool IsValidFlowField(int f)
{
  return f >= 0 && f < FlowFieldCount;
}

void NaturalDomain(FlowField f, double lo[3], double hi[3])
{
  double a = -1.0;
  double b = 1.0;
  switch (f)
  {
    case FlowField::Tornado:
      a = 0.0;
      b = 1.0;
      break;
    case FlowField::ABC:
      a = 0.0;
      b = TwoPi;
      break;
    case FlowField::RigidRotation:
    case FlowField::Saddle:
    case FlowField::SpiralSink:
      break;
  }
  for (int i = 0; i < 3; ++i)
  {
    lo[i] = a;
    hi[i] = b;
  }
}

void MapFromCanonicalCube(FlowField f, const double c[3], double q[3])
{
  double lo[3], hi[3];
  NaturalDomain(f, lo, hi);
  for (int i = 0; i < 3; ++i)
  {
    q[i] = lo[i] + 0.5 * (c[i] + 1.0) * (hi[i] - lo[i]);
  }
}

void EvaluateFlow(FlowField f, const double p[3], double v[3], const FlowParams& params)
{
  const double* c = params.Center;
  switch (f)
  {
    case FlowField::Tornado:
      Tornado(p, params.Time, v);
      return;
    case FlowField::ABC:
      v[0] = params.A * std::sin(p[2]) + params.C * std::cos(p[1]);
      v[1] = params.B * std::sin(p[0]) + params.A * std::cos(p[2]);
      v[2] = params.C * std::sin(p[1]) + params.B * std::cos(p[0]);
      return;
    case FlowField::RigidRotation:
      v[0] = -params.Omega * (p[1] - c[1]);
      v[1] = params.Omega * (p[0] - c[0]);
      v[2] = 0.0;
      return;
    case FlowField::Saddle:
      v[0] = params.SaddleRate * (p[0] - c[0]);
      v[1] = -params.SaddleRate * (p[1] - c[1]);
      v[2] = 0.0;
      return;
    case FlowField::SpiralSink: {
      const double a = params.SinkRate;
      const double X = p[0] - c[0];
      const double Y = p[1] - c[1];
      const double Z = p[2] - c[2];
      v[0] = -a * X - Y;
      v[1] = X - a * Y;
      v[2] = -a * Z;
      return;
    }
  }
  v[0] = v[1] = v[2] = 0.0;
}

bool ExactFlowMap(FlowField f, const double p0[3], double t, double p[3], const FlowParams& params)
{
  const double* c = params.Center;
  const double X0 = p0[0] - c[0];
  const double Y0 = p0[1] - c[1];
  const double Z0 = p0[2] - c[2];
  switch (f)
  {
    case FlowField::RigidRotation: {
      const double angle = params.Omega * t;
      const double cs = std::cos(angle);
      const double sn = std::sin(angle);
      p[0] = c[0] + cs * X0 - sn * Y0;
      p[1] = c[1] + sn * X0 + cs * Y0;
      p[2] = p0[2];
      return true;
    }
    case FlowField::Saddle: {
      const double k = params.SaddleRate;
      p[0] = c[0] + X0 * std::exp(k * t);
      p[1] = c[1] + Y0 * std::exp(-k * t);
      p[2] = p0[2];
      return true;
    }
    case FlowField::SpiralSink: {
      const double decay = std::exp(-params.SinkRate * t);
      const double cs = std::cos(t);
      const double sn = std::sin(t);
      p[0] = c[0] + decay * (X0 * cs - Y0 * sn);
      p[1] = c[1] + decay * (X0 * sn + Y0 * cs);
      p[2] = c[2] + decay * Z0;
      return true;
    }
    case FlowField::Tornado:
    case FlowField::ABC:
      break;
  }
  return false;
}

} // namespace psl
