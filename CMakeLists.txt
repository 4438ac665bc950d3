# Intrinsic_parameterization: distortion-minimizing parameterization over
# intrinsic triangulations (header-only, CGAL style).
cmake_minimum_required(VERSION 3.16)
project(Intrinsic_parameterization VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(IP_BUILD_TESTS "Build the test suite" ON)
option(IP_BUILD_EXAMPLES "Build the examples" ON)
option(IP_BUILD_TOOLS "Build the command-line tool" ON)
option(IP_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(IP_WITH_CHOLMOD "Use SuiteSparse CHOLMOD when it is found" ON)
option(IP_WITH_TBB "Run the parallel parts with TBB when it is found" ON)
option(IP_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)
option(IP_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
# Debian's interpreter, which has numpy (pybind11 would take the first python3 on PATH)
if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module")
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS graph program_options unit_test_framework)

# CHOLMOD is optional: a solver-traits alternative to Eigen's SimplicialLDLT.
set(IP_HAVE_CHOLMOD OFF)
if(IP_WITH_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY AND SUITESPARSECONFIG_LIBRARY)
    set(IP_HAVE_CHOLMOD ON)
    message(STATUS "CHOLMOD found: ${CHOLMOD_LIBRARY}")
  else()
    message(STATUS "CHOLMOD not found: only Eigen's SimplicialLDLT is available")
  endif()
endif()

# TBB is optional, found the CGAL way (CGAL 5.5's CGAL_TBB_support.cmake
# makes the target CGAL::TBB_support, which defines CGAL_LINKED_WITH_TBB, the
# macro the package's parallel loops test); without it everything runs
# sequentially, with the same results.
set(IP_HAVE_TBB OFF)
if(IP_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    set(IP_HAVE_TBB ON)
    message(STATUS "TBB found: parallel loops on (--threads)")
  else()
    message(STATUS "TBB not found: the package runs sequentially")
  endif()
endif()

# The header-only package target.
add_library(Intrinsic_parameterization INTERFACE)
add_library(CGAL::Intrinsic_parameterization ALIAS Intrinsic_parameterization)
target_include_directories(Intrinsic_parameterization INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Intrinsic_parameterization INTERFACE cxx_std_17)
target_link_libraries(Intrinsic_parameterization INTERFACE CGAL::CGAL Eigen3::Eigen)
target_compile_definitions(Intrinsic_parameterization INTERFACE CGAL_EIGEN3_ENABLED)

# Internal helper target for this project's own programs: warnings + optional CHOLMOD.
add_library(ip_internal_flags INTERFACE)
target_compile_options(ip_internal_flags INTERFACE -Wall -Wextra)
target_link_libraries(ip_internal_flags INTERFACE Intrinsic_parameterization)
if(IP_HAVE_CHOLMOD)
  target_include_directories(ip_internal_flags INTERFACE ${CHOLMOD_INCLUDE_DIR})
  # (${CMAKE_DL_LIBS}: dlsym() for linear_solver.h's optimized-BLAS check, libc itself on glibc >= 2.34)
  target_link_libraries(ip_internal_flags INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY}
                        ${CMAKE_DL_LIBS})
  target_compile_definitions(ip_internal_flags INTERFACE CGAL_IP_HAVE_CHOLMOD)
endif()

if(IP_HAVE_TBB)
  target_link_libraries(ip_internal_flags INTERFACE CGAL::TBB_support)
endif()
# dlsym() of openblas_set_num_threads (internal/parallel.h)
target_link_libraries(ip_internal_flags INTERFACE ${CMAKE_DL_LIBS})

# libpng is optional: checker.png of the textured OBJ export (IO/checker_texture.h)
find_package(PNG)
if(PNG_FOUND)
  target_link_libraries(ip_internal_flags INTERFACE PNG::PNG)
  target_compile_definitions(ip_internal_flags INTERFACE CGAL_IP_HAVE_PNG)
endif()

if(IP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Intrinsic_parameterization)
endif()
if(IP_BUILD_EXAMPLES)
  add_subdirectory(examples/Intrinsic_parameterization)
endif()
if(IP_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(IP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(IP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(IP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# Reference manual: `cmake --build build --target doc` (needs doxygen).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  find_program(IP_DOT_EXECUTABLE dot)
  if(IP_DOT_EXECUTABLE)
    set(IP_DOXYGEN_HAVE_DOT YES)
  else()
    set(IP_DOXYGEN_HAVE_DOT NO)
  endif()
  configure_file(doc/Intrinsic_parameterization/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
                    COMMENT "Building the manual with Doxygen" VERBATIM)
  if(IP_BUILD_TESTS)
    # the manual builds without a single Doxygen warning (same configuration,
    # its own output directory)
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile_check
         "@INCLUDE = ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile\n"
         "OUTPUT_DIRECTORY = ${CMAKE_CURRENT_BINARY_DIR}/doc_check\n"
         "WARN_AS_ERROR = FAIL_ON_WARNINGS\n")
    add_test(NAME doc_without_warnings
             COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile_check)
    set_tests_properties(doc_without_warnings PROPERTIES LABELS "doc")
  endif()
endif()

# Install the headers and an exported CMake package so that other projects can
#   find_package(Intrinsic_parameterization) and link CGAL::Intrinsic_parameterization.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES COPYING COPYING.LESSER LICENSE.md CITATION.cff CHANGELOG.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(TARGETS Intrinsic_parameterization EXPORT Intrinsic_parameterizationTargets)
install(EXPORT Intrinsic_parameterizationTargets NAMESPACE CGAL::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Intrinsic_parameterization)
configure_package_config_file(cmake/Intrinsic_parameterizationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Intrinsic_parameterizationConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Intrinsic_parameterization)
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/Intrinsic_parameterizationConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Intrinsic_parameterizationConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Intrinsic_parameterizationConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Intrinsic_parameterization)
