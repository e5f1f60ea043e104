# Supine-prone registration of one colon (issue 22): tube coordinates, wall profiles, matching.
target_sources(tubemapCore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/tubemapSupineProneRegistration.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/tubemapTubeCoordinates.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/tubemapWallProfile.cxx)

tubemap_core_test(tubemapRegistrationTests SOURCES
  Testing/TestRegistration.cxx)
