#include "apps/VehicleProblem.h"

#include <terraplan/maps/TextEscape.h>
#include <terraplan/objectives/VehiclePathScore.h>
#include <terraplan/objectives/VehicleRoadObjective.h>
#include <terraplan/objectives/VehicleSlopeObjective.h>
#include <terraplan/state_spaces/RasterProblem.h>
#include <terraplan/state_spaces/VehicleSpaceInformation.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>
#include <terraplan/state_spaces/VehicleValidityChecker.h>

#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

void terraplan::apps::wireVehicleProblem(Problem &p, const std::string &cost, const objectives::SlopeParams &slope)
{
    const std::string problem = state_spaces::vehicleProblem(p.vehicle);
    if (!problem.empty())
        throw std::invalid_argument("vehicle " + p.vehicle.name + ": " + problem);
    if (!p.dem && cost == "paper")
        throw std::invalid_argument("--cost paper is the paper's step model for a point robot; a vehicle (" +
                                    p.vehicle.name + ") is planned with the exact line integral (--cost exact)");
    if (!p.dem)
    {
        p.si = state_spaces::makeVehicleSpaceInformation(p.roads, p.vehicle);
        p.objective = objectives::makeVehicleRoadObjective(p.si, p.roads);
        return;
    }
    objectives::SlopeParams params = slope;
    params.maxGrade = std::min(params.maxGrade, p.vehicle.maxGrade);
    p.vehicle.maxGrade = params.maxGrade;
    p.si = state_spaces::makeVehicleSpaceInformation(p.roads, p.vehicle, p.dem);
    p.objective = objectives::makeVehicleSlopeObjective(p.si, p.roads, p.dem, params);
}

void terraplan::apps::checkQueryHeading(const state_spaces::VehicleModel &vehicle, const QueryPose &pose,
                                        const std::string &what, const std::string &text)
{
    const std::string query = what + " '" + maps::escapeText(text) + "'";
    if (pose.headingDegrees && vehicle.isPoint())
        throw std::invalid_argument(query +
                                    ": a heading is for a vehicle (--vehicle car or --vehicle FILE); the point "
                                    "robot takes X,Y");
    if (!pose.headingDegrees && !vehicle.isPoint())
        throw std::invalid_argument(query + ": the " + vehicle.name +
                                    " needs a heading: X,Y,HEADING [deg] (0 = east, 90 = north, counter-clockwise)");
}

void terraplan::apps::checkQueryPose(const Problem &problem, const QueryPose &pose, const std::string &what,
                                     const std::string &text)
{
    checkQueryHeading(problem.vehicle, pose, what, text);
    if (!problem.forVehicle())
    {
        checkPoint(problem, pose.point, what);
        return;
    }
    const auto *checker = state_spaces::vehicleValidityCheckerOf(*problem.si);
    if (!checker)
        throw std::logic_error("checkQueryPose: the vehicle problem has no VehicleValidityChecker");
    ompl::base::ScopedState<> s(problem.si);
    state_spaces::VehicleSpace::setPose(s.get(), pose.point[0], pose.point[1], headingRadians(*pose.headingDegrees));
    const auto report = checker->collisionReport(s.get());
    if (!report.collides())
        return;
    throw std::invalid_argument(what + " '" + maps::escapeText(text) + "'" + ": the " + problem.vehicle.name +
                                "'s footprint " + state_spaces::collisionText(report) + " on " +
                                problem.roads->source());
}

ompl::base::ProblemDefinitionPtr terraplan::apps::makeQueryProblem(const Problem &problem, const QueryPose &start,
                                                                   const QueryPose &goal)
{
    if (!problem.forVehicle())
        return state_spaces::makeRasterProblem(problem.si, start.point[0], start.point[1], goal.point[0], goal.point[1],
                                               problem.objective);
    auto pdef = std::make_shared<ompl::base::ProblemDefinition>(problem.si);
    ompl::base::ScopedState<> s(problem.si), g(problem.si);
    state_spaces::VehicleSpace::setPose(s.get(), start.point[0], start.point[1],
                                        headingRadians(start.headingDegrees.value_or(0.0)));
    state_spaces::VehicleSpace::setPose(g.get(), goal.point[0], goal.point[1],
                                        headingRadians(goal.headingDegrees.value_or(0.0)));
    pdef->setStartAndGoalStates(s, g);
    pdef->setOptimizationObjective(problem.objective);
    return pdef;
}

bool terraplan::apps::plansForPointOnly(const std::string &type)
{
    return type == "GridDijkstra" || type == "GridAStar" || type == "GridAnyAngle" || type == "NIACO";
}

std::string terraplan::apps::pointPlannerRefusal(const std::string &type, const std::string &vehicle)
{
    return type +
           " plans for a point robot on the 2D lattice; use --vehicle point, or an OMPL planner (e.g. "
           "RRTstar, BITstar) for the " +
           vehicle;
}

std::string terraplan::apps::vehiclePlannerRefusal(const std::string &type, const state_spaces::VehicleModel &vehicle)
{
    if (vehicle.isPoint())
        return type == "LatticeSE2" ? "LatticeSE2 plans for a vehicle in SE(2) (headings and turning radius); give "
                                      "--vehicle car or a vehicle file, or use GridAStar for the point robot"
                                    : std::string();
    if (plansForPointOnly(type))
        return pointPlannerRefusal(type, vehicle.name);
    // OMPL 1.5.2's planners that never return on the vehicle spaces (measured: no crash guard
    // can stop a planner that ignores its termination condition, Ctrl-C included).
    if (type == "AITstar")
        return "OMPL 1.5.2's AITstar does not stop at its time limit on a vehicle's SE(2) space (it ran minutes "
               "past a 0.3 s limit and ignored Ctrl-C); use BITstar, InformedRRTstar or RRTstar for the " +
               vehicle.name;
    if (!vehicle.reverse && (type == "BITstar" || type == "ABITstar"))
        return "OMPL 1.5.2's " + type +
               " does not stop at its time limit on a forward-only vehicle's Dubins space (it ran 10 minutes past "
               "a 0.5 s limit); use RRTstar or InformedRRTstar for the " +
               vehicle.name + ", or let it reverse";
    if (!vehicle.reverse && type == "LBTRRT")
        return "OMPL 1.5.2's LBTRRT aborts the process on a forward-only vehicle's Dubins space (an assertion of "
               "its graph: it needs a symmetric distance); use RRTstar or InformedRRTstar for the " +
               vehicle.name + ", or let it reverse";
    return {};
}

std::string terraplan::apps::defaultPlanner(const Problem &problem)
{
    return problem.forVehicle() ? "RRTstar" : "GridAStar";
}

terraplan::apps::VehicleScore terraplan::apps::scoreVehicle(const Problem &problem,
                                                            const ompl::geometric::PathGeometric &path)
{
    const auto *space = state_spaces::vehicleSpaceOf(problem.si->getStateSpace().get());
    if (!space)
        throw std::logic_error("scoreVehicle: not a vehicle problem");
    VehicleScore v;
    const auto score = objectives::scoreVehiclePath(problem.si, problem.objective, path);
    v.cost = score.cost;
    v.lengthMetres = score.length;
    v.cusps = score.cusps;
    v.states = vehiclePathStates(*space, path);
    v.track = vehicleTrack(*space, path);
    return v;
}

terraplan::apps::DrawnPath terraplan::apps::vehicleDrawnPath(const Problem &problem, const VehicleScore &score,
                                                             const std::array<int, 3> &bgr, const std::string &label)
{
    DrawnPath drawn{trackPoints(score.track), bgr, label, {}, {}};
    const auto *space = state_spaces::vehicleSpaceOf(problem.si->getStateSpace().get());
    if (!space || score.track.empty())
        return drawn;
    const auto &frame = space->frame();
    const auto outline = [&](const TrackSample &t)
    { drawn.outlines.push_back(footprintOutline(problem.vehicle, frame, t.point[0], t.point[1], t.yaw)); };
    const double every = std::max(problem.vehicle.length, 1e-9);  // [m]
    double since = 0.0;
    outline(score.track.front());
    for (std::size_t i = 0; i < score.track.size(); ++i)
    {
        const auto &t = score.track[i];
        drawn.reverse.push_back(t.reverse);
        if (i == 0)
            continue;
        const auto &a = score.track[i - 1].point;
        since += frame.cell.length(t.point[0] - a[0], t.point[1] - a[1]);
        if (since >= every && i + 1 < score.track.size())
        {
            outline(t);
            since = 0.0;
        }
    }
    outline(score.track.back());
    return drawn;
}

std::string terraplan::apps::vehicleText(const state_spaces::VehicleModel &vehicle)
{
    if (vehicle.isPoint())
        return vehicle.name + " (a point that turns on the spot)";
    std::ostringstream s;
    s << std::setprecision(6) << vehicle.name << " (" << vehicle.length << " x " << vehicle.width
      << " m, turning radius " << vehicle.turningRadius << " m, ";
    if (vehicle.reverse)
        s << "reverses at cost x" << vehicle.reverseFactor;
    else
        s << "forward only";
    if (std::isfinite(vehicle.maxGrade))
        s << ", max grade " << vehicle.maxGrade;
    if (std::isfinite(vehicle.maxRoll))
        s << ", max roll " << vehicle.maxRoll;
    s << ")";
    return s.str();
}
