# Supine-prone registration of one colon (issue 22): tube coordinates, wall profiles, matching.
tubemap_core_sources(tubemapMapCorrespondence tubemapSupineProneRegistration tubemapTubeCoordinates tubemapWallProfile)

tubemap_core_test(tubemapRegistrationTests SOURCES
  Testing/TestRegistration.cxx Testing/TestMapCorrespondence.cxx)
