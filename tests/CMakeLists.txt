# GoogleTest suites mirroring the source folders. Fixed seeds; no timing assertions.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(terraplan_test_support STATIC support/BruteForce.cpp support/CliRunner.cpp support/JsonReader.cpp
            support/TestRasters.cpp support/TestTerrain.cpp)
target_link_libraries(terraplan_test_support PUBLIC terraplan GTest::gtest PRIVATE GDAL::GDAL)
target_include_directories(terraplan_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(terraplan_test_support PRIVATE
  TERRAPLAN_DEFAULT_PAPER_DIR="${PROJECT_SOURCE_DIR}/../shared/paper")
terraplan_warnings(terraplan_test_support)

function(terraplan_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE terraplan_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TERRAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  terraplan_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

terraplan_test(test_maps
  maps/test_cell_geometry.cpp
  maps/test_large_array.cpp
  maps/test_raster_warp.cpp
  maps/test_grid_traversal.cpp
  maps/test_legend.cpp
  maps/test_load_progress.cpp
  maps/test_road_map.cpp
  maps/test_road_map_io.cpp
  maps/test_clearance.cpp
  maps/test_distance_transform.cpp
  maps/test_elevation_map.cpp
  maps/test_elevation_map_io.cpp
  maps/test_raster_limits.cpp
  maps/test_terrain_pieces.cpp
  maps/test_terrain_roads.cpp
  maps/test_text_escape.cpp
  maps/test_text_file.cpp
  maps/test_text_number.cpp)
target_link_libraries(test_maps PRIVATE GDAL::GDAL)  # test_cell_geometry checks against GDAL's transformations
terraplan_test(test_imagery
  imagery/SyntheticSurfaces.cpp
  imagery/test_image_bands.cpp
  imagery/test_surface_clusters.cpp
  imagery/test_surface_features.cpp
  imagery/test_surface_rules.cpp
  imagery/test_weight_raster.cpp)
target_link_libraries(test_imagery PRIVATE GDAL::GDAL)  # the synthetic scenes are written with GDAL
terraplan_test(test_state_spaces
  state_spaces/test_raster_state_space.cpp
  state_spaces/test_road_validity_checker.cpp
  state_spaces/test_raster_motion_validator.cpp
  state_spaces/test_terrain_state_space.cpp
  state_spaces/test_terrain_motion_validator.cpp
  state_spaces/test_terrain_space_information.cpp
  state_spaces/test_vehicle_state_space.cpp
  state_spaces/test_vehicle_collision.cpp
  state_spaces/test_vehicle_validity_checker.cpp
  state_spaces/test_vehicle_motion_validator.cpp
  state_spaces/test_motion_primitives.cpp)
terraplan_test(test_objectives
  objectives/test_road_cost.cpp
  objectives/test_road_cost_objective.cpp
  objectives/test_slope_model.cpp
  objectives/test_lattice_view.cpp
  objectives/test_lattice_view_long_edges.cpp
  objectives/test_vehicle_curve_cost.cpp
  objectives/test_vehicle_objectives.cpp
  objectives/test_weighted_slope_objective.cpp
  objectives/test_primitive_costs.cpp)
terraplan_test(test_ompl_ext
  ompl_ext/test_benchmark_log.cpp
  ompl_ext/test_grid_vs_brute_force.cpp
  ompl_ext/test_grid_connectivity.cpp
  ompl_ext/test_paper_queries.cpp
  ompl_ext/test_planner_contract.cpp
  ompl_ext/test_grid_planner.cpp
  ompl_ext/test_grid_any_angle.cpp
  ompl_ext/test_grid_astar.cpp
  ompl_ext/test_lattice_problem.cpp
  ompl_ext/test_niaco_parts.cpp
  ompl_ext/test_niaco.cpp
  ompl_ext/test_planner_registry.cpp
  ompl_ext/test_guarded_planner.cpp
  ompl_ext/test_every_planner.cpp
  ompl_ext/test_terrain_planning.cpp
  ompl_ext/test_vehicle_planning.cpp
  ompl_ext/test_lattice_se2.cpp
  ompl_ext/search/SearchLattices.cpp
  ompl_ext/search/test_grid_search.cpp
  ompl_ext/search/test_dijkstra_queue.cpp
  ompl_ext/search/test_astar_queue.cpp
  ompl_ext/search/test_bucket_queue.cpp
  ompl_ext/search/test_binary_heap_queue.cpp
  ompl_ext/search/test_cost_field.cpp
  ompl_ext/search/test_landmarks.cpp
  ompl_ext/search/test_bidirectional.cpp
  ompl_ext/test_path_simplification.cpp
  ompl_ext/test_life_cycle.cpp
  ompl_ext/test_planner_figures.cpp
  ompl_ext/test_cost_to_go_field.cpp
  ompl_ext/lattice/test_lower_bound_field.cpp
  ompl_ext/lattice/test_lattice_heuristic.cpp)

# The command line, run as a user runs it.
terraplan_test(test_apps apps/test_plan_cli.cpp apps/test_bench_cli.cpp apps/test_limits_cli.cpp
               apps/test_planners_cli.cpp apps/test_messages_cli.cpp apps/test_command_line.cpp
               apps/test_reproducible_cli.cpp
               apps/test_bench_dialect_cli.cpp
               apps/test_plan_figures_cli.cpp
               apps/test_ini_file.cpp
               apps/test_problem_keys.cpp
               apps/test_warp_input_cli.cpp
               apps/test_path_file.cpp
               apps/test_vehicle_file.cpp
               apps/test_vehicle_cli.cpp
               apps/test_queries_cli.cpp
               apps/test_query_file.cpp
               apps/test_weights_cli.cpp imagery/SyntheticSurfaces.cpp
               apps/test_child_process.cpp
               ${PROJECT_SOURCE_DIR}/apps/AtomicFile.cpp
               ${PROJECT_SOURCE_DIR}/apps/ChildProcess.cpp
               ${PROJECT_SOURCE_DIR}/apps/Interrupt.cpp
               ${PROJECT_SOURCE_DIR}/apps/RunTransfer.cpp
               ${PROJECT_SOURCE_DIR}/apps/PathFile.cpp
               ${PROJECT_SOURCE_DIR}/apps/CommandLine.cpp
               ${PROJECT_SOURCE_DIR}/apps/IniFile.cpp
               ${PROJECT_SOURCE_DIR}/apps/PointText.cpp
               ${PROJECT_SOURCE_DIR}/apps/QueryFile.cpp
               ${PROJECT_SOURCE_DIR}/apps/ProblemKeys.cpp
               ${PROJECT_SOURCE_DIR}/apps/RunLimits.cpp
               ${PROJECT_SOURCE_DIR}/apps/VehicleFile.cpp
               ${PROJECT_SOURCE_DIR}/apps/WarpInput.cpp)
target_compile_definitions(test_apps PRIVATE TERRAPLAN_BINARY="$<TARGET_FILE:terraplan_app>")
target_link_libraries(test_apps PRIVATE GDAL::GDAL)
add_dependencies(test_apps terraplan_app)

# The fuzz targets' seed corpus and regressions, replayed through the same entry functions
# (tests/fuzz; the libFuzzer targets themselves need TERRAPLAN_FUZZ=ON and clang).
add_subdirectory(fuzz)
terraplan_test(test_fuzz_replay fuzz/test_fuzz_replay.cpp)
target_link_libraries(test_fuzz_replay PRIVATE terraplan_fuzz_entries)

# Another OMPL program builds against the installed package.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install.consumer PROPERTIES TIMEOUT 600)

# Scale-out: bench --shard auto, terraplan merge, and a real single-node Slurm running
# scripts/slurm/*.sbatch (skipped where Slurm cannot start).
terraplan_test(test_slurm apps/test_merge_cli.cpp apps/test_slurm.cpp)
target_compile_definitions(test_slurm PRIVATE TERRAPLAN_BINARY="$<TARGET_FILE:terraplan_app>")
add_dependencies(test_slurm terraplan_app)
