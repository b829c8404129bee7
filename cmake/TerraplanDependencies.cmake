# Third-party dependencies, all from Debian packages (see scripts/debian-packages.txt).

# OMPL 1.5.2's config gives variables only, no imported target: wrap them in one
# INTERFACE target that is exported with ours.
find_package(ompl REQUIRED)
if(NOT TARGET terraplan_ompl)
  add_library(terraplan_ompl INTERFACE)
  target_include_directories(terraplan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(terraplan_ompl INTERFACE ${OMPL_LIBRARIES})
endif()

find_package(GDAL REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
# FCL 0.7 (libfcl-dev): the vehicles' footprint collision, distance and swept motions; used inside
# state_spaces' sources only (no public header includes it).
find_package(fcl REQUIRED)
