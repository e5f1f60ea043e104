set(_part_classes
  vtkTubeMapMeshValidation
  vtkTubeMapTopologyRepair
  vtkTubeMapLongEdgeRefinement
  vtkTubeMapSurfaceSlicing
  vtkTubeMapCenterlineFit
  vtkTubeMapCenterlineRadius
  vtkTubeMapBoundaryPlacement)
