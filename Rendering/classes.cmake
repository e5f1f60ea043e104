# The Rendering module's classes (paper section 5.3).
set(_part_classes
  vtkTubeMapMapRendererBase
  vtkTubeMapMapRayCaster
  vtkTubeMapVolumeMapperMapRenderer
  vtkTubeMapFlatTubeSource)
