#ifndef TERRAPLAN_APPS_PROBLEM_H
#define TERRAPLAN_APPS_PROBLEM_H

#include "apps/MapInput.h"
#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/ElevationMapIO.h>
#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/RoadCost.h>
#include <terraplan/objectives/SlopeModel.h>
#include <terraplan/state_spaces/VehicleModel.h>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>

#include <array>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief What the command line says to plan on. */
        struct ProblemSpec
        {
            MapInput map;                   ///< the road map (2D), or the roads over the DEM
            std::string dem;                ///< --dem: empty for a 2D road map
            maps::DemOptions demOptions;    ///< --z-scale, --z-offset (cell size from --cell-size)
            objectives::SlopeParams slope;  ///< --k-up, --k-down, --max-grade
            std::string cost;               ///< exact | paper (2D), slope (terrain); empty = default
            std::string warp;               ///< --warp: "utm" warps every raster to UTM first (apps/WarpInput.h)
            std::string vehicleSource;      ///< --vehicle / vehicle =: car, point or a file; empty: not given
            /** \brief The vehicle planned for (apps/VehicleFile.h): the point unless --vehicle, bench's
                vehicle = or its [vehicle] section says otherwise. */
            state_spaces::VehicleModel vehicle{state_spaces::pointVehicle()};
        };

        /** \brief A planning problem wired for OMPL: map(s), space information and objective. */
        struct Problem
        {
            maps::RoadMapPtr roads;       ///< planned on (terrain: road cells with DEM data)
            maps::ElevationMapPtr dem;    ///< null on a 2D road map
            maps::RoadMapPtr givenRoads;  ///< terrain: the roads as given, before cells without DEM data were blocked
            ompl::base::SpaceInformationPtr si;
            ompl::base::OptimizationObjectivePtr objective;
            std::string model;  ///< "exact", "paper" or "slope"
            std::string note;   ///< e.g. that the DEM was resampled; empty if nothing to say
            /** \brief The vehicle planned for: the point (the 2D raster spaces, as before vehicles),
                or a vehicle on its SE(2) space (state_spaces::makeVehicleSpaceInformation). On
                terrain its maxGrade is the smaller of the vehicle's and --max-grade. */
            state_spaces::VehicleModel vehicle{state_spaces::pointVehicle()};

            /** \brief Whether the problem is a vehicle's (SE(2) states), not the point's. */
            bool forVehicle() const { return !vehicle.isPoint(); }

            /** \brief A path's score: \e exact holds the main cost (line integral in 2D, weighted
                slope on terrain), \e paper the paper step model over the road map. */
            objectives::PathScore score(const std::vector<std::array<double, 2>> &points) const;
            /** \brief What \e score().exact means, for people. */
            std::string costDescription() const;
        };

        /** \brief Load and wire everything; throws std::exception with a clear message. */
        Problem buildProblem(const ProblemSpec &spec);

        /** \brief Throws std::invalid_argument when \e p is outside the map, on a blocked road
            cell, or (terrain) on a cell the DEM has no elevation for, naming \e what (e.g.
            "start") and the file to blame. */
        void checkPoint(const Problem &problem, const std::array<double, 2> &p, const std::string &what);
    }  // namespace apps
}  // namespace terraplan

#endif
