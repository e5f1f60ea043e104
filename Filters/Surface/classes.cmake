set(_part_classes
  vtkTubeMapMeshValidation
  vtkTubeMapTopologyRepair
  vtkTubeMapSurfaceSlicing
  vtkTubeMapCenterlineRadius
  vtkTubeMapBoundaryPlacement)
