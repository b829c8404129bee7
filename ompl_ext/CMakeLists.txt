# terraplan::ompl_ext — new ompl::base::Planner subclasses and the planner registry.
terraplan_library(ompl_ext
  SOURCES
    src/BenchmarkGlue.cpp
    src/BenchmarkLog.cpp
    src/GridAStar.cpp
    src/GridDijkstra.cpp
    src/GridPlanner.cpp
    src/GuardedPlanner.cpp
    src/LatticeQuery.cpp
    src/NIACO.cpp
    src/PathSimplification.cpp
    src/PlannerRegistry.cpp
    src/SolutionPlannerData.cpp
    src/StatusReason.cpp
  HEADERS
    BenchmarkGlue.h
    BenchmarkLog.h
    GridAStar.h
    GridDijkstra.h
    GridPlanner.h
    GuardedPlanner.h
    NIACO.h
    PathSimplification.h
    PlannerRegistry.h
    StatusReason.h
  PUBLIC_DEPS terraplan_objectives terraplan_ompl)
