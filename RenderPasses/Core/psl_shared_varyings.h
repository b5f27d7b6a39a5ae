// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_shared_varyings.h
 * @brief The one draw's projection reads VTK's own interpolated position and normal where VTK's
 *        shader computes them, instead of interpolating copies of its own.
 *
 * The projection's replacement shaders (Shaders/psl_vectors_*.glsl) interpolate the fragment's
 * view-coordinate position (`pslPosVC`) and normal (`pslNormalVC`) themselves, so that they do not
 * depend on the mapper's lighting. In the one draw (colours and vectors together) VTK's lit
 * shader often interpolates the same two values already (`vertexVCVSOutput`, `normalVCVSOutput`).
 * On llvmpipe each interpolated value costs per triangle, so the copies are dropped where VTK's
 * values are the same ones: the fragment shader's declarations of the copies become macros that
 * read VTK's, and the GLSL linker then removes the copies' unused vertex outputs.
 *
 * ShareViewVaryings() works on the final sources (after VTK's and the stage's substitutions) and
 * changes nothing unless it finds, literally:
 * - position: the vertex shader's `vertexVCVSOutput = MCVCMatrix * vertexMC;`, the fragment
 *   shader's declaration of `vertexVCVSOutput`, and its `in vec3 pslPosVC;`;
 * - normal (only when `normals` is true: the caller's normals are the mapper's normal attribute):
 *   `normalVCVSOutput = normalMatrix * normalMC;`, the fragment shader's declaration of
 *   `normalVCVSOutput`, and its `in vec3 pslNormalVC;`;
 * - and no geometry shader (which would rename the vertex outputs).
 * So another VTK version, or a mapper configuration that computes them otherwise, keeps the
 * stage's own copies.
 */
#ifndef psl_shared_varyings_h
#define psl_shared_varyings_h

#include <string>

namespace psl {
/// Which of the two values the fragment shader now reads from VTK's interpolants.
struct SharedVaryings
{
  bool Position = false;
  bool Normal = false;
};

/// Rewrite `fs` to read VTK's position (and, when `normals`, its normal) where the sources allow
/// it (see the file description). `gs`: the geometry shader's source, empty when there is none.
SharedVaryings ShareViewVaryings(
  const std::string& vs, const std::string& gs, std::string& fs, bool normals);

/// Without masking by an array the fragment shader never reads the interpolated mask value:
/// its declaration `in float pslMaskValue;` becomes a constant 0, so that the value is no longer
/// interpolated. False when the declaration is absent.
bool DropMaskValue(std::string& fs);
}

#endif
