// psl_flowfields.h: analytic 3D vector fields for testing and demonstrating surface LIC.
//
// Pure C++17, no VTK. Part of the ParallelSurfaceLIC::Filters module (private header).
//
// Every field is evaluated in its own "natural" coordinates (see NaturalDomain()):
//
//   Tornado        domain [0,1]^3. Roger Crawfis' procedural tornado (the widely published
//                  gen_tornado(xs, ys, zs, time, tornado) generator), evaluated at a continuous
//                  point instead of a grid node. For each height z the funnel's centre circles
//                  around (0.5, 0.5):
//                    xc = 0.5 + 0.1 sin(0.04 t + 10 z),   yc = 0.5 + 0.1 cos(0.03 t + 3 z),
//                    r  = 0.1 + 0.4 z^2 + 0.1 z sin(8 z), r2 = 0.2 + 0.1 z,
//                  with d = |(x - xc, y - yc)|:
//                    s  = (|r - d| > r2) ? 0.8 - |r - d| : 1,
//                    z0 = max(0, 0.1 (0.1 - d z)),   e = sqrt(d^2 + z0^2),
//                    k  = (r + r2 - e) s / (e + 1e-11) / (1 + z),
//                    v  = ( k (y - yc) + 0.1 (x - xc),  -k (x - xc) + 0.1 (y - yc),  k z0 ).
//                  t = FlowParams::Time (the generator's integer frame number, here continuous);
//                  the field is a frozen snapshot at that time, not an unsteady flow. The
//                  magnitude jumps where |r - d| crosses r2 (a known property of the original).
//                  No closed-form flow map.
//   ABC            domain [0,2 pi]^3 (periodic). Arnold-Beltrami-Childress flow
//                    v = ( A sin z + C cos y,  B sin x + A cos z,  C sin y + B cos x ),
//                  defaults A = sqrt(3), B = sqrt(2), C = 1 (chaotic). No closed-form flow map.
//   RigidRotation  domain [-1,1]^3. Rotation about the axis through Center parallel to z with
//                  angular velocity Omega:  v = Omega ( -(y - cy),  x - cx,  0 ).
//                  Flow map: rotation of p0 about that axis by the angle Omega t.
//   Saddle         domain [-1,1]^3. Linear saddle with rate SaddleRate (k) about Center:
//                    v = k ( x - cx,  -(y - cy),  0 ).
//                  Flow map: x = cx + (x0 - cx) e^{k t}, y = cy + (y0 - cy) e^{-k t}, z = z0.
//   SpiralSink     domain [-1,1]^3. Stable spiral about Center with decay a = SinkRate:
//                    v = ( -a X - Y,  X - a Y,  -a Z ),  (X, Y, Z) = p - Center.
//                  Flow map: X = e^{-a t} (X0 cos t - Y0 sin t),
//                            Y = e^{-a t} (X0 sin t + Y0 cos t),
//                            Z = e^{-a t} Z0.
//
// The fields are defined everywhere (the domains are where they are meant to be sampled); the
// evaluation is finite for every finite input point.
#ifndef psl_flowfields_h
#define psl_flowfields_h

namespace psl {

enum class FlowField : int
{
  Tornado = 0,
  ABC = 1,
  RigidRotation = 2,
  Saddle = 3,
  SpiralSink = 4
};

/// Number of FlowField values (they are 0 .. FlowFieldCount - 1).
constexpr int FlowFieldCount = 5;

/// Parameters of the analytic fields; the defaults are the classic ones.
struct FlowParams
{
  /// Tornado: the generator's time (frame) argument. The other fields are steady and ignore it.
  double Time = 0.0;
  /// ABC coefficients.
  double A = 1.7320508075688772; // sqrt(3)
  double B = 1.4142135623730951; // sqrt(2)
  double C = 1.0;
  /// Centre of the rigid rotation, saddle and spiral sink (in their natural coordinates).
  double Center[3] = { 0.0, 0.0, 0.0 };
  /// RigidRotation: angular velocity (radians per unit time, counter-clockwise about +z).
  double Omega = 1.0;
  /// Saddle: the expansion rate along x (and contraction rate along y).
  double SaddleRate = 1.0;
  /// SpiralSink: the decay rate a (> 0 for a sink).
  double SinkRate = 0.2;
};

/// A field's name ("Tornado", "ABC", "RigidRotation", "Saddle", "SpiralSink"); "" if invalid.
const char* FlowFieldName(FlowField f);

/// True for the valid enumerators.
bool IsValidFlowField(int f);

/// The natural sampling domain of a field: lo[i] <= p[i] <= hi[i].
void NaturalDomain(FlowField f, double lo[3], double hi[3]);

/**
 * Map a point of the canonical cube [-1,1]^3 affinely onto the field's natural domain:
 * q = lo + (c + 1) / 2 (hi - lo). Points outside the cube map outside the domain. The map is an
 * isotropic scaling plus a translation for every field (all domains are cubes), so the integral
 * curves of v(q(c)) are the images of the field's integral curves, traversed at a constant
 * multiple of the speed.
 */
void MapFromCanonicalCube(FlowField f, const double c[3], double q[3]);

/// Evaluate field f at point p (natural coordinates) into v.
void EvaluateFlow(FlowField f, const double p[3], double v[3], const FlowParams& params = {});

/**
 * The exact flow map: the position at time t of the particle that is at p0 at time 0, following
 * the (steady) field f. Returns false, leaving p untouched, for fields without a closed form
 * (Tornado, ABC). t may be negative.
 */
bool ExactFlowMap(
  FlowField f, const double p0[3], double t, double p[3], const FlowParams& params = {});

} // namespace psl

#endif // psl_flowfields_h
