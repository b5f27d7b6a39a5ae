// SPDX-License-Identifier: BSD-3-Clause
// Sort-first stripes in one process: the image is rendered stripe by stripe (each "rank" projects
// its stripe plus buffer zones with a restricted frustum, computes LIC and shades only its own
// rows), the stripes are assembled and compared with the whole-viewport image. With buffer zones:
// >= 99.99% of covered pixels within 1/255, none worse than 16/255, no 8-row band above 0.25/255
// mean. Without buffer zones (the reference's Figure 2.2) a seam must show (band mean > 1/255).
// The MPI compositer reuses exactly this per-rank rendering.
#include "PSLTestScenes.h"

#include "psl_image_metrics.h"
#include "psl_stripes.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkPSLPassTesting.h"

#include <iostream>

using namespace psltest;

int main(int argc, char* argv[])
{
  const std::string sceneName = Arg(argc, argv, "--scene", "teapot");
  SceneOptions opt;
  opt.Width = 320;
  opt.Height = 300;
  Scene sc;
  if (!MakeScene(sceneName, opt, sc))
  {
    return 1;
  }
  // a global min/max (the contrast stretch, the enhanced LIC's first pass) needs the MPI reduction
  sc.Pass->SetEnhanceContrast(false);
  sc.Pass->SetEnhancedLIC(false);
  vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
  int failures = 0;
  const double azimuths[] = { 0.0, 40.0 };
  for (double az : azimuths)
  {
    sc.Renderer->GetActiveCamera()->Azimuth(az);
    sc.Renderer->ResetCameraClippingRange();
    vtkPSLPassTesting::ClearStripe(sc.Pass);
    sc.Window->Render();
    int w, h;
    const std::vector<float> full = ReadRGB(sc.Window, w, h);
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h);
    vtkFloatArray* depth = vtkPSLPassTesting::GetCapturedDepth(sc.Pass);
    for (std::size_t k = 0; k < mask.size(); ++k)
    {
      mask[k] = depth->GetValue(static_cast<vtkIdType>(k)) < 1.0f ? 1 : 0;
    }
    const int zone = psl::BufferZoneRows(sc.Pass->GetNumberOfSteps(), sc.Pass->GetStepSize());
    for (int ranks : { 2, 3, 4 })
    {
      for (bool zones : { true, false })
      {
        const std::vector<int> b = psl::StaticBoundaries(h, ranks);
        std::vector<float> assembled(full.size(), 0.0f);
        for (int r = 0; r < ranks; ++r)
        {
          const psl::RowRange own = psl::StripeRows(b, r);
          const psl::RowRange proj = psl::ProjectedRows(b, r, zones ? zone : 0);
          vtkPSLPassTesting::SetStripe(sc.Pass, own.Begin, own.End, proj.Begin, proj.End);
          sc.Window->Render();
          int w2, h2;
          const std::vector<float> img = ReadRGB(sc.Window, w2, h2);
          std::copy(img.begin() + 3 * static_cast<std::size_t>(own.Begin) * w,
            img.begin() + 3 * static_cast<std::size_t>(own.End) * w,
            assembled.begin() + 3 * static_cast<std::size_t>(own.Begin) * w);
        }
        const psl::ErrorStats st =
          psl::CompareImages(assembled.data(), full.data(), mask.data(), w, h, 3);
        bool pass;
        if (zones)
        {
          pass =
            st.FractionWithin >= 0.9999 && st.Max <= 16.0 / 255 && st.WorstBandMean <= 0.25 / 255;
        }
        else
        {
          pass = st.WorstBandMean > 1.0 / 255; // the artefact must be visible without zones
        }
        std::cout << sceneName << " azimuth " << az << " " << ranks << " stripes, zones "
                  << (zones ? "on " : "off") << " (" << zone << " rows): " << st.ToString()
                  << (pass ? "  PASS" : "  FAIL") << "\n";
        failures += pass ? 0 : 1;
      }
    }
  }
  return failures ? 1 : 0;
}
