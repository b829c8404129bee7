# terraplan::objectives — what a motion costs, with the lattice view grid planners search.
terraplan_library(objectives
  SOURCES
    src/LatticeView.cpp
    src/PrimitiveCosts.cpp
    src/RoadCost.cpp
    src/RoadCostObjective.cpp
    src/VehicleCurveCost.cpp
    src/VehiclePathScore.cpp
    src/VehicleRoadObjective.cpp
    src/VehicleSlopeObjective.cpp
    src/WeightedSlopeObjective.cpp
  HEADERS
    LatticeView.h
    PrimitiveCosts.h
    RoadCost.h
    RoadCostObjective.h
    SlopeModel.h
    VehicleCurveCost.h
    VehiclePathScore.h
    VehicleRoadObjective.h
    VehicleSlopeObjective.h
    WeightedSlopeObjective.h
  PUBLIC_DEPS terraplan_state_spaces terraplan_maps terraplan_ompl)
