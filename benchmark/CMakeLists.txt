# Benchmark programs (not tests): each prints a table of timings and ratios.
file(GLOB IP_BENCHMARKS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
get_filename_component(IP_SHARED_MESHES ${PROJECT_SOURCE_DIR}/../shared/data/meshes ABSOLUTE)
foreach(src ${IP_BENCHMARKS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ip_internal_flags Boost::program_options)
  target_compile_definitions(${name} PRIVATE IP_SHARED_MESHES="${IP_SHARED_MESHES}"
                             IP_REPO_MESHES="${PROJECT_SOURCE_DIR}/test/Intrinsic_parameterization/data/meshes")
endforeach()
