# Paper section 5: one filter per step (5.1 phi1, 5.2 S2, phi2, h, f; 5.3 cameras), each a thin
# wrapper over the step function of tubemapSurfaceToTarget.h / tubemapMapCameras.h, and the
# one-step filter that runs the whole method through the same functions.
set(_part_classes
  vtkTubeMapRicciFlowFilter
  vtkTubeMapSurfaceRicciFlow
  vtkTubeMapTargetTriangulation
  vtkTubeMapTargetRicciFlow
  vtkTubeMapHarmonicRectangleMap
  vtkTubeMapMapComposition
  vtkTubeMapMapCameras
  vtkTubeMapInputFrame
  vtkTubeMapMapDefects
  vtkTubeMapOutputFrame
  vtkTubeMapContextPreservingMap)
