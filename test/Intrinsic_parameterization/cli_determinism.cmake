# Determinism of the command-line tool, run in CMake script mode (cmake -P)
# by the cli_determinism_<energy> tests of cli_tests.cmake: the tool runs
# three times, in three processes, with the same arguments and --threads 1,
# 2 and 4 into three directories; uv.obj, intrinsic.obj and
# intrinsic_lengths.txt must be byte-identical and the energies in
# stats.json (final, raw, UV area, the uv.obj evaluation and every outer
# iteration's record) and the flip and iteration counts equal. Timings are
# the only part of stats.json allowed to differ. The library's parallel
# loops have deterministic reductions (internal/parallel.h), so the thread
# count must not show.
#
# Variables: IP_DET_EXE (the tool), IP_DET_ARGS ("|"-separated, without
# --output and --threads), IP_DET_OUTPUT (directory; runs go to its
# subdirectories a, b, c).

string(REPLACE "|" ";" _args "${IP_DET_ARGS}")
set(_runs a b c)
set(_threads 1 2 4)
foreach(run threads IN ZIP_LISTS _runs _threads)
  file(REMOVE_RECURSE "${IP_DET_OUTPUT}/${run}")
  execute_process(COMMAND "${IP_DET_EXE}" ${_args} --threads ${threads}
                          --output "${IP_DET_OUTPUT}/${run}"
                  RESULT_VARIABLE _rc ERROR_VARIABLE _err TIMEOUT 600)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "run ${run} (--threads ${threads}): exit status ${_rc}\n${_err}")
  endif()
endforeach()

foreach(run b c)
  foreach(f uv.obj intrinsic.obj intrinsic_lengths.txt)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${IP_DET_OUTPUT}/a/${f}"
                            "${IP_DET_OUTPUT}/${run}/${f}" RESULT_VARIABLE _differ)
    if(NOT _differ EQUAL 0)
      message(FATAL_ERROR "${f} differs between --threads 1 and run ${run} "
                          "(${IP_DET_OUTPUT}/a, ${IP_DET_OUTPUT}/${run})")
    endif()
  endforeach()
endforeach()

# The values of stats.json that must be equal, as "path=value" lines.
function(ip_det_values json out)
  set(values)
  foreach(key energy raw_energy uv_area uv_obj_energy uv_obj_raw_energy inverted_triangles
              subdivision_vertices)
    string(JSON v ERROR_VARIABLE e GET "${json}" ${key})
    list(APPEND values "${key}=${v}")
  endforeach()
  foreach(path "flips;total" "iterations;positions" "iterations;outer")
    string(JSON v GET "${json}" ${path})
    list(APPEND values "${path}=${v}")
  endforeach()
  string(JSON n LENGTH "${json}" outer_iterations)
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      foreach(key raw_energy_after_positions raw_energy_after_flips flips position_iterations)
        string(JSON v GET "${json}" outer_iterations ${i} ${key})
        list(APPEND values "outer_iterations[${i}].${key}=${v}")
      endforeach()
    endforeach()
  endif()
  set(${out} "${values}" PARENT_SCOPE)
endfunction()

file(READ "${IP_DET_OUTPUT}/a/stats.json" _ja)
ip_det_values("${_ja}" _va)
string(JSON _energy GET "${_ja}" energy)
list(LENGTH _va _count)
foreach(run b c)
  file(READ "${IP_DET_OUTPUT}/${run}/stats.json" _jb)
  ip_det_values("${_jb}" _vb)
  if(NOT "${_va}" STREQUAL "${_vb}")
    foreach(x IN ZIP_LISTS _va _vb)
      if(NOT "${x_0}" STREQUAL "${x_1}")
        message(SEND_ERROR "stats.json differs: ${x_0} (--threads 1) vs ${x_1} (run ${run})")
      endif()
    endforeach()
    message(FATAL_ERROR "stats.json values differ between runs a and ${run}")
  endif()
endforeach()
string(JSON _flips GET "${_ja}" flips total)
string(JSON _delaunay GET "${_ja}" flips initial_delaunay)
message("identical outputs of --threads 1, 2, 4 and ${_count} equal stats.json values "
        "(energy ${_energy}, ${_flips} flips, ${_delaunay} initial Delaunay flips)")
