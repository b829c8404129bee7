# Fuzzing (issue 10): one entry function per input reader, in FuzzEntries.cpp. The same entries
# are called by the libFuzzer targets (TERRAPLAN_FUZZ=ON, clang) and by the GoogleTest replay of
# the checked-in corpus and regressions (tests/CMakeLists.txt: test_fuzz_replay, any compiler).
# The app readers are compiled from apps/ (the command line is an executable, not a library).
add_library(terraplan_fuzz_entries STATIC
  FuzzEntries.cpp
  ${PROJECT_SOURCE_DIR}/apps/BenchConfig.cpp
  ${PROJECT_SOURCE_DIR}/apps/BenchRunKeys.cpp
  ${PROJECT_SOURCE_DIR}/apps/CommandLine.cpp
  ${PROJECT_SOURCE_DIR}/apps/IniFile.cpp
  ${PROJECT_SOURCE_DIR}/apps/MapInput.cpp
  ${PROJECT_SOURCE_DIR}/apps/OmplAppConfig.cpp
  ${PROJECT_SOURCE_DIR}/apps/Phase.cpp
  ${PROJECT_SOURCE_DIR}/apps/Problem.cpp
  ${PROJECT_SOURCE_DIR}/apps/PointText.cpp
  ${PROJECT_SOURCE_DIR}/apps/ProblemKeys.cpp
  ${PROJECT_SOURCE_DIR}/apps/VehicleFile.cpp
  ${PROJECT_SOURCE_DIR}/apps/VehicleProblem.cpp
  ${PROJECT_SOURCE_DIR}/apps/VehicleTrack.cpp
  ${PROJECT_SOURCE_DIR}/apps/WarpInput.cpp)
target_include_directories(terraplan_fuzz_entries PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terraplan_fuzz_entries PUBLIC terraplan PRIVATE GDAL::GDAL)
terraplan_warnings(terraplan_fuzz_entries)

if(TERRAPLAN_FUZZ)
  # One libFuzzer binary per entry: fuzz_<entry>, its seeds in tests/fuzz/<entry>/corpus.
  set(TERRAPLAN_FUZZ_ENTRIES legend bench_config number point colour_map weight_raster mask_map dem)
  set(TERRAPLAN_FUZZ_ENTRIES ${TERRAPLAN_FUZZ_ENTRIES} PARENT_SCOPE)
  add_custom_target(terraplan_fuzz_targets)
  foreach(entry ${TERRAPLAN_FUZZ_ENTRIES})
    add_executable(fuzz_${entry} FuzzTarget.cpp)
    target_compile_definitions(fuzz_${entry} PRIVATE TERRAPLAN_FUZZ_ENTRY="${entry}")
    target_link_libraries(fuzz_${entry} PRIVATE terraplan_fuzz_entries)
    target_link_options(fuzz_${entry} PRIVATE -fsanitize=fuzzer)
    terraplan_warnings(fuzz_${entry})
    add_dependencies(terraplan_fuzz_targets fuzz_${entry})
  endforeach()
endif()
