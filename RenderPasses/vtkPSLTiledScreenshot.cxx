// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLTiledScreenshot.h"

#include "vtkCamera.h"
#include "vtkCollection.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdint>

//------------------------------------------------------------------------------
vtkPSLTiledScreenshot::vtkPSLTiledScreenshot() = default;
vtkPSLTiledScreenshot::~vtkPSLTiledScreenshot() = default;

//------------------------------------------------------------------------------
std::string vtkPSLTiledScreenshot::Begin(vtkRenderer* ren, psl::StagePlan& plan)
{
  this->Whole = false; // a frame begins with the tiler's camera
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  int scale[2] = { 1, 1 };
  double tile[4] = { 0, 0, 1, 1 };
  ren->GetRenderWindow()->GetTileScale(scale);
  ren->GetRenderWindow()->GetTileViewport(tile);
  std::string why;
  this->Tile = psl::PlanTileFrame(scale, tile, ren->GetViewport(), w, h, why);
  if (!why.empty())
  {
    const std::string warning =
      "Tiled screenshot: each tile's LIC on its own (streaks break at the tile borders): " + why;
    plan.Add("tiles", psl::StageStatus::Note) << warning;
    return warning;
  }
  if (!this->Tile.Tiled)
  {
    return std::string();
  }
  vtkCamera* cam = ren->GetActiveCamera();
  cam->GetWindowCenter(this->TileCamera);
  this->TileCamera[2] = cam->GetViewAngle();
  this->TileCamera[3] = cam->GetParallelScale();
  // IceT's compositing pass renders with an explicit projection (the tile's)
  this->TileProjection = cam->GetUseExplicitProjectionTransformMatrix()
                           ? cam->GetExplicitProjectionTransformMatrix()
                           : nullptr;
  if (this->TileProjection)
  {
    double tileP[16], wholeP[16];
    vtkMatrix4x4::DeepCopy(tileP, this->TileProjection);
    psl::UntiledProjection(this->Tile, tileP, wholeP);
    this->WholeProjection->DeepCopy(wholeP);
  }
  this->UseTileCamera(ren, false);
  const psl::TileFrame& t = this->Tile;
  plan.Add("tiles", psl::StageStatus::Note)
    << "tile (" << t.Index[0] << ", " << t.Index[1] << ") of " << t.Scale[0] << "x" << t.Scale[1]
    << ": the LIC of the whole " << t.FullSize[0] << "x" << t.FullSize[1]
    << " image, shaded into the tile";
  return std::string();
}

//------------------------------------------------------------------------------
void vtkPSLTiledScreenshot::UseTileCamera(vtkRenderer* ren, bool tile)
{
  if (!this->Tile.Tiled || this->Whole == !tile)
  {
    return;
  }
  vtkCamera* cam = ren->GetActiveCamera();
  if (this->TileProjection)
  {
    cam->SetExplicitProjectionTransformMatrix(
      tile ? this->TileProjection.GetPointer() : this->WholeProjection.GetPointer());
  }
  else if (tile)
  {
    cam->SetWindowCenter(this->TileCamera[0], this->TileCamera[1]);
    cam->SetViewAngle(this->TileCamera[2]);
    cam->SetParallelScale(this->TileCamera[3]);
  }
  else
  {
    double center[2];
    psl::UntiledWindowCenter(this->Tile, this->TileCamera, center);
    cam->SetWindowCenter(center[0], center[1]);
    cam->SetViewAngle(psl::UntiledViewAngle(this->Tile, this->TileCamera[2]));
    cam->SetParallelScale(psl::UntiledParallelScale(this->Tile, this->TileCamera[3]));
  }
  this->Whole = !tile;
}

//------------------------------------------------------------------------------
void vtkPSLTiledScreenshot::FrameViewport(vtkRenderer* ren, int& w, int& h, int& x0, int& y0) const
{
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  if (this->Tile.Tiled)
  {
    w = this->Tile.FullSize[0];
    h = this->Tile.FullSize[1];
    x0 -= this->Tile.Offset[0];
    y0 -= this->Tile.Offset[1];
  }
}

//------------------------------------------------------------------------------
std::vector<double> vtkPSLTiledScreenshot::Key(vtkRenderer* ren,
  const std::vector<double>& settings, const std::vector<vtkObject*>& objects) const
{
  std::vector<double> key;
  if (!this->Tile.Tiled)
  {
    return key;
  }
  const psl::TileFrame& t = this->Tile;
  key.insert(key.end(), { double(t.FullSize[0]), double(t.FullSize[1]), double(t.Scale[0]) });
  vtkCamera* cam = ren->GetActiveCamera();
  for (const double* p : { cam->GetPosition(), cam->GetFocalPoint(), cam->GetViewUp() })
  {
    key.insert(key.end(), p, p + 3);
  }
  key.insert(
    key.end(), { cam->GetViewAngle(), cam->GetParallelScale(), double(cam->GetParallelProjection()),
                 cam->GetClippingRange()[0], cam->GetClippingRange()[1], cam->GetWindowCenter()[0],
                 cam->GetWindowCenter()[1] });
  if (this->TileProjection)
  {
    const double* p = &this->WholeProjection->GetData()[0];
    key.insert(key.end(), p, p + 16);
  }
  key.insert(key.end(), settings.begin(), settings.end());
  for (vtkObject* o : objects)
  {
    key.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(o)));
    key.push_back(o ? static_cast<double>(o->GetMTime()) : -1.0);
  }
  vtkCollectionSimpleIterator it;
  ren->GetLights()->InitTraversal(it);
  while (vtkLight* light = ren->GetLights()->GetNextLight(it))
  {
    key.push_back(static_cast<double>(light->GetMTime()));
  }
  return key;
}

//------------------------------------------------------------------------------
bool vtkPSLTiledScreenshot::CanReuse(const std::vector<double>& key) const
{
  return this->Tile.Tiled && !key.empty() && key == this->LastKey &&
         (this->Tile.Index[0] != this->LastTile[0] || this->Tile.Index[1] != this->LastTile[1]);
}

//------------------------------------------------------------------------------
void vtkPSLTiledScreenshot::Remember(const std::vector<double>& key, bool computed)
{
  this->LastKey = computed ? key : std::vector<double>();
  this->LastTile[0] = this->Tile.Index[0];
  this->LastTile[1] = this->Tile.Index[1];
}
