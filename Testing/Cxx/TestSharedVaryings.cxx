// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of psl::ShareViewVaryings: the one draw reads VTK's interpolated position and normal
// only where VTK's final shader sources compute them as expected.
#include <catch2/catch.hpp>

#include "psl_shared_varyings.h"

#include <string>

using namespace psl;

namespace {
// A lit vertex shader and fragment shader as VTK writes them, with the projection's declarations.
const std::string LitVS = "out vec4 vertexVCVSOutput;\nout vec3 normalVCVSOutput;\n"
                          "void main() {\n  normalVCVSOutput = normalMatrix * normalMC;\n"
                          "  vertexVCVSOutput = MCVCMatrix * vertexMC;\n}\n";
const std::string LitFS = "varying vec4 vertexVCVSOutput;\nvarying vec3 normalVCVSOutput;\n"
                          "in vec3 pslNormalVC;\nin vec3 pslPosVC;\nvoid main() {}\n";

bool Has(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}
}

TEST_CASE("shared varyings: a lit shader with point normals shares both", "[varyings]")
{
  std::string fs = LitFS;
  const SharedVaryings s = ShareViewVaryings(LitVS, "", fs, true);
  CHECK(s.Position);
  CHECK(s.Normal);
  CHECK_FALSE(Has(fs, "in vec3 pslPosVC;"));
  CHECK_FALSE(Has(fs, "in vec3 pslNormalVC;"));
  CHECK(Has(fs, "#define pslPosVC (vertexVCVSOutput.xyz / vertexVCVSOutput.w)"));
  CHECK(Has(fs, "#define pslNormalVC normalVCVSOutput"));
}

TEST_CASE("shared varyings: the normal only where the caller's normals are VTK's", "[varyings]")
{
  std::string fs = LitFS;
  const SharedVaryings s = ShareViewVaryings(LitVS, "", fs, false);
  CHECK(s.Position);
  CHECK_FALSE(s.Normal);
  CHECK(Has(fs, "in vec3 pslNormalVC;"));
}

TEST_CASE("shared varyings: nothing without VTK's computations", "[varyings]")
{
  // an unlit shader: no view position or normal interpolated by VTK
  const std::string unlitVS = "void main() {\n  gl_Position = MCDCMatrix * vertexMC;\n}\n";
  std::string fs = "in vec3 pslNormalVC;\nin vec3 pslPosVC;\nvoid main() {}\n";
  const std::string before = fs;
  SharedVaryings s = ShareViewVaryings(unlitVS, "", fs, true);
  CHECK_FALSE(s.Position);
  CHECK_FALSE(s.Normal);
  CHECK(fs == before);
  // the vertex shader computes them, the fragment shader does not declare them (normals made
  // from derivatives, say)
  fs = before;
  s = ShareViewVaryings(LitVS, "", fs, true);
  CHECK_FALSE(s.Position);
  CHECK_FALSE(s.Normal);
  CHECK(fs == before);
  // computed another way (a shift of the positions, say)
  std::string otherVS = LitVS;
  otherVS.replace(otherVS.find("MCVCMatrix * vertexMC"), 21, "MCVCMatrix * (vertexMC + shift)");
  fs = LitFS;
  s = ShareViewVaryings(otherVS, "", fs, true);
  CHECK_FALSE(s.Position);
  CHECK(s.Normal);
  CHECK(Has(fs, "in vec3 pslPosVC;"));
}

TEST_CASE("shared varyings: a geometry shader keeps the copies", "[varyings]")
{
  std::string fs = LitFS;
  const SharedVaryings s = ShareViewVaryings(LitVS, "void main() {}\n", fs, true);
  CHECK_FALSE(s.Position);
  CHECK_FALSE(s.Normal);
  CHECK(fs == LitFS);
}

TEST_CASE("shared varyings: the stage's declarations missing", "[varyings]")
{
  std::string fs = "varying vec4 vertexVCVSOutput;\nvarying vec3 normalVCVSOutput;\n";
  const SharedVaryings s = ShareViewVaryings(LitVS, "", fs, true);
  CHECK_FALSE(s.Position);
  CHECK_FALSE(s.Normal);
}

TEST_CASE("mask value: a constant without masking by an array", "[varyings]")
{
  std::string fs = "in float pslMaskValue;\nvoid main() {}\n";
  CHECK(DropMaskValue(fs));
  CHECK(Has(fs, "const float pslMaskValue = 0.0;"));
  CHECK_FALSE(Has(fs, "in float pslMaskValue;"));
  CHECK_FALSE(DropMaskValue(fs)); // (nothing left to replace)
}
