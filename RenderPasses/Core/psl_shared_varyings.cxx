// SPDX-License-Identifier: BSD-3-Clause
#include "psl_shared_varyings.h"

namespace psl {
namespace {
bool Contains(const std::string& s, const char* part)
{
  return s.find(part) != std::string::npos;
}

// Whether the fragment shader declares the interpolant `name` of type `type` (VTK writes
// "varying", which its System::Dec maps to "in", or "in" itself).
bool Declares(const std::string& fs, const std::string& type, const std::string& name)
{
  const std::string tail = " " + type + " " + name + ";";
  return Contains(fs, ("varying" + tail).c_str()) || Contains(fs, ("in" + tail).c_str());
}

// Replace the first `from` in `s` by `to`; false when absent.
bool ReplaceOnce(std::string& s, const std::string& from, const std::string& to)
{
  const std::size_t at = s.find(from);
  if (at == std::string::npos)
  {
    return false;
  }
  s.replace(at, from.size(), to);
  return true;
}
}

//------------------------------------------------------------------------------
SharedVaryings ShareViewVaryings(
  const std::string& vs, const std::string& gs, std::string& fs, bool normals)
{
  SharedVaryings shared;
  if (!gs.empty())
  {
    return shared;
  }
  if (Contains(vs, "vertexVCVSOutput = MCVCMatrix * vertexMC;") &&
      Declares(fs, "vec4", "vertexVCVSOutput"))
  {
    shared.Position = ReplaceOnce(
      fs, "in vec3 pslPosVC;", "#define pslPosVC (vertexVCVSOutput.xyz / vertexVCVSOutput.w)");
  }
  if (normals && Contains(vs, "normalVCVSOutput = normalMatrix * normalMC;") &&
      Declares(fs, "vec3", "normalVCVSOutput"))
  {
    shared.Normal = ReplaceOnce(fs, "in vec3 pslNormalVC;", "#define pslNormalVC normalVCVSOutput");
  }
  return shared;
}

//------------------------------------------------------------------------------
bool DropMaskValue(std::string& fs)
{
  return ReplaceOnce(fs, "in float pslMaskValue;", "const float pslMaskValue = 0.0;");
}
}
