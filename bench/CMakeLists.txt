# Benchmarks print figures; they assert nothing (docs/benchmarks.md).
add_executable(grid_bench grid_bench.cpp)
target_link_libraries(grid_bench PRIVATE terraplan)
target_include_directories(grid_bench PRIVATE ${PROJECT_SOURCE_DIR})
terraplan_warnings(grid_bench)

add_executable(niaco_bench niaco_bench.cpp)
target_link_libraries(niaco_bench PRIVATE terraplan)
target_include_directories(niaco_bench PRIVATE ${PROJECT_SOURCE_DIR})
terraplan_warnings(niaco_bench)

add_executable(simplify_bench simplify_bench.cpp)
target_link_libraries(simplify_bench PRIVATE terraplan)
target_include_directories(simplify_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(simplify_bench PRIVATE TERRAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
terraplan_warnings(simplify_bench)

add_executable(tile_bench tile_bench.cpp)
target_link_libraries(tile_bench PRIVATE terraplan GDAL::GDAL)
target_include_directories(tile_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tile_bench PRIVATE TERRAPLAN_APP="$<TARGET_FILE:terraplan_app>")
terraplan_warnings(tile_bench)

add_executable(vehicle_cost_bench vehicle_cost_bench.cpp)
target_link_libraries(vehicle_cost_bench PRIVATE terraplan)
target_include_directories(vehicle_cost_bench PRIVATE ${PROJECT_SOURCE_DIR})
terraplan_warnings(vehicle_cost_bench)

add_executable(vehicle_collision_bench vehicle_collision_bench.cpp)
target_link_libraries(vehicle_collision_bench PRIVATE terraplan)
target_include_directories(vehicle_collision_bench PRIVATE ${PROJECT_SOURCE_DIR})
terraplan_warnings(vehicle_collision_bench)

add_executable(fcl_ccd_probe fcl_ccd_probe.cpp)
target_link_libraries(fcl_ccd_probe PRIVATE fcl)
terraplan_warnings(fcl_ccd_probe)

add_executable(connectivity_bench connectivity_bench.cpp)
target_link_libraries(connectivity_bench PRIVATE terraplan)
target_include_directories(connectivity_bench PRIVATE ${PROJECT_SOURCE_DIR})
terraplan_warnings(connectivity_bench)

add_executable(anyangle_bench anyangle_bench.cpp)
target_link_libraries(anyangle_bench PRIVATE terraplan)
target_include_directories(anyangle_bench PRIVATE ${PROJECT_SOURCE_DIR})
terraplan_warnings(anyangle_bench)

add_executable(queries_bench queries_bench.cpp)
target_link_libraries(queries_bench PRIVATE terraplan)
target_include_directories(queries_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(queries_bench PRIVATE TERRAPLAN_APP="$<TARGET_FILE:terraplan_app>")
terraplan_warnings(queries_bench)

add_executable(search_report search_report.cpp)
target_link_libraries(search_report PRIVATE terraplan)
target_include_directories(search_report PRIVATE ${PROJECT_SOURCE_DIR})
terraplan_warnings(search_report)

# terraplan weights against a green/white reference map (docs/weights.md's real data check).
add_executable(weights_compare weights_compare.cpp)
target_link_libraries(weights_compare PRIVATE GDAL::GDAL opencv_core opencv_imgproc opencv_imgcodecs)
terraplan_warnings(weights_compare)

# LatticeSE2 against RRT* and BIT* on three car queries of the paper map (docs/benchmarks.md).
add_executable(lattice_bench lattice_bench.cpp)
target_link_libraries(lattice_bench PRIVATE terraplan)
target_include_directories(lattice_bench PRIVATE ${PROJECT_SOURCE_DIR})
terraplan_warnings(lattice_bench)
