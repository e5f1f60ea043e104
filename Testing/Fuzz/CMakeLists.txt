# libFuzzer targets for the geometry core (Clang only). A project of its own that builds the parts
# of the core it needs from source, so the core's CMake is untouched:
#   cmake -S Testing/Fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
#   cmake --build build-fuzz && build-fuzz/tubemapFuzzMidlineJSON -max_total_time=60 corpus/midline_json
# scripts/ci-fuzz.sh does all of that (regressions first, then a bounded run of every target).
cmake_minimum_required(VERSION 3.16)
project(TubeMapFuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

# The core is instrumented for coverage (fuzzer-no-link) and the sanitizers; only the fuzz
# executables link libFuzzer's main.
set(_san "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
set(CMAKE_C_FLAGS "${CMAKE_C_FLAGS} -fsanitize=fuzzer-no-link ${_san}")
set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} -fsanitize=fuzzer-no-link ${_san}")
set(CMAKE_EXE_LINKER_FLAGS "${CMAKE_EXE_LINKER_FLAGS} ${_san}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The parts of the core the targets reach (Common, Skeleton, Surface are self-contained: no
# include of another part), compiled from source here so that the core's CMake is untouched
# and the fuzz build stays small (the whole core under ASan takes several times longer).
set(_core "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/Core")
file(GLOB _fuzz_core_sources CONFIGURE_DEPENDS
  "${_core}/Common/*.cxx" "${_core}/Skeleton/*.cxx" "${_core}/Surface/*.cxx")
add_library(tubemapFuzzCore STATIC ${_fuzz_core_sources})
target_include_directories(tubemapFuzzCore PUBLIC
  "${_core}/Common" "${_core}/Skeleton" "${_core}/Surface")
target_link_libraries(tubemapFuzzCore PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json)
# As in Filters/Core/Skeleton/CMakeLists.txt: the exact predicates need unfused rounding.
set_source_files_properties("${_core}/Skeleton/tubemapPredicates2D.cxx"
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-fast-math")

foreach(_target MidlineJSON MeshValidation Untangle)
  add_executable(tubemapFuzz${_target} Fuzz${_target}.cxx)
  target_link_libraries(tubemapFuzz${_target} PRIVATE tubemapFuzzCore)
  target_link_options(tubemapFuzz${_target} PRIVATE -fsanitize=fuzzer)
endforeach()
