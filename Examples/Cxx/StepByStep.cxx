// SPDX-License-Identifier: BSD-3-Clause
// The context preserving map as a C++ VTK pipeline of one filter per step of the paper, checked
// against the one-step filter: the same points and the same point and cell arrays, bit for bit.
//
//   StepByStep                         the default phantom
//   StepByStep MESH CENTERLINE         a surface (.vtp .vtk .stl .obj .ply, mm) and its
//                                      centerline (a polyline file, or a midline .json)
//
// Prints one line per step and the comparison; returns 0 when the maps are equal, 1 when they
// differ or a step fails (with the step's error on stderr), 77 (the test suite's "skipped")
// when an input file does not exist.
#include <vtkTubeMapBoundaryPlacement.h>
#include <vtkTubeMapCenterlineFit.h>
#include <vtkTubeMapCenterlineRadius.h>
#include <vtkTubeMapColonPhantomSource.h>
#include <vtkTubeMapContextPreservingMap.h>
#include <vtkTubeMapHarmonicRectangleMap.h>
#include <vtkTubeMapInputFrame.h>
#include <vtkTubeMapLongEdgeRefinement.h>
#include <vtkTubeMapMapCameras.h>
#include <vtkTubeMapMapComposition.h>
#include <vtkTubeMapMapDefects.h>
#include <vtkTubeMapMeshValidation.h>
#include <vtkTubeMapMidlineJSONReader.h>
#include <vtkTubeMapOutputFrame.h>
#include <vtkTubeMapSkeletalCorrespondence.h>
#include <vtkTubeMapSkeletonLayout.h>
#include <vtkTubeMapSkeletonRadius.h>
#include <vtkTubeMapSurfaceReader.h>
#include <vtkTubeMapSurfaceRicciFlow.h>
#include <vtkTubeMapSurfaceSlicing.h>
#include <vtkTubeMapTargetRicciFlow.h>
#include <vtkTubeMapTargetTriangulation.h>
#include <vtkTubeMapTopologyRepair.h>

#include <vtkAlgorithmOutput.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace
{
// Whether every tuple of every array of `b` equals `a`'s array of the same name exactly (NaN
// equal to NaN), with no array missing or extra.
bool SameArrays(vtkFieldData* a, vtkFieldData* b, const char* what)
{
  if (a->GetNumberOfArrays() != b->GetNumberOfArrays())
  {
    std::printf("FAIL: %s: %d arrays, the one-step map has %d\n", what, a->GetNumberOfArrays(),
      b->GetNumberOfArrays());
    return false;
  }
  for (int i = 0; i < b->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* y = b->GetArray(i);
    vtkDataArray* x = a->GetArray(y->GetName());
    bool same = x && x->GetDataType() == y->GetDataType() &&
      x->GetNumberOfTuples() == y->GetNumberOfTuples() &&
      x->GetNumberOfComponents() == y->GetNumberOfComponents();
    for (vtkIdType t = 0; same && t < y->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; same && c < y->GetNumberOfComponents(); ++c)
      {
        const double u = x->GetComponent(t, c), v = y->GetComponent(t, c);
        same = (u == v) || (u != u && v != v);
      }
    }
    std::printf("%s: %s %s\n", same ? "ok" : "FAIL", what, y->GetName());
    if (!same)
    {
      return false;
    }
  }
  return true;
}

bool Run(vtkAlgorithm* a, const char* name)
{
  const bool ok = a->GetExecutive()->Update() == 1;
  std::printf("%s: step %s\n", ok ? "ok" : "FAIL", name);
  return ok;
}
}

int main(int argc, char* argv[])
{
  vtkSmartPointer<vtkAlgorithm> meshSource, centerlineSource;
  vtkAlgorithmOutput* mesh = nullptr;
  vtkAlgorithmOutput* centerline = nullptr;
  vtkNew<vtkTubeMapColonPhantomSource> phantom;
  if (argc == 3)
  {
    for (int i = 1; i < 3; ++i)
    {
      if (!std::ifstream(argv[i]).good())
      {
        std::printf("SKIP: %s does not exist\n", argv[i]);
        return 77;
      }
    }
    auto surfaceReader = vtkSmartPointer<vtkTubeMapSurfaceReader>::New();
    surfaceReader->SetFileName(argv[1]);
    meshSource = surfaceReader;
    centerlineSource = vtkSmartPointer<vtkPolyDataAlgorithm>::Take(vtkTubeMapMidlineJSONReader::NewCenterlineReader(argv[2]));
    mesh = meshSource->GetOutputPort();
    centerline = centerlineSource->GetOutputPort();
  }
  else if (argc == 1)
  {
    phantom->GenerateVolumeOff();
    mesh = phantom->GetOutputPort(vtkTubeMapColonPhantomSource::SurfacePort);
    centerline = phantom->GetOutputPort(vtkTubeMapColonPhantomSource::CenterlinePort);
  }
  else
  {
    std::fprintf(stderr, "usage: StepByStep [MESH CENTERLINE]\n");
    return 2;
  }

  // The frame the map is computed in (mm, near the origin), as the one-step map.
  vtkNew<vtkTubeMapInputFrame> frame;
  frame->SetInputConnection(0, mesh);
  frame->SetCenterlineConnection(centerline);
  // Sections 3-4.
  vtkNew<vtkTubeMapMeshValidation> validation;
  validation->SetInputConnection(frame->GetOutputPort(0));
  validation->RepairNonManifoldOn(); // isolated non-manifold edges and vertices, as the one-step map
  vtkNew<vtkTubeMapTopologyRepair> repair;
  repair->SetInputConnection(validation->GetOutputPort());
  vtkNew<vtkTubeMapLongEdgeRefinement> refinement;
  refinement->SetInputConnection(repair->GetOutputPort());
  vtkNew<vtkTubeMapCenterlineFit> fit;
  fit->SetInputConnection(0, refinement->GetOutputPort());
  fit->SetCenterlineConnection(frame->GetOutputPort(1));
  vtkNew<vtkTubeMapCenterlineRadius> radius;
  radius->SetInputConnection(0, refinement->GetOutputPort());
  radius->SetCenterlineConnection(fit->GetOutputPort());
  vtkNew<vtkTubeMapSkeletonLayout> layout;
  layout->SetInputConnection(radius->GetOutputPort());
  vtkNew<vtkTubeMapSurfaceSlicing> slicing;
  slicing->SetInputConnection(0, refinement->GetOutputPort());
  slicing->SetCenterlineConnection(layout->GetOutputPort(1));
  // Correspondence (4.2) and radius (4.3) as their own steps; the boundary placement (4.4) reads
  // their outputs instead of computing its own.
  vtkNew<vtkTubeMapSkeletalCorrespondence> correspondence;
  correspondence->SetInputConnection(0, slicing->GetOutputPort());
  correspondence->SetCenterline3DConnection(layout->GetOutputPort(1));
  vtkNew<vtkTubeMapSkeletonRadius> skeletonRadius;
  skeletonRadius->SetInputConnection(0, correspondence->GetOutputPort());
  skeletonRadius->SetCenterline3DConnection(layout->GetOutputPort(1));
  vtkNew<vtkTubeMapBoundaryPlacement> boundary;
  boundary->SetInputConnection(0, correspondence->GetOutputPort());
  boundary->SetCenterline3DConnection(skeletonRadius->GetOutputPort());
  boundary->SetSkeleton2DConnection(layout->GetOutputPort(0));
  // Section 5.
  vtkNew<vtkTubeMapSurfaceRicciFlow> phi1;
  phi1->SetInputConnection(slicing->GetOutputPort());
  vtkNew<vtkTubeMapTargetTriangulation> target;
  target->SetInputConnection(boundary->GetOutputPort(1));
  vtkNew<vtkTubeMapTargetRicciFlow> phi2;
  phi2->SetInputConnection(target->GetOutputPort());
  vtkNew<vtkTubeMapHarmonicRectangleMap> h;
  h->SetInputConnection(0, phi2->GetOutputPort(0));
  h->SetSurfaceConnection(phi1->GetOutputPort(0));
  vtkNew<vtkTubeMapMapComposition> f;
  f->SetInputConnection(0, phi1->GetOutputPort(0));
  f->SetTargetConnection(h->GetOutputPort(0));
  vtkNew<vtkTubeMapMapCameras> cameras;
  cameras->SetInputConnection(0, f->GetOutputPort());
  cameras->SetSkeletonConnection(boundary->GetOutputPort(2));
  cameras->SetBoundaryConnection(boundary->GetOutputPort(1));
  // Map.Valid and the defect list (in the frame), then the map back in the input's frame.
  vtkNew<vtkTubeMapMapDefects> defects;
  defects->SetInputConnection(0, cameras->GetOutputPort(0));
  defects->SetSkeleton2DConnection(layout->GetOutputPort(0));
  defects->SetBoundaryConnection(boundary->GetOutputPort(1));
  defects->SetDeformedTargetConnection(h->GetOutputPort(0));
  vtkNew<vtkTubeMapOutputFrame> output;
  output->SetInputConnection(0, defects->GetOutputPort(0));
  output->SetFrameConnection(frame->GetOutputPort(1));
  output->SetSkeleton2DConnection(layout->GetOutputPort(0));

  vtkAlgorithm* steps[] = { frame, validation, repair, refinement, fit, radius, layout, slicing,
    correspondence, skeletonRadius, boundary, phi1, target, phi2, h, f, cameras, defects, output };
  const char* names[] = { "frame", "validation", "repair", "refinement", "fit", "radius", "layout",
    "slicing", "correspondence", "skeleton_radius", "boundary", "ricci_surface", "triangulation",
    "ricci_target", "harmonic", "composition", "cameras", "defects", "output_frame" };
  for (int i = 0; i < 19; ++i)
  {
    if (!Run(steps[i], names[i]))
    {
      return 1;
    }
  }

  vtkNew<vtkTubeMapContextPreservingMap> one;
  one->SetInputConnection(0, mesh);
  one->SetCenterlineConnection(centerline);
  if (!Run(one, "one-step map"))
  {
    return 1;
  }
  vtkPolyData* a = output->GetOutput(0);
  vtkPolyData* b = one->GetOutput(vtkTubeMapContextPreservingMap::MapPort);
  bool same = a->GetNumberOfPoints() == b->GetNumberOfPoints() &&
    a->GetNumberOfCells() == b->GetNumberOfCells() && b->GetNumberOfCells() > 0;
  for (vtkIdType i = 0; same && i < b->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    same = std::memcmp(p, q, sizeof(p)) == 0;
  }
  std::printf("%s: the chained map's %lld points equal the one-step map's\n", same ? "ok" : "FAIL",
    static_cast<long long>(b->GetNumberOfPoints()));
  same = same && SameArrays(a->GetPointData(), b->GetPointData(), "point data");
  same = same && SameArrays(a->GetCellData(), b->GetCellData(), "cell data");
  return same ? 0 : 1;
}
