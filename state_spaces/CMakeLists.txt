# terraplan::state_spaces — where the vehicle may be: raster space, validity, exact motions.
terraplan_library(state_spaces
  SOURCES
    src/RasterMotionValidator.cpp
    src/RasterProblem.cpp
    src/RasterProjection.cpp
    src/RasterStateSpace.cpp
    src/RoadSpace.cpp
    src/RoadValidityChecker.cpp
    src/TerrainMotionValidator.cpp
    src/TerrainSpaceInformation.cpp
    src/TerrainStateSpace.cpp
    src/VehicleModel.cpp
    src/VehicleStateSpace.cpp
  HEADERS
    RasterMotionValidator.h
    RasterProblem.h
    RasterProjection.h
    RasterStateSpace.h
    RoadSpace.h
    RoadValidityChecker.h
    TerrainMotionValidator.h
    TerrainSpaceInformation.h
    TerrainStateSpace.h
    VehicleCurve.h
    VehicleModel.h
    VehicleStateSpace.h
  PUBLIC_DEPS terraplan_maps terraplan_ompl
  PRIVATE_DEPS fcl)
