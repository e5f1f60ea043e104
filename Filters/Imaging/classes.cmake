# The Imaging module's VTK classes (wrapped for Python and ParaView). No ITK here: the distance
# map, components, smoothing and minimal path are the VTK-free sources in Filters/Core/Imaging,
# with their own threads, so that their memory, progress and abort are under control (each
# header says why it is not ITK's).
set(_part_classes
  vtkTubeMapLumenSegmentation
  vtkTubeMapLumenSurface
  vtkTubeMapCenterlineExtraction
  vtkTubeMapColonSegments
  vtkTubeMapColonCourse)
