# Branching tubes (issue 25): the centerline tree and its 2D layout, built on the skeleton steps.
tubemap_core_sources(tubemapCenterlineTree tubemapTreeLayout)

tubemap_core_test(tubemapTreeTests SOURCES
  Testing/TestCenterlineTree.cxx
  Testing/TestTreeLayout.cxx)

# Not a test: 1000 random trees laid out, figures and one JSON line.
add_executable(tubemapTreeBenchmark Testing/tubemapTreeBenchmark.cxx)
target_link_libraries(tubemapTreeBenchmark PRIVATE tubemapCore)
