# Small documented programs (referenced from the user manual).
file(GLOB IP_EXAMPLES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${IP_EXAMPLES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ip_internal_flags)
  target_compile_definitions(${name} PRIVATE IP_EXAMPLE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  # each example checks its own results and exits non-zero on a failure
  if(IP_BUILD_TESTS)
    add_test(NAME example_${name} COMMAND ${name})
    set_tests_properties(example_${name} PROPERTIES LABELS "example")
  endif()
endforeach()
