# Reading part of the core (issue 23): the endoluminal fly-through cameras along the centerline,
# antegrade and retrograde, and the triangle BVH for their clearance.
target_sources(tubemapCore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/tubemapTriangleBVH.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/tubemapFlyThrough.cxx)

tubemap_core_test(tubemapReadingTests SOURCES
  Testing/TestFlyThrough.cxx)
