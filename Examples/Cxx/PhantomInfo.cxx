// SPDX-License-Identifier: BSD-3-Clause
// The smallest TubeMap C++ program: builds the synthetic colon phantom through TubeMap's VTK
// source and prints what it made. Returns non-zero when the phantom is not what it promises.
#include <vtkTubeMapColonPhantomSource.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <cstdio>

int main()
{
  vtkNew<vtkTubeMapColonPhantomSource> phantom;
  phantom->SetSeed(7);
  phantom->GenerateVolumeOff();
  phantom->Update();

  vtkPolyData* surface = phantom->GetSurface();
  vtkPolyData* centerline = phantom->GetCenterline();
  double length = 0.0;
  for (vtkIdType i = 1; i < centerline->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    centerline->GetPoint(i - 1, a);
    centerline->GetPoint(i, b);
    length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
      (a[2] - b[2]) * (a[2] - b[2]));
  }
  std::printf("phantom: %lld triangles, centerline %.1f mm, %lld polyps\n",
    static_cast<long long>(surface->GetNumberOfCells()), length,
    static_cast<long long>(phantom->GetPolyps()->GetNumberOfPoints()));
  const bool ok = surface->GetNumberOfCells() > 1000 && length >= 1200.0 && length <= 1600.0 &&
    phantom->GetPolyps()->GetNumberOfPoints() == 3 &&
    centerline->GetPointData()->GetArray("Radius") != nullptr;
  return ok ? 0 : 1;
}
