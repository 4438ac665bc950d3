# Tests of the command-line tool `intrinsic_parameterize` (tools/), to be
# include()d from test/Intrinsic_parameterization/CMakeLists.txt.
#
# Two kinds of test:
#  - exit-code tests (always): this same file run in CMake script mode
#    (cmake -P) runs the tool once and checks its exit status, a regular
#    expression on stderr, and which files exist afterwards;
#  - output tests (when /usr/bin/python3 with numpy is available):
#    check_cli_output.py runs the tool and compares stats.json with the
#    independent evaluator shared/tools/uv_energy.py on DIR/uv.obj (1e-9
#    relative), checks the listed files, records and baseline figures.
#
# Script-mode variables: IP_CLI_EXE, IP_CLI_ARGS ("|"-separated), IP_CLI_EXPECT
# (exit code), optional IP_CLI_STDERR (regex), IP_CLI_OUTPUT (directory,
# removed first), IP_CLI_FILES ("|"-separated names that must exist in it),
# IP_CLI_NO_OUTPUT (the directory must not exist afterwards).

if(CMAKE_SCRIPT_MODE_FILE)
  if(IP_CLI_OUTPUT)
    file(REMOVE_RECURSE "${IP_CLI_OUTPUT}")
  endif()
  string(REPLACE "|" ";" _args "${IP_CLI_ARGS}")
  execute_process(COMMAND "${IP_CLI_EXE}" ${_args}
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err TIMEOUT 600)
  message("command: ${IP_CLI_EXE} ${_args}\nexit: ${_rc}\nstdout:\n${_out}\nstderr:\n${_err}")
  if(NOT "${_rc}" STREQUAL "${IP_CLI_EXPECT}")
    message(FATAL_ERROR "exit status ${_rc}, expected ${IP_CLI_EXPECT}")
  endif()
  if(NOT "${IP_CLI_EXPECT}" STREQUAL "0" AND "${_err}" STREQUAL "")
    message(FATAL_ERROR "no message on stderr")
  endif()
  if(DEFINED IP_CLI_STDERR AND NOT "${_err}" MATCHES "${IP_CLI_STDERR}")
    message(FATAL_ERROR "stderr does not match /${IP_CLI_STDERR}/")
  endif()
  if(IP_CLI_FILES)
    string(REPLACE "|" ";" _files "${IP_CLI_FILES}")
    foreach(_f ${_files})
      if(NOT EXISTS "${IP_CLI_OUTPUT}/${_f}")
        message(FATAL_ERROR "missing output file ${IP_CLI_OUTPUT}/${_f}")
      endif()
    endforeach()
  endif()
  if(IP_CLI_NO_OUTPUT AND EXISTS "${IP_CLI_OUTPUT}")
    message(FATAL_ERROR "${IP_CLI_OUTPUT} was created although the run failed")
  endif()
  return()
endif()

# ---------------------------------------------------------------- include mode
if(NOT IP_BUILD_TOOLS OR NOT EXISTS ${PROJECT_SOURCE_DIR}/tools/intrinsic_parameterize.cpp)
  return()
endif()

set(_ip_cli_script ${CMAKE_CURRENT_LIST_FILE})
set(_ip_cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli_output)
set(_ip_cli_mesh ${PROJECT_SOURCE_DIR}/examples/Intrinsic_parameterization/data/nefertiti.off)
set(_ip_cli_bad ${CMAKE_CURRENT_LIST_DIR}/data/bad)

# ip_cli_expect(NAME EXPECT CODE [STDERR regex] [FILES f...] [NO_OUTPUT] ARGS a...)
# runs the tool with ARGS (the token @OUT@ is replaced by the test's output
# directory) and checks the exit code, stderr and files.
function(ip_cli_expect name)
  cmake_parse_arguments(A "NO_OUTPUT" "EXPECT;STDERR" "FILES;ARGS" ${ARGN})
  set(out ${_ip_cli_out}/${name})
  string(REPLACE "@OUT@" "${out}" args "${A_ARGS}")
  string(REPLACE ";" "|" args "${args}")
  string(REPLACE ";" "|" files "${A_FILES}")
  set(defs -DIP_CLI_EXE=$<TARGET_FILE:intrinsic_parameterize> "-DIP_CLI_ARGS=${args}"
           -DIP_CLI_EXPECT=${A_EXPECT} -DIP_CLI_OUTPUT=${out})
  if(DEFINED A_STDERR)
    list(APPEND defs "-DIP_CLI_STDERR=${A_STDERR}")
  endif()
  if(files)
    list(APPEND defs "-DIP_CLI_FILES=${files}")
  endif()
  if(A_NO_OUTPUT)
    list(APPEND defs -DIP_CLI_NO_OUTPUT=ON)
  endif()
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${_ip_cli_script})
  set_tests_properties(cli_${name} PROPERTIES LABELS "cli")
endfunction()

# usage errors: exit 2
ip_cli_expect(help EXPECT 0 ARGS --help)
ip_cli_expect(usage_no_arguments EXPECT 2 STDERR "missing the input mesh" ARGS)
ip_cli_expect(usage_no_output EXPECT 2 STDERR "missing --output" ARGS ${_ip_cli_mesh})
ip_cli_expect(usage_unknown_option EXPECT 2 STDERR "unrecognised option|unknown option"
              ARGS ${_ip_cli_mesh} --output @OUT@ --frobnicate)
ip_cli_expect(usage_unknown_energy EXPECT 2 STDERR "unknown energy 'mips'"
              ARGS ${_ip_cli_mesh} --output @OUT@ --energy mips)
ip_cli_expect(usage_flips_and_no_flips EXPECT 2 STDERR "exclude each other"
              ARGS ${_ip_cli_mesh} --output @OUT@ --flips --no-flips)
ip_cli_expect(usage_injective_and_no_injective EXPECT 2 STDERR "exclude each other"
              ARGS ${_ip_cli_mesh} --output @OUT@ --energy arap --injective --no-injective)
ip_cli_expect(usage_negative_seed EXPECT 2 STDERR "--seed expects an integer"
              ARGS ${_ip_cli_mesh} --output @OUT@ --seed -1)
ip_cli_expect(usage_zero_max_outer EXPECT 2 STDERR "--max-outer expects an integer"
              ARGS ${_ip_cli_mesh} --output @OUT@ --max-outer 0)
ip_cli_expect(usage_bad_tolerance EXPECT 2 STDERR "--tolerance expects"
              ARGS ${_ip_cli_mesh} --output @OUT@ --tolerance nan)
ip_cli_expect(usage_bad_first_flip_decrease EXPECT 2 STDERR "--first-flip-decrease expects"
              ARGS ${_ip_cli_mesh} --output @OUT@ --first-flip-decrease nan)
ip_cli_expect(usage_bad_min_flip_gain EXPECT 2 STDERR "--min-flip-gain expects"
              ARGS ${_ip_cli_mesh} --output @OUT@ --min-flip-gain -1)
ip_cli_expect(usage_two_meshes EXPECT 2 STDERR "expected one input mesh"
              ARGS ${_ip_cli_mesh} ${_ip_cli_mesh} --output @OUT@)

# bad input: exit 1, the message names the problem, nothing is written
foreach(case
    "non_manifold_edge.off;NON_MANIFOLD_EDGE: edge \\(4,5\\)"
    "multiple_boundaries.off;MULTIPLE_BOUNDARIES"
    "nonzero_genus.off;NONZERO_GENUS"
    "disk_and_torus.off;MULTIPLE_COMPONENTS"
    "no_boundary.off;NO_BOUNDARY"
    "non_finite_coordinate.ply;NON_FINITE_COORDINATE: vertex 3"
    "invalid_face_index.obj;INVALID_FACE_INDEX: face 1"
    "empty_file.obj;EMPTY_MESH"
    "unreadable.off;FILE_UNREADABLE")
  list(GET case 0 file)
  list(GET case 1 regex)
  get_filename_component(stem ${file} NAME_WE)
  ip_cli_expect(bad_${stem} EXPECT 1 STDERR "${regex}" NO_OUTPUT
                ARGS ${_ip_cli_bad}/${file} --cut none --output @OUT@)
endforeach()
# --cut auto (the default): the meshes refused above for their topology are
# cut into disk charts and packed
foreach(file multiple_boundaries.off nonzero_genus.off disk_and_torus.off no_boundary.off)
  get_filename_component(stem ${file} NAME_WE)
  ip_cli_expect(atlas_${stem} EXPECT 0 FILES uv.obj uv.mtl stats.json
                ARGS ${_ip_cli_bad}/${file} --quiet --output @OUT@)
endforeach()
# --repair: CGAL's soup repairs make these valid (and say so); a
# non-orientable surface stays refused
foreach(file non_manifold_vertex.off non_manifold_edge.off inconsistent_orientation.off)
  get_filename_component(stem ${file} NAME_WE)
  ip_cli_expect(repair_${stem} EXPECT 0 STDERR "repair: " FILES uv.obj stats.json
                ARGS ${_ip_cli_bad}/${file} --repair --output @OUT@)
endforeach()
ip_cli_expect(repair_refuses_non_orientable EXPECT 1 STDERR "INCONSISTENT_ORIENTATION: the surface is not orientable"
              NO_OUTPUT ARGS ${_ip_cli_bad}/non_orientable.off --repair --output @OUT@)
ip_cli_expect(bad_non_orientable EXPECT 1 STDERR "INCONSISTENT_ORIENTATION" NO_OUTPUT
              ARGS ${_ip_cli_bad}/non_orientable.off --output @OUT@)
ip_cli_expect(usage_strict_and_repair EXPECT 2 STDERR "--strict and --repair exclude each other"
              ARGS ${_ip_cli_mesh} --strict --repair --output @OUT@)
ip_cli_expect(atlas_seams_not_an_edge EXPECT 1 STDERR "are not joined by an edge" NO_OUTPUT
              ARGS ${_ip_cli_bad}/disk_and_torus.off --seams ${CMAKE_CURRENT_LIST_DIR}/data/seams/not_an_edge.txt
                   --output @OUT@)
ip_cli_expect(atlas_seams_leave_no_disk EXPECT 1 STDERR "chart 0 .*not a disk" NO_OUTPUT
              ARGS ${_ip_cli_bad}/no_boundary.off --seams ${CMAKE_CURRENT_LIST_DIR}/data/seams/empty.txt
                   --output @OUT@)
ip_cli_expect(usage_bad_cut EXPECT 2 STDERR "--cut expects 'auto' or 'none'"
              ARGS ${_ip_cli_mesh} --output @OUT@ --cut sometimes)
ip_cli_expect(bad_missing_file EXPECT 1 STDERR "cannot open" NO_OUTPUT
              ARGS ${_ip_cli_bad}/does_not_exist.off --output @OUT@)
# degenerate input (zero-length edge, zero-area face) is parameterized on
# the intrinsically mollified metric by default; --no-mollify refuses it as
# before, naming the element, and writes nothing
foreach(case
    "degenerate_face.off;DEGENERATE_FACE: face 2 .*without --no-mollify"
    "zero_length_edge.off;ZERO_LENGTH_EDGE: edge \\(2,4\\) .*without --no-mollify")
  list(GET case 0 file)
  list(GET case 1 regex)
  get_filename_component(stem ${file} NAME_WE)
  ip_cli_expect(bad_${stem}_no_mollify EXPECT 1 STDERR "${regex}" NO_OUTPUT
                ARGS ${_ip_cli_bad}/${file} --no-mollify --cut none --output @OUT@)
  ip_cli_expect(mollified_${stem} EXPECT 0 STDERR "intrinsic mollification: added delta"
                FILES uv.obj stats.json layout.svg
                ARGS ${_ip_cli_bad}/${file} --cut none --output @OUT@)
endforeach()
set(_ip_cli_degenerate ${CMAKE_CURRENT_LIST_DIR}/data/degenerate)
ip_cli_expect(degenerate_no_mollify_collinear EXPECT 1
              STDERR "DEGENERATE_FACE: face 12 \\(vertices 7 8 14\\) has zero area" NO_OUTPUT
              ARGS ${_ip_cli_degenerate}/collinear_face_grid.off --no-mollify --output @OUT@)
ip_cli_expect(degenerate_no_mollify_zero_length EXPECT 1
              STDERR "ZERO_LENGTH_EDGE: edge \\(14,15\\)" NO_OUTPUT
              ARGS ${_ip_cli_degenerate}/zero_length_edge_grid.off --no-mollify --output @OUT@)
# degenerate input accepted on request without mollification: runs, but no
# common subdivision through the zero-area face (and the summary must not
# claim that intrinsic.obj, which cannot store a zero length, holds the result)
ip_cli_expect(allow_degenerate EXPECT 0 FILES uv.obj stats.json layout.svg
              ARGS ${_ip_cli_bad}/degenerate_face.off --no-mollify --allow-degenerate --quiet
                   --output @OUT@)

# ---------------------------------------------------------------- the same files from the API
# The example textured_mesh_export (public API only) writes what the tool
# writes: identical files, stats.json equal but for timings.
if(IP_BUILD_EXAMPLES AND EXISTS ${PROJECT_SOURCE_DIR}/examples/Intrinsic_parameterization/textured_mesh_export.cpp
   AND EXISTS /usr/bin/python3)
  foreach(energy symmetric-dirichlet harmonic)
    add_test(NAME cli_same_files_as_the_api_${energy}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/compare_outputs.py
                     --tool $<TARGET_FILE:intrinsic_parameterize>
                     --example $<TARGET_FILE:textured_mesh_export> --mesh ${_ip_cli_mesh}
                     --energy ${energy} --output ${_ip_cli_out}/same_files_${energy})
    set_tests_properties(cli_same_files_as_the_api_${energy} PROPERTIES LABELS "cli;example")
  endforeach()
endif()

# ---------------------------------------------------------------- determinism
# Two processes, same arguments: byte-identical outputs, equal energies
# (cli_determinism.cmake). A mesh on which every energy flips.
foreach(energy harmonic conformal symmetric-dirichlet arap)
  add_test(NAME cli_determinism_${energy}
           COMMAND ${CMAKE_COMMAND} -DIP_DET_EXE=$<TARGET_FILE:intrinsic_parameterize>
                   "-DIP_DET_ARGS=${_ip_cli_mesh}|--energy|${energy}|--flips|--quiet"
                   -DIP_DET_OUTPUT=${_ip_cli_out}/determinism_${energy}
                   -P ${CMAKE_CURRENT_LIST_DIR}/cli_determinism.cmake)
  set_tests_properties(cli_determinism_${energy} PROPERTIES LABELS "cli")
endforeach()

# ---------------------------------------------------------------- output tests (python)
set(_ip_cli_python /usr/bin/python3)
set(_ip_cli_have_numpy OFF)
if(EXISTS ${_ip_cli_python})
  execute_process(COMMAND ${_ip_cli_python} -c "import numpy"
                  RESULT_VARIABLE _ip_cli_numpy_rc OUTPUT_QUIET ERROR_QUIET)
  if(_ip_cli_numpy_rc EQUAL 0)
    set(_ip_cli_have_numpy ON)
  endif()
endif()
get_filename_component(_ip_cli_uv_energy ${PROJECT_SOURCE_DIR}/../shared/tools/uv_energy.py
                       ABSOLUTE)
if(NOT _ip_cli_have_numpy OR NOT EXISTS ${_ip_cli_uv_energy})
  message(STATUS "CLI output tests skipped: need /usr/bin/python3 with numpy and ${_ip_cli_uv_energy}")
  return()
endif()

# ip_cli_check(NAME [NO_WORSE] [ATLAS] [MOLLIFIED] [SURFACE mesh.off] [VN "x y z"]
#              ARGS a...): the tool on ARGS + --output DIR must succeed and its
# outputs must pass check_cli_output.py (ATLAS: an atlas's outputs; MOLLIFIED:
# a mollified run; SURFACE: uv_energy.py --surface checks uv.obj against that
# input; VN: every vn of uv.obj is that).
function(ip_cli_check name)
  cmake_parse_arguments(A "NO_WORSE;ATLAS;MOLLIFIED" "SURFACE;VN" "ARGS" ${ARGN})
  set(extra)
  if(A_NO_WORSE)
    list(APPEND extra --expect-no-worse)
  endif()
  if(A_ATLAS)
    list(APPEND extra --atlas)
  endif()
  if(A_SURFACE)
    list(APPEND extra --surface ${A_SURFACE})
  endif()
  if(A_VN)
    list(APPEND extra --expect-vn ${A_VN})
  endif()
  if(A_MOLLIFIED)
    list(APPEND extra --expect-mollified)
  endif()
  add_test(NAME cli_check_${name}
           COMMAND ${_ip_cli_python} ${CMAKE_CURRENT_LIST_DIR}/check_cli_output.py
                   --tool $<TARGET_FILE:intrinsic_parameterize> --evaluator ${_ip_cli_uv_energy}
                   --expect-code 0 --output ${_ip_cli_out}/check_${name} ${extra} -- ${A_ARGS})
  set_tests_properties(cli_check_${name} PROPERTIES LABELS "cli")
endfunction()

foreach(energy harmonic conformal symmetric-dirichlet arap)
  # positions only: uv.obj is the exact result, stats.json energy == uv_energy.py
  ip_cli_check(${energy}_no_flips ARGS ${_ip_cli_mesh} --energy ${energy} --no-flips --quiet)
  # with flips and the baseline; not worse than the baseline (conformal's
  # reported energy is divided by the UV area, which the flips change)
  if(energy STREQUAL "conformal")
    ip_cli_check(${energy}_flips_baseline
                 ARGS ${_ip_cli_mesh} --energy ${energy} --compare-baseline --quiet)
  else()
    ip_cli_check(${energy}_flips_baseline NO_WORSE
                 ARGS ${_ip_cli_mesh} --energy ${energy} --compare-baseline --quiet)
  endif()
endforeach()
# the optimizer's own scale (--uv-scale raw) and the on-surface check
ip_cli_check(symmetric-dirichlet_uv_scale_raw SURFACE ${_ip_cli_mesh}
             ARGS ${_ip_cli_mesh} --uv-scale raw --quiet)
# atlases: a genus-2 surface and a closed genus-0 mesh with every energy, a
# disk with holes; uv.obj chart by chart against uv_energy.py, on the input
# surface with its area
set(_ip_cli_g2 ${CMAKE_CURRENT_LIST_DIR}/data/closed/cgal_double_torus_g2.off)
set(_ip_cli_bear ${CMAKE_CURRENT_LIST_DIR}/data/closed/cgal_bear.off)
foreach(energy harmonic conformal symmetric-dirichlet arap)
  ip_cli_check(atlas_genus2_${energy} ATLAS SURFACE ${_ip_cli_g2}
               ARGS ${_ip_cli_g2} --energy ${energy} --quiet)
  ip_cli_check(atlas_bear_${energy} ATLAS SURFACE ${_ip_cli_bear}
               ARGS ${_ip_cli_bear} --energy ${energy} --quiet)
endforeach()
ip_cli_check(atlas_bear_seams ATLAS SURFACE ${_ip_cli_bear}
             ARGS ${_ip_cli_bear} --seams ${CMAKE_CURRENT_LIST_DIR}/data/closed/cgal_bear.dac.selection.txt
                  --quiet)
# the input file's own normals reach uv.obj (also on the common subdivision's
# new vertices): OBJ v//vn corners on an atlas, NOFF on a disk
ip_cli_check(normals_obj_atlas ATLAS VN "0 0 1"
             ARGS ${CMAKE_CURRENT_LIST_DIR}/data/normals/double_torus_g2_vn.obj --quiet)
ip_cli_check(normals_noff_disk VN "0 1 0"
             ARGS ${CMAKE_CURRENT_LIST_DIR}/data/normals/nefertiti_noff.off --quiet)
ip_cli_check(atlas_holes ATLAS SURFACE ${_ip_cli_bad}/multiple_boundaries.off
             ARGS ${_ip_cli_bad}/multiple_boundaries.off --quiet)
ip_cli_check(symmetric-dirichlet_greedy NO_WORSE
             ARGS ${_ip_cli_mesh} --order greedy --compare-baseline --quiet)
ip_cli_check(symmetric-dirichlet_random NO_WORSE
             ARGS ${_ip_cli_mesh} --order random --seed 7 --compare-baseline --quiet)
ip_cli_check(arap_min_flip_gain_0 NO_WORSE
             ARGS ${_ip_cli_mesh} --energy arap --min-flip-gain 0 --compare-baseline --quiet)
# a gain large enough to stop this mesh's alternation before a pass without flips
ip_cli_check(symmetric-dirichlet_min_flip_gain NO_WORSE
             ARGS ${_ip_cli_mesh} --min-flip-gain 1e-4 --compare-baseline --quiet)
# ARAP is injective by default; the unconstrained iteration on request
ip_cli_check(arap_no_injective NO_WORSE
             ARGS ${_ip_cli_mesh} --energy arap --no-injective --compare-baseline --quiet)
ip_cli_check(arap_flip_every
             ARGS ${_ip_cli_mesh} --energy arap --flip-every 5 --max-outer 50 --quiet)
ip_cli_check(symmetric-dirichlet_first_flip_decrease NO_WORSE
             ARGS ${_ip_cli_mesh} --flip-every 1 --first-flip-decrease 0.1 --compare-baseline
                  --quiet)
ip_cli_check(harmonic_init_input NO_WORSE
             ARGS ${_ip_cli_mesh} --energy harmonic --init input --compare-baseline --quiet)
# mollified degenerate and needle meshes, every energy with flips: status ok,
# strict JSON, no NaN in uv.obj / intrinsic_lengths.txt, the subdivision's 3D
# area equal to the input area, inverted counts as the evaluator's
foreach(energy harmonic conformal symmetric-dirichlet arap)
  foreach(stem zero_length_edge_grid collinear_face_grid needle_grid)
    ip_cli_check(mollified_${stem}_${energy} MOLLIFIED
                 ARGS ${CMAKE_CURRENT_LIST_DIR}/data/degenerate/${stem}.off --energy ${energy}
                      --quiet)
  endforeach()
endforeach()
ip_cli_check(arap_init_delaunay
             ARGS ${_ip_cli_mesh} --energy arap --init delaunay --max-iterations 200
                  --tolerance 1e-8 --quiet)


# Stop, time limit, signals and batch guarantees (check_cli_stop.py): a tiny
# --time-limit stops with exit 4 and a valid result; outputs of an earlier
# run are removed before a failing run; no temporary file is left; SIGINT
# and SIGTERM, sent once the tool reports progress, stop it the same way.
foreach(check time_limit stale no_temp sigint)
  set(mesh ${_ip_cli_mesh})
  if(check STREQUAL "sigint")
    # long enough that its progress line (after 1 s) comes well before its end
    set(mesh ${CMAKE_CURRENT_LIST_DIR}/data/closed/cgal_bear.off)
  endif()
  add_test(NAME cli_stop_${check}
           COMMAND ${_ip_cli_python} ${CMAKE_CURRENT_LIST_DIR}/check_cli_stop.py
                   --tool $<TARGET_FILE:intrinsic_parameterize> --evaluator ${_ip_cli_uv_energy}
                   --mesh ${mesh} --bad ${_ip_cli_bad}/invalid_face_index.off
                   --output ${_ip_cli_out}/stop_${check} ${check})
  set_tests_properties(cli_stop_${check} PROPERTIES LABELS "cli")
endforeach()
