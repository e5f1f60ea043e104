# Reading part of the core (issue 23): the endoluminal fly-through cameras along the centerline,
# antegrade and retrograde, and which parts of the wall they show (occlusion by folds, unseen
# patches), with the map painted by visibility.
target_sources(tubemapCore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/tubemapTriangleBVH.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/tubemapFlyThrough.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/tubemapWallCoverage.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/tubemapCoverageImage.cxx)

tubemap_core_test(tubemapReadingTests SOURCES
  Testing/TestFlyThrough.cxx
  Testing/TestWallCoverage.cxx)
