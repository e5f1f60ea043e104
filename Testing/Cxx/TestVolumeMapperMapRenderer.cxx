// SPDX-License-Identifier: BSD-3-Clause
// The map drawn by VTK's GPU volume mapper, used from C++ (issue 17 item 3): a vtkVolumeProperty
// given to vtkTubeMapVolumeMapperMapRenderer drives the image of the flat-tube test map; the
// image agrees with the CPU reference (mean absolute difference <= 2/255) and an edit of the
// property's colour function shows after Update(). Runs under xvfb-run; exits 77 (skipped)
// without a display.
#include "vtkTubeMapFlatTubeSource.h"
#include "vtkTubeMapMapRayCaster.h"
#include "vtkTubeMapVolumeMapperMapRenderer.h"

#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
int failures = 0;

void Check(bool ok, const char* what, double value)
{
  std::printf("%s: %s (%g)\n", ok ? "ok" : "FAIL", what, value);
  failures += ok ? 0 : 1;
}

vtkUnsignedCharArray* Colours(vtkImageData* image)
{
  return vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
}

// Mean of channel c over the map pixels of a (alpha 255), and the mean |a - b| over them.
double ChannelMean(vtkUnsignedCharArray* a, int c)
{
  double sum = 0.0;
  vtkIdType n = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    if (a->GetValue(4 * i + 3) == 255)
    {
      sum += a->GetValue(4 * i + c);
      ++n;
    }
  }
  return n ? sum / n : -1.0;
}

double MeanDifference(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b)
{
  double sum = 0.0;
  vtkIdType n = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    if (a->GetValue(4 * i + 3) == 255)
    {
      for (int c = 0; c < 3; ++c)
      {
        sum += std::abs(int(a->GetValue(4 * i + c)) - int(b->GetValue(4 * i + c)));
      }
      n += 3;
    }
  }
  return n ? sum / n : 1e9;
}
}

int main()
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    std::printf("SKIP: no X display (run under xvfb-run)\n");
    return 77;
  }
  vtkNew<vtkTubeMapFlatTubeSource> tube;
  tube->SetNoiseAmplitude(25.0);
  tube->AddPolyp(60.0, 3.0, 6.0);

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000.0, 0.2, 0.2, 0.2);
  color->AddRGBPoint(0.0, 0.95, 0.7, 0.6);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-700.0, 0.0);
  opacity->AddPoint(-300.0, 0.9);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->ShadeOn();
  property->SetInterpolationTypeToLinear();
  // The CPU reference's lighting (VTK's defaults are 0 / 1 / 0): the property drives it.
  property->SetAmbient(0.15);
  property->SetDiffuse(0.75);
  property->SetSpecular(0.25);
  property->SetSpecularPower(24.0 / 4.0); // VTK's (r.v)^n against the CPU's (n.l)^24

  vtkNew<vtkTubeMapVolumeMapperMapRenderer> gpu;
  gpu->SetInputConnection(0, tube->GetOutputPort(0));
  gpu->SetVolumeConnection(tube->GetOutputPort(1));
  gpu->SetModeToDirectVolume();
  gpu->SetLongerSidePixels(300);
  gpu->SetVolumeProperty(property);
  gpu->Update();
  Check(!gpu->GetUsedFallback() && gpu->GetOutput()->GetNumberOfPoints() > 0,
    "the volume mapper rendered the map", double(gpu->GetNumberOfMapPixels()));

  vtkNew<vtkTubeMapMapRayCaster> cpu;
  cpu->SobelGradientOff(); // the volume mapper's normals are central differences
  cpu->SetInputConnection(0, tube->GetOutputPort(0));
  cpu->SetVolumeConnection(tube->GetOutputPort(1));
  cpu->SetModeToDirectVolume();
  cpu->SetLongerSidePixels(300);
  cpu->SetColorTransferFunction(color);
  cpu->SetScalarOpacity(opacity);
  cpu->Update();
  const double diff = MeanDifference(Colours(cpu->GetOutput()), Colours(gpu->GetOutput()));
  Check(diff <= 2.0, "mean absolute difference to the CPU reference <= 2/255", diff);

  const double green = ChannelMean(Colours(gpu->GetOutput()), 1);
  color->RemoveAllPoints();
  color->AddRGBPoint(-1000.0, 0.1, 0.3, 0.1);
  color->AddRGBPoint(0.0, 0.2, 0.9, 0.3);
  gpu->Update(); // the property's functions are part of the filter's MTime
  const double green2 = ChannelMean(Colours(gpu->GetOutput()), 1);
  Check(green2 > green + 20.0, "a colour-function edit shows (mean green after the edit)", green2);
  return failures ? 1 : 0;
}
