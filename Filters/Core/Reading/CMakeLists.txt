# Reading part of the core (issue 23): the endoluminal fly-through cameras along the centerline,
# antegrade and retrograde, and which parts of the wall they show (occlusion by folds, unseen
# patches), with the map painted by visibility.
tubemap_core_sources(tubemapTriangleBVH tubemapFlyThrough tubemapWallCoverage tubemapCoverageImage
  tubemapEndoluminalView)

tubemap_core_test(tubemapReadingTests SOURCES
  Testing/TestFlyThrough.cxx
  Testing/TestWallCoverage.cxx
  Testing/TestAnnularFold.cxx
  Testing/TestEndoluminalView.cxx)

# Not a test: coverage of the real 100k-face colon from 1,500 cameras (issue 23: <= 5 s on 2 cores).
add_executable(tubemapCoverageBenchmark Testing/tubemapCoverageBenchmark.cxx)
target_link_libraries(tubemapCoverageBenchmark PRIVATE tubemapCore)
target_include_directories(tubemapCoverageBenchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../Common/Testing)
target_compile_definitions(tubemapCoverageBenchmark PRIVATE "TUBEMAP_DATA_DIR=\"${TUBEMAP_DATA_DIR}\"")
