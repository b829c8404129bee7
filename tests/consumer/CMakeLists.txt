# A separate OMPL program built against the installed terraplan package (see
# run_consumer_test.cmake): find_package(terraplan) and link terraplan::terraplan, nothing else.
cmake_minimum_required(VERSION 3.16)
project(terraplan_consumer LANGUAGES CXX)

find_package(terraplan REQUIRED)
message(STATUS "terraplan package: ${terraplan_DIR}")

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE terraplan::terraplan)
# The consumer's own headers, among them a maps/Types.h: it must not collide with terraplan's.
target_include_directories(consumer BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
