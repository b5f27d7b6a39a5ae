// The vectors of a 3D vector volume at a world position, and the ownership test of a rank's brick,
// shared by the projection's two shaders (psl_projection_fs.glsl and the mapper's replacement
// psl_vectors_fs.glsl; inserted at their "//PSL::VectorVolume" line when PSL_VECTOR_VOLUME is 1).
uniform sampler3D pslVolumeTex;
uniform vec3 pslVolumeOrigin;
uniform vec3 pslVolumeInvSpacing;
uniform vec3 pslVolumeDims;

// The world-space vector at p (trilinear), zero outside the volume or where it is not finite.
vec3 pslVolumeVectorWC(vec3 p)
{
  vec3 ijk = (p - pslVolumeOrigin) * pslVolumeInvSpacing;
  if (all(greaterThanEqual(ijk, vec3(-1e-4))) &&
    all(lessThanEqual(ijk, pslVolumeDims - 1.0 + 1e-4)))
  {
    vec3 v = texture(pslVolumeTex, (ijk + 0.5) / pslVolumeDims).xyz;
    return (any(isnan(v)) || any(isinf(v))) ? vec3(0.0) : v;
  }
  return vec3(0.0);
}

#if PSL_BRICKED
// Bricked vector field: this rank projects only the surface inside its brick, owned half-open
// (lo <= p < hi, and p <= hi on the axes where the brick touches the volume's upper face), so
// every fragment is projected by exactly one rank.
uniform vec3 pslOwnLo;
uniform vec3 pslOwnHi;
uniform vec3 pslOwnLast;
bool pslOwned(vec3 p)
{
  bvec3 aboveLo = greaterThanEqual(p, pslOwnLo);
  bvec3 belowHi = lessThan(p, pslOwnHi);
  bvec3 atHi = lessThanEqual(p, pslOwnHi);
  for (int a = 0; a < 3; ++a)
  {
    if (!aboveLo[a] || !(belowHi[a] || (pslOwnLast[a] > 0.5 && atHi[a])))
    {
      return false;
    }
  }
  return true;
}
#endif
