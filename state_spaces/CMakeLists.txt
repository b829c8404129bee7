# terraplan::state_spaces — where the vehicle may be: raster space, validity, exact motions.
terraplan_library(state_spaces
  SOURCES
    src/DubinsWords.cpp
    src/RasterMotionValidator.cpp
    src/RasterProblem.cpp
    src/RasterProjection.cpp
    src/RasterStateSpace.cpp
    src/RoadSpace.cpp
    src/RoadValidityChecker.cpp
    src/TerrainMotionValidator.cpp
    src/TerrainSpaceInformation.cpp
    src/TerrainStateSpace.cpp
    src/VehicleCollision.cpp
    src/VehicleModel.cpp
    src/VehicleMotionValidator.cpp
    src/VehicleSpaceInformation.cpp
    src/VehicleStateSpace.cpp
    src/VehicleValidityChecker.cpp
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
    VehicleCollision.h
    VehicleCurve.h
    VehicleModel.h
    VehicleMotionValidator.h
    VehicleSpaceInformation.h
    VehicleStateSpace.h
    VehicleValidityChecker.h
  PUBLIC_DEPS terraplan_maps terraplan_ompl
  PRIVATE_DEPS fcl)
