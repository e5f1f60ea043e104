set(_part_classes
  vtkTubeMapMeshValidation
  vtkTubeMapTopologyRepair
  vtkTubeMapSurfaceSlicing
  vtkTubeMapBoundaryPlacement)
