# The Imaging module's VTK classes (wrapped for Python and ParaView) and the translation units
# that include ITK (none: the distance map, components and minimal path are implemented in the
# VTK-free sources listed in CMakeLists.txt, with their own threads, so that their memory,
# progress and abort are under control; see tubemapDistanceTransform.h).
set(_part_classes
  vtkTubeMapLumenSegmentation
  vtkTubeMapLumenSurface
  vtkTubeMapCenterlineExtraction)
set(_itk_sources)
