// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLVectorMapper.h"

#include "vtkObjectFactory.h"
#include "vtkShader.h"

#include "psl_shared_varyings.h"

#include <ostream>
#include <string>

vtkStandardNewMacro(vtkPSLVectorMapper);

//------------------------------------------------------------------------------
void vtkPSLVectorMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
  this->SharedPosition = this->SharedNormal = false;
  vtkShader* vs = shaders[vtkShader::Vertex];
  vtkShader* fs = shaders[vtkShader::Fragment];
  if (!vs || !fs)
  {
    return;
  }
  std::string fsSource = fs->GetSource();
  bool changed = !this->InterpolateMask && psl::DropMaskValue(fsSource);
  if (this->ShareViewVaryings)
  {
    vtkShader* gs = shaders[vtkShader::Geometry];
    const psl::SharedVaryings shared = psl::ShareViewVaryings(
      vs->GetSource(), gs ? gs->GetSource() : std::string(), fsSource, this->ShareNormals);
    this->SharedPosition = shared.Position;
    this->SharedNormal = shared.Normal;
    changed = changed || shared.Position || shared.Normal;
  }
  if (changed)
  {
    fs->SetSource(fsSource);
  }
}

//------------------------------------------------------------------------------
void vtkPSLVectorMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShareViewVaryings: " << this->ShareViewVaryings << "\n";
  os << indent << "ShareNormals: " << this->ShareNormals << "\n";
  os << indent << "InterpolateMask: " << this->InterpolateMask << "\n";
  os << indent << "SharedPosition: " << this->SharedPosition << "\n";
  os << indent << "SharedNormal: " << this->SharedNormal << "\n";
}
