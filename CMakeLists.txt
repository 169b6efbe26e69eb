cmake_minimum_required(VERSION 3.16)
project(CGAL_Quad_cover VERSION 0.1.0 LANGUAGES CXX)

# Header-only package: QuadCover parameterization with singularities of positive integral index.
# Tests, examples and benchmark are on by default when this is the top-level project, off when it
# is included with add_subdirectory().
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(quad_cover_top_level ON)
else()
  set(quad_cover_top_level OFF)
endif()
option(QUAD_COVER_BUILD_TESTS "Build the Boost.Test suite" ${quad_cover_top_level})
option(QUAD_COVER_BUILD_EXAMPLES "Build the examples and the quad_cover command-line tool" ${quad_cover_top_level})
option(QUAD_COVER_BUILD_BENCHMARK "Build the benchmark programs" ${quad_cover_top_level})
option(QUAD_COVER_BUILD_DOC "Add the 'doc' target (Doxygen manual, warnings are errors)" OFF)
option(QUAD_COVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
# The per-vertex loops of the field builders run on the machine's cores (std::thread).
find_package(Threads REQUIRED)
# PNG output (render_png(), the texture of write_tessellated_obj()) through Boost.GIL over libpng:
# optional, only the target CGAL::Quad_cover_png needs it.
find_package(PNG)

# CGAL::Quad_cover: the algorithm (headers, CGAL, Eigen, threads and the sparse solver).
add_library(Quad_cover INTERFACE)
add_library(CGAL::Quad_cover ALIAS Quad_cover)
target_include_directories(Quad_cover INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Quad_cover INTERFACE CGAL::CGAL CGAL::Eigen3_support Threads::Threads)
target_compile_features(Quad_cover INTERFACE cxx_std_17)

# CHOLMOD (SuiteSparse) as the sparse solver, where found: about 2.5x faster than Eigen's LDLT on
# 1M unknowns with OpenBLAS. Without it the package uses Eigen alone. The installed package gives
# its consumers the same choice (cmake/CGAL_Quad_coverConfig.cmake.in finds CHOLMOD again).
option(QUAD_COVER_WITH_CHOLMOD "Use CHOLMOD from SuiteSparse when it is found" ON)
set(QUAD_COVER_HAS_CHOLMOD OFF)
if(QUAD_COVER_WITH_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    message(STATUS "Quad_cover: CHOLMOD found (${CHOLMOD_LIBRARY})")
    set(QUAD_COVER_HAS_CHOLMOD ON)
    target_include_directories(Quad_cover INTERFACE $<BUILD_INTERFACE:${CHOLMOD_INCLUDE_DIR}>)
    target_link_libraries(Quad_cover INTERFACE $<BUILD_INTERFACE:${CHOLMOD_LIBRARY}>
                                               $<INSTALL_INTERFACE:CGAL::Quad_cover_CHOLMOD>)
    target_compile_definitions(Quad_cover INTERFACE $<BUILD_INTERFACE:CGAL_QUAD_COVER_USE_CHOLMOD>)
  else()
    message(STATUS "Quad_cover: CHOLMOD not found, using Eigen's sparse LDLT")
  endif()
endif()

# CGAL::Quad_cover_png: the package with its PNG writers, for the programs that call render_png()
# or write_tessellated_obj(). Not defined without libpng; the targets that need it are skipped.
if(PNG_FOUND)
  add_library(Quad_cover_png INTERFACE)
  add_library(CGAL::Quad_cover_png ALIAS Quad_cover_png)
  target_link_libraries(Quad_cover_png INTERFACE Quad_cover PNG::PNG)
else()
  message(STATUS "Quad_cover: libpng not found, CGAL::Quad_cover_png and the programs writing PNG files are not built")
endif()

if(QUAD_COVER_SANITIZE)
  # -O1: the numerical tests run several times faster than at -O0, and the checks stay exact;
  # -g1: line tables for the sanitizers' stack traces, a third less compile time than -g
  add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Installation: headers and a package config, for find_package(CGAL_Quad_cover).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# The config records the solver choice and where CHOLMOD was found, as hints to find it again.
set(QUAD_COVER_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Quad_cover)
if(QUAD_COVER_HAS_CHOLMOD)
  get_filename_component(CHOLMOD_LIBRARY_DIR ${CHOLMOD_LIBRARY} DIRECTORY)
endif()
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Quad_cover EXPORT CGAL_Quad_coverTargets)
install(EXPORT CGAL_Quad_coverTargets NAMESPACE CGAL:: DESTINATION ${QUAD_COVER_CONFIG_DIR})
if(TARGET Quad_cover_png)
  install(TARGETS Quad_cover_png EXPORT CGAL_Quad_cover_pngTargets)
  install(EXPORT CGAL_Quad_cover_pngTargets NAMESPACE CGAL:: DESTINATION ${QUAD_COVER_CONFIG_DIR})
endif()
configure_package_config_file(cmake/CGAL_Quad_coverConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Quad_coverConfig.cmake
  INSTALL_DESTINATION ${QUAD_COVER_CONFIG_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CGAL_Quad_coverConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Quad_coverConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Quad_coverConfigVersion.cmake
        DESTINATION ${QUAD_COVER_CONFIG_DIR})

if(QUAD_COVER_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(QUAD_COVER_BUILD_TESTS)
  find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
  enable_testing()
  add_subdirectory(test)
endif()
if(QUAD_COVER_BUILD_BENCHMARK)
  add_subdirectory(benchmark)
endif()
if(QUAD_COVER_BUILD_DOC)
  add_subdirectory(doc)
endif()
