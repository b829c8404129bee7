# cmake -DSOURCE_DIR=<terraplan source> -DBINARY_DIR=<terraplan build> -P run_consumer_test.cmake
#
# Installs the build tree into a fresh prefix under BINARY_DIR, configures and builds
# tests/consumer against it with CMAKE_PREFIX_PATH=<prefix> and runs the program. Any failure
# is a FATAL_ERROR with the output.
#
# Run time: nothing runs with LD_LIBRARY_PATH (it is unset, so the build tree cannot stand in
# for the install). The installed libraries and bin/terraplan find each other through their
# RUNPATH $ORIGIN;$ORIGIN/../<libdir>, so the install works from any prefix; the consumer
# finds them through the RUNPATH CMake gives it, which lists <prefix>/<libdir>.
cmake_minimum_required(VERSION 3.16)

if(NOT SOURCE_DIR OR NOT BINARY_DIR)
  message(FATAL_ERROR "usage: cmake -DSOURCE_DIR=<source> -DBINARY_DIR=<build> -P run_consumer_test.cmake")
endif()

set(work ${BINARY_DIR}/consumer-test)
set(prefix ${work}/prefix)
set(build ${work}/build)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work})

# step(<what> <command>...): run a command without LD_LIBRARY_PATH; FATAL_ERROR with its output
# unless it succeeds. Its stdout is left in step_output.
function(step what)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "${what} failed (${rc}):\n${cmd}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("install" ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix})

# The layout find_package and the #includes rely on.
file(GLOB_RECURSE config ${prefix}/*/terraplanConfig.cmake)
file(GLOB_RECURSE maps_lib ${prefix}/*/libterraplan_maps.so)
foreach(f include/terraplan/ompl_ext/GridAStar.h include/terraplan/objectives/RoadCostObjective.h
          include/terraplan/state_spaces/RoadSpace.h include/terraplan/maps/RoadMap.h
          include/terraplan/imagery/SurfaceRules.h bin/terraplan)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install: ${prefix}/${f} is missing")
  endif()
endforeach()
if(NOT config OR NOT maps_lib)
  message(FATAL_ERROR "install: no terraplanConfig.cmake or libterraplan_maps.so under ${prefix}")
endif()
get_filename_component(libdir ${maps_lib} DIRECTORY)

# Relocatable: the exported targets name no absolute library path of this machine (OMPL comes
# from find_dependency in the package config) and no include directory but <prefix>/include.
get_filename_component(cfgdir ${config} DIRECTORY)
file(GLOB targets_files ${cfgdir}/terraplanTargets*.cmake)
foreach(f ${targets_files})
  file(STRINGS ${f} links REGEX "INTERFACE_LINK_LIBRARIES|INTERFACE_INCLUDE_DIRECTORIES")
  foreach(line ${links})
    if(line MATCHES "\"/|;/|/usr/lib|\\.so|include/terraplan")
      message(FATAL_ERROR "install: ${f} is not relocatable:\n${line}")
    endif()
  endforeach()
endforeach()
if(NOT targets_files)
  message(FATAL_ERROR "install: no terraplanTargets*.cmake in ${cfgdir}")
endif()

step("configure consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${build}
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
# It must have found this install, not another one.
file(STRINGS ${build}/CMakeCache.txt found REGEX "^terraplan_DIR:")
string(FIND "${found}" "${prefix}/" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "configure consumer: found ${found}, not the package installed in ${prefix}")
endif()

step("build consumer" ${CMAKE_COMMAND} --build ${build})

find_program(consumer NAMES consumer PATHS ${build} NO_DEFAULT_PATH)
if(NOT consumer)
  message(FATAL_ERROR "build consumer: no consumer program in ${build}")
endif()

# Every terraplan library the program loads comes from the install.
find_program(LDD ldd)
if(LDD)
  step("ldd consumer" ${LDD} ${consumer})
  string(REGEX MATCHALL "libterraplan_[a-z_]+\\.so[^\n]*" loaded "${step_output}")
  if(NOT loaded)
    message(FATAL_ERROR "ldd consumer: no terraplan library listed:\n${step_output}")
  endif()
  foreach(line ${loaded})
    string(FIND "${line}" "=> ${libdir}/" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "ldd consumer: ${line} (expected from ${libdir}):\n${step_output}")
    endif()
  endforeach()
endif()

step("run consumer" ${consumer})
message(STATUS "${step_output}")

# The installed command line runs too, from this prefix, through its relative RUNPATH.
step("installed terraplan --version" ${prefix}/bin/terraplan --version)
if(NOT step_output MATCHES "^terraplan [0-9]+\\.[0-9]+\\.[0-9]+\nOMPL 1\\.[0-9.]+\nGDAL [0-9.]+.*\nOpenCV [0-9.]+")
  message(FATAL_ERROR "installed terraplan --version: unexpected output:\n${step_output}")
endif()
step("run installed terraplan" ${prefix}/bin/terraplan plan
     --list-planners)
if(NOT step_output MATCHES "GridAStar\n" OR NOT step_output MATCHES "RRTstar\n")
  message(FATAL_ERROR "run installed terraplan: planner list lacks GridAStar or RRTstar:\n${step_output}")
endif()

# The installed bench finds its summary plot script (share/terraplan/plot_summary.py, located
# from the executable) and makes summary.png: a tiny bench, one planner, one run.
if(EXISTS /usr/bin/python3 AND NOT EXISTS ${prefix}/share/terraplan/plot_summary.py)
  message(FATAL_ERROR "install: ${prefix}/share/terraplan/plot_summary.py is missing")
endif()
find_program(OMPL_STATISTICS ompl_benchmark_statistics)
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE no_matplotlib OUTPUT_QUIET ERROR_QUIET)
if(OMPL_STATISTICS AND no_matplotlib EQUAL 0)
  file(WRITE ${work}/tiny.cfg "[problem]\nmap = ${SOURCE_DIR}/maps/data/demo_roads.png\n"
             "legend = ${SOURCE_DIR}/maps/data/demo_roads.legend\n[query.q]\nstart = 8,30\ngoal = 190,30\n"
             "[benchmark]\ntime_limit = 5\nrun_count = 1\n[planner.GridAStar]\n")
  step("installed terraplan bench with plots" ${prefix}/bin/terraplan bench ${work}/tiny.cfg --output ${work}/bench)
  if(NOT EXISTS ${work}/bench/summary.png OR NOT step_output MATCHES "summary.png")
    message(FATAL_ERROR "installed terraplan bench: no summary.png in ${work}/bench:\n${step_output}")
  endif()
else()
  message(STATUS "installed terraplan bench with plots: skipped (no ompl_benchmark_statistics or matplotlib)")
endif()
