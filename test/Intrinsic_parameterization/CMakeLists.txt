# Boost.Test suites, one executable per area, many cases each (CGAL headers
# compile slowly: few executables keep CI short).
set(IP_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
get_filename_component(IP_SHARED_MESHES ${PROJECT_SOURCE_DIR}/../shared/data/meshes ABSOLUTE)

# ip_test_executable(TARGET SOURCE): a Boost.Test executable with the
# suite's flags and data paths.
function(ip_test_executable target source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ip_internal_flags Boost::unit_test_framework)
  target_compile_definitions(${target} PRIVATE
    BOOST_TEST_DYN_LINK IP_TEST_DATA="${IP_TEST_DATA}" IP_SHARED_MESHES="${IP_SHARED_MESHES}")
endfunction()

function(ip_add_test name)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    ip_test_executable(${name} ${name}.cpp)
    add_test(NAME ${name} COMMAND ${name} --log_level=test_suite --report_level=short)
    set_tests_properties(${name} PROPERTIES LABELS "unit")
  endif()
endfunction()

ip_add_test(test_predicates)
ip_add_test(test_validation)
ip_add_test(test_triangulation)
ip_add_test(test_energies)
ip_add_test(test_optimizers)
ip_add_test(test_alternation)
ip_add_test(test_normal_coordinates)
ip_add_test(test_subdivision)
ip_add_test(test_io)
ip_add_test(test_api)
ip_add_test(test_atlas)

# Exact-arithmetic stress test: test_alternation.cpp built a second time
# with CGAL_IP_FORCE_EXACT_PREDICATES (predicates.h: no floating-point
# filter, every predicate decided exactly). Its flip_decisions_fingerprint
# case writes the pipeline's flip decisions on the repository meshes; they
# must equal those of the filtered build.
if(TARGET test_alternation)
  set(_ip_fp ${CMAKE_CURRENT_BINARY_DIR}/flip_decisions)
  target_compile_definitions(test_alternation PRIVATE IP_FINGERPRINT_FILE="${_ip_fp}_filtered.txt")
  ip_test_executable(test_alternation_exact test_alternation.cpp)
  target_compile_definitions(test_alternation_exact PRIVATE CGAL_IP_FORCE_EXACT_PREDICATES
                             IP_FINGERPRINT_FILE="${_ip_fp}_exact.txt")
  foreach(flavour filtered exact)
    set(exe test_alternation)
    if(flavour STREQUAL "exact")
      set(exe test_alternation_exact)
    endif()
    add_test(NAME flip_decisions_${flavour}
             COMMAND ${exe} --run_test=flip_decisions_fingerprint --log_level=test_suite
                     --report_level=short)
    set_tests_properties(flip_decisions_${flavour} PROPERTIES LABELS "unit"
                         FIXTURES_SETUP flip_decisions)
  endforeach()
  add_test(NAME exact_predicates_same_flip_decisions
           COMMAND ${CMAKE_COMMAND} -E compare_files ${_ip_fp}_filtered.txt ${_ip_fp}_exact.txt)
  set_tests_properties(exact_predicates_same_flip_decisions PROPERTIES LABELS "unit"
                       FIXTURES_REQUIRED flip_decisions)
  # With TBB, a third build without it (CGAL_LINKED_WITH_TBB undefined after
  # CGAL::TBB_support's -D: the sequential path of internal/parallel.h) must
  # make the same decisions, bit for bit, as the parallel one, on the
  # repository meshes and on a refinement large enough to split every loop.
  if(IP_HAVE_TBB)
    ip_test_executable(test_alternation_sequential test_alternation.cpp)
    target_compile_options(test_alternation_sequential PRIVATE -UCGAL_LINKED_WITH_TBB)
    target_compile_definitions(test_alternation_sequential PRIVATE
                               IP_FINGERPRINT_FILE="${_ip_fp}_sequential.txt"
                               IP_REFINED_FINGERPRINT_FILE="${_ip_fp}_refined_sequential.txt")
    target_compile_definitions(test_alternation PRIVATE
                               IP_REFINED_FINGERPRINT_FILE="${_ip_fp}_refined_parallel.txt")
    foreach(flavour parallel sequential)
      set(exe test_alternation)
      if(flavour STREQUAL "sequential")
        set(exe test_alternation_sequential)
        add_test(NAME flip_decisions_sequential
                 COMMAND ${exe} --run_test=flip_decisions_fingerprint --log_level=test_suite
                         --report_level=short)
        set_tests_properties(flip_decisions_sequential PROPERTIES LABELS "unit"
                             FIXTURES_SETUP sequential_fingerprints)
      endif()
      add_test(NAME refined_fingerprint_${flavour}
               COMMAND ${exe} --run_test=refined_mesh_fingerprint --log_level=test_suite
                       --report_level=short)
      set_tests_properties(refined_fingerprint_${flavour} PROPERTIES LABELS "unit"
                           FIXTURES_SETUP sequential_fingerprints)
    endforeach()
    add_test(NAME sequential_build_same_flip_decisions
             COMMAND ${CMAKE_COMMAND} -E compare_files ${_ip_fp}_filtered.txt
                     ${_ip_fp}_sequential.txt)
    add_test(NAME sequential_build_same_refined_fingerprint
             COMMAND ${CMAKE_COMMAND} -E compare_files ${_ip_fp}_refined_parallel.txt
                     ${_ip_fp}_refined_sequential.txt)
    set_tests_properties(sequential_build_same_flip_decisions
                         sequential_build_same_refined_fingerprint PROPERTIES LABELS "unit"
                         FIXTURES_REQUIRED sequential_fingerprints)
    # (the filtered build's file too, without the exact build's fixture)
    set_tests_properties(flip_decisions_filtered PROPERTIES
                         FIXTURES_SETUP "flip_decisions;sequential_fingerprints")
  endif()
endif()

# The test replaying fuzzer findings (data/fuzz/) uses the fuzz target's
# checks (fuzz/fuzz_read_mesh.h).
if(TARGET test_validation)
  target_include_directories(test_validation PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists_extra.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists_extra.cmake)
endif()

# Sweeps over the shared corpus (../shared/data/meshes); they skip when it is absent.
if(TARGET test_triangulation)
  add_test(NAME corpus_planar_delaunay COMMAND test_triangulation --run_test=planar_delaunay_corpus_sweep
           --log_level=test_suite --report_level=short)
  set_tests_properties(corpus_planar_delaunay PROPERTIES LABELS "corpus")
endif()
if(TARGET test_subdivision)
  add_test(NAME corpus_subdivision COMMAND test_subdivision --run_test=corpus_sweep
           --log_level=test_suite --report_level=short)
  set_tests_properties(corpus_subdivision PROPERTIES LABELS "corpus")
endif()
if(TARGET test_normal_coordinates)
  add_test(NAME corpus_normal_coordinates COMMAND test_normal_coordinates
           --run_test=corpus_tracing_sweep --log_level=test_suite --report_level=short)
  set_tests_properties(corpus_normal_coordinates PROPERTIES LABELS "corpus")
endif()

# Command-line tool tests (exit codes, outputs, energies against uv_energy.py).
if(IP_BUILD_TOOLS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)
endif()
