#ifndef TERRAPLAN_APPS_VEHICLE_PROBLEM_H
#define TERRAPLAN_APPS_VEHICLE_PROBLEM_H

#include "apps/PathImage.h"
#include "apps/PointText.h"
#include "apps/Problem.h"
#include "apps/VehicleTrack.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief Wires \e p (its roads, and its DEM on terrain, already loaded and aligned) for
            \e p.vehicle, not the point: the vehicle's SE(2) space information
            (state_spaces::makeVehicleSpaceInformation, FCL footprint) and its objective (the road
            line integral along the curve, or the weighted slope with a DEM). On a 2D map the cost
            is exact only (the paper's step model is for points: --cost paper is refused); on
            terrain the grade limit is the smaller of the vehicle's max_grade and \e slope.maxGrade. */
        void wireVehicleProblem(Problem &p, const std::string &cost, const objectives::SlopeParams &slope);

        /** \brief Throws std::invalid_argument for a heading given to the point robot (naming
            --vehicle) or a vehicle's query without one; \e what names the query ("start") and \e text
            is the query as given. Needs no map. */
        void checkQueryHeading(const state_spaces::VehicleModel &vehicle, const QueryPose &pose,
                               const std::string &what, const std::string &text);

        /** \brief Throws std::invalid_argument when \e pose does not suit \e problem: a heading
            for the point robot (naming --vehicle), no heading for a vehicle, the point outside the
            map or on a blocked cell (the point), or a footprint that overlaps blocked cells or
            leaves the map (a vehicle: how many cells and by how much). \e what names the query
            ("start") and \e text is the query as given. */
        void checkQueryPose(const Problem &problem, const QueryPose &pose, const std::string &what,
                            const std::string &text);

        /** \brief The problem definition of one query: 2D states for the point, SE(2) states
            (heading in radians) for a vehicle; the problem's objective. */
        ompl::base::ProblemDefinitionPtr makeQueryProblem(const Problem &problem, const QueryPose &start,
                                                          const QueryPose &goal);

        /** \brief Whether the planner type plans for a point robot on the 2D lattice only
            (GridDijkstra, GridAStar, NIACO). */
        bool plansForPointOnly(const std::string &type);

        /** \brief The one line saying that \e type plans for a point, naming \e vehicle's name. */
        std::string pointPlannerRefusal(const std::string &type, const std::string &vehicle);

        /** \brief Empty when \e type may plan for \e vehicle, else the one line saying why not:
            LatticeSE2 plans for vehicles only (refused for the point), the grid planners plan for
            points (pointPlannerRefusal), OMPL 1.5.2's AITstar never
            stops on the vehicle spaces, its BITstar and ABITstar never stop and its LBTRRT aborts on
            a forward-only (Dubins) vehicle. */
        std::string vehiclePlannerRefusal(const std::string &type, const state_spaces::VehicleModel &vehicle);

        /** \brief The default planner of `plan`: GridAStar for the point, RRTstar for a vehicle. */
        std::string defaultPlanner(const Problem &problem);

        /** \brief What plan and bench report of a vehicle path. */
        struct VehicleScore
        {
            double cost{0.0};                      ///< the objective's [weight x m]
            double lengthMetres{0.0};              ///< travelled by the reference point [m]
            std::size_t cusps{0};                  ///< changes of direction
            std::vector<VehiclePathState> states;  ///< the path's states, heading and direction
            std::vector<TrackSample> track;        ///< the driven curve, every 0.5 m at most
        };

        /** \brief The score, states and driven curve of \e path, a solution on \e problem's
            vehicle space. */
        VehicleScore scoreVehicle(const Problem &problem, const ompl::geometric::PathGeometric &path);

        /** \brief A vehicle path as the pictures draw it: the driven curve (reversing samples
            flagged), the footprint outline about once per vehicle length along it and at both ends. */
        DrawnPath vehicleDrawnPath(const Problem &problem, const VehicleScore &score, const std::array<int, 3> &bgr,
                                   const std::string &label);

        /** \brief The vehicle's parameters as text: "car (4.5 x 1.8 m, turning radius 5 m,
            reverse x2)". */
        std::string vehicleText(const state_spaces::VehicleModel &vehicle);
    }  // namespace apps
}  // namespace terraplan

#endif
