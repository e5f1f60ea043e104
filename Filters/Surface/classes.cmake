set(_part_classes
  vtkTubeMapMeshValidation
  vtkTubeMapTopologyRepair
  vtkTubeMapSurfaceSlicing
  vtkTubeMapCenterlineFit
  vtkTubeMapCenterlineRadius
  vtkTubeMapBoundaryPlacement)
