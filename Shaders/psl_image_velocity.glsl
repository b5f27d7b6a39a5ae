// The image-space velocity of a surface vector, shared by the projection's two shaders
// (psl_projection_fs.glsl and the mapper's replacement psl_vectors_fs.glsl; inserted at their
// "//PSL::ImageVelocity" line). v: the vector, n: the unit surface normal, p: the point, all in
// view coordinates; vcdc: view to clip; viewport: pixels. Returns the derivative of the window
// coordinates along the tangential part of v, of unit length when normalised, otherwise clamped
// to maxMagnitude pixels per unit time; zero where it is not finite.
vec2 pslImageVelocity(
  vec3 v, vec3 n, vec3 p, mat4 vcdc, vec2 viewport, bool normalize, float maxMagnitude)
{
  // The tangential part is computed on the vector scaled to components in [-1, 1] (u = v / vm),
  // so that no product over- or underflows whatever the magnitude (1e-30 .. 1e30); the
  // image-space velocity is linear in it, so the magnitude vm is applied at the end.
  float vm = max(max(abs(v.x), abs(v.y)), abs(v.z));
  vec3 ut = vec3(0.0);
  if (vm > 0.0)
  {
    vec3 u = v / vm;
    ut = u - dot(u, n) * n;
    // A vector along the normal leaves rounding noise as its tangential part, which normalisation
    // would turn into streaks: a tangential part below 1e-4 of the vector is zero.
    if (dot(ut, ut) <= 1e-8 * dot(u, u))
    {
      ut = vec3(0.0);
    }
  }
  // d/dt of the window coordinates of p + t ut
  vec4 c = vcdc * vec4(p, 1.0);
  vec4 dc = vcdc * vec4(ut, 0.0);
  vec2 d = (dc.xy * c.w - c.xy * dc.w) / (c.w * c.w);
  d *= 0.5 * viewport;
  if (any(isnan(d)) || any(isinf(d)))
  {
    return vec2(0.0);
  }
  if (normalize)
  {
    float dm = max(abs(d.x), abs(d.y));
    if (dm > 0.0)
    {
      d /= dm;
      d /= length(d);
    }
    return d;
  }
  float dl = length(d);
  if (dl > 0.0)
  {
    d *= min(vm, maxMagnitude / dl);
  }
  return d;
}
