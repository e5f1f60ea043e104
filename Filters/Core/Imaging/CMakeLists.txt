# Imaging part of the core (the preprocessing of paper section 6: CT to lumen mask, surface and
# centerline), VTK-free and ITK-free; the VTK filters over it are in Filters/Imaging.
tubemap_core_sources(tubemapImagingGrid tubemapVoxelRuns tubemapLumenMask tubemapDistanceTransform
  tubemapLumenCenterline tubemapMeshDecimation tubemapMaskSmoothing tubemapHugePages
  tubemapColonSegments tubemapColonCourse)

# Named imaging.<Suite>.<Name> (not core.) so that `ctest -R imaging` runs the whole imaging chain.
tubemap_core_test(tubemapImagingTests PREFIX "imaging." SOURCES
  Testing/TestVoxelRuns.cxx
  Testing/TestDistanceTransform.cxx
  Testing/TestLumenMask.cxx
  Testing/TestLumenCenterline.cxx
  Testing/TestMeshDecimation.cxx
  Testing/TestMaskSmoothing.cxx
  Testing/TestHugePages.cxx
  Testing/TestColonSegments.cxx
  Testing/TestColonCourse.cxx)
