# Benchmarks that need more than the library: built only when their peer library is installed.
# CGAL (libcgal-dev) for the side-by-side conformal-map comparison; never a library dependency.
find_package(CGAL QUIET)
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(CGAL_FOUND AND TARGET Eigen3::Eigen)
  add_executable(tubemapCGALComparison CGAL/tubemapCGALComparison.cxx)
  target_link_libraries(tubemapCGALComparison PRIVATE TubeMap::Core CGAL::CGAL Eigen3::Eigen)
  target_compile_definitions(tubemapCGALComparison PRIVATE CGAL_EIGEN3_ENABLED
    "TUBEMAP_DATA_DIR=\"${TUBEMAP_DATA_DIR}\"")
  set_target_properties(tubemapCGALComparison PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
else()
  message(STATUS "CGAL not found: tubemapCGALComparison is not built (apt-get install libcgal-dev)")
endif()

# Navigation link speed (replaces the timed unit test MapNavigation.ManyQueriesAreFast).
add_executable(benchmark_navigation benchmark_navigation.cxx)
target_link_libraries(benchmark_navigation PRIVATE TubeMap::Core)
set_target_properties(benchmark_navigation PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
