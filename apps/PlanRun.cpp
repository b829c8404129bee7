#include "apps/PlanRun.h"

#include "apps/Interrupt.h"
#include "apps/Iterations.h"
#include "apps/PathFile.h"
#include "apps/PathImage.h"
#include "apps/RunLimits.h"
#include <terraplan/maps/ElevationMap.h>
#include <terraplan/ompl_ext/StatusReason.h>

#include <ompl/geometric/PathGeometric.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace terraplan
{
    namespace apps
    {
        std::string jsonString(const std::string &v);
        std::string jsonNumber(double v);
    }  // namespace apps
}  // namespace terraplan

namespace
{
    using namespace terraplan;
    using namespace terraplan::apps;

    std::string optionalText(const std::optional<std::uint64_t> &v, const char *none)
    {
        return v ? std::to_string(*v) : none;
    }

    /** The vehicle as a JSON object. */
    std::string vehicleJson(const state_spaces::VehicleModel &v)
    {
        std::ostringstream s;
        s << "{\"name\": " << jsonString(v.name) << ", \"length_m\": " << jsonNumber(v.length)
          << ", \"width_m\": " << jsonNumber(v.width) << ", \"turning_radius_m\": " << jsonNumber(v.turningRadius)
          << ", \"reverse\": " << (v.reverse ? "true" : "false")
          << ", \"reverse_factor\": " << jsonNumber(v.reverseFactor) << ", \"max_grade\": " << jsonNumber(v.maxGrade)
          << ", \"max_roll\": " << jsonNumber(v.maxRoll) << ", \"footprint\": [";
        for (std::size_t i = 0; i < v.footprint.size(); ++i)
            s << (i ? ", " : "") << "[" << jsonNumber(v.footprint[i][0]) << ", " << jsonNumber(v.footprint[i][1])
              << "]";
        s << "]}";
        return s.str();
    }

}  // namespace

namespace terraplan
{
    namespace apps
    {
        /** A number for the text output: finite values with 10 significant digits, others as null. */
        std::string numberText(double v)
        {
            if (!std::isfinite(v))
                return "null";
            std::ostringstream s;
            s << std::setprecision(10) << v;
            return s.str();
        }

        /** A number as JSON: finite values in the shortest text that reads back as the same double
            (at most 17 significant digits), others as null. */
        std::string jsonNumber(double v)
        {
            if (!std::isfinite(v))
                return "null";
            char text[32];
            const auto end = std::to_chars(text, text + sizeof(text), v).ptr;
            return std::string(text, end);
        }

        std::string jsonString(const std::string &v)
        {
            std::string out = "\"";
            for (char c : v)
            {
                const auto u = static_cast<unsigned char>(c);
                if (c == '"' || c == '\\')
                    out += '\\';
                if (u < 0x20)
                {
                    const char *hex = "0123456789abcdef";
                    out += std::string("\\u00") + hex[u >> 4] + hex[u & 15];
                    continue;
                }
                out += c;
            }
            return out + "\"";
        }

        /** What one solve() gave: its status, its time and the planner's own figures. */

        /** Solves with the time, iteration and interrupt limits of \e o, timing solve() alone. */
        SolveRun timedSolve(const PlanOptions &o, ompl::base::Planner &planner)
        {
            const std::size_t heapBefore = ompl_ext::heapInUse();
            const auto t0 = std::chrono::steady_clock::now();
            // A time-checking termination condition (solve(double) adds a watchdog thread whose sleep
            // steps would be timed too).
            const auto iterations = std::make_shared<IterationLimit>(o.iterations);
            const ompl::base::PlannerTerminationCondition timeUp = timeLimitCondition(o.time);
            SolveRun run{planner.solve(ompl::base::plannerOrTerminationCondition(
                             ompl::base::plannerOrTerminationCondition(timeUp, interruptCondition()),
                             iterationCondition(iterations))),
                         0.0,
                         {}};
            run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (o.iterations != 0 && !iterations->reached() && timeUp() && !interruptSignal())
                std::cerr << "terraplan: warning: the time limit ended the search before " << o.iterations
                          << " iterations: the path depends on this machine's speed (raise --time, or leave it out)"
                          << std::endl;
            // The planner's own memory: what it reports, else its heap growth during solve().
            run.figures = ompl_ext::plannerFigures(planner, heapBefore, ompl_ext::heapInUse());
            return run;
        }

        /** The path plan reports: the planner's, or its simplification with --simplify. */

        ReportedPath reportedPath(const PlanOptions &o, const Problem &problem,
                                  const ompl::base::ProblemDefinition &pdef)
        {
            ReportedPath r;
            const auto *path = pdef.getSolutionPath()->as<ompl::geometric::PathGeometric>();
            if (problem.forVehicle())
            {
                r.vehicle = scoreVehicle(problem, *path);
                // The path as driven, state to state, through the vehicle's motion validator and the
                // cost: a bidirectional planner may have validated a motion the other way round.
                const bool valid = path->check();
                if (!valid || !std::isfinite(r.vehicle->cost))
                    std::cerr << "terraplan: warning: the " << o.planner << " path "
                              << (valid ? std::string("passes the motion check between its states, but its cost is ")
                                        : "fails the " + problem.vehicle.name +
                                              "'s motion check between its states (cost ")
                              << numberText(r.vehicle->cost) << (valid ? "" : ")") << ": do not drive it" << std::endl;
                for (const auto &s : r.vehicle->states)
                    r.points.push_back({s.x, s.y});
            }
            else if (o.simplify)
            {
                r.simplified = simplifyForProblem(problem, *path, pdef.getGoal());
                r.points = r.simplified->points;
            }
            else
                r.points = pathPoints(*path);
            return r;
        }

        /** The figures plan prints (NaN and absent where there is no solution). */

        PlanReport planReport(const Problem &problem, ompl::base::Planner &planner, const SolveRun &run,
                              const ReportedPath &path)
        {
            const bool solved = run.status == ompl::base::PlannerStatus::EXACT_SOLUTION;
            const double nan = std::numeric_limits<double>::quiet_NaN();
            const auto score = problem.forVehicle() ? objectives::PathScore{} : problem.score(path.points);
            PlanReport r;
            // "Aborted: goal unreachable", "Crashed: <exception>" (OMPL 1.5.2 prints ABORT as "Unknown status").
            r.status = ompl_ext::statusText(planner, run.status);
            r.cost = solved ? score.exact : nan;
            r.paper = solved ? score.paper : nan;
            r.paperPrinted = solved ? score.paper + score.startWeight : nan;
            r.lengthMetres = solved ? pathLengthMetres(problem.roads->cell(), path.points) : nan;
            if (path.vehicle)
            {
                r.cost = path.vehicle->cost;
                r.paper = r.paperPrinted = nan;  // the step model is the point's
                r.lengthMetres = path.vehicle->lengthMetres;
            }
            r.seconds = run.seconds;
            r.unsimplified = path.simplified ? path.simplified->before.exact : nan;
            r.memory = run.figures.memoryBytes;
            r.expansions = run.figures.expansions;
            if (solved && !problem.forVehicle())
                r.cells = score.cells;
            return r;
        }

        void addPathOutputs(OutputSet &outputs, const PlanOptions &o, const std::string &pathOut,
                            const std::string &imageOut, const Problem &problem, const QueryPose &start,
                            const QueryPose &goal, const ReportedPath &path, const PlanReport &report)
        {
            const auto &points = path.points;
            if (!pathOut.empty())
            {
                const PathGrid grid{problem.roads.get(), problem.dem.get(),
                                    gridGeoReference(*problem.roads, problem.dem.get())};
                // length_m is the planned path's, also when the vertices are the crossed cells' centres.
                PathAttributes attributes{o.planner, report.status, report.cost, report.paper, report.lengthMetres};
                PathRecord record{o.pathCells ? crossedCellCentres(points) : points, attributes, {}, {}, {}};
                if (path.vehicle)
                {
                    record.attributes.vehicle = &problem.vehicle;
                    for (const auto &s : path.vehicle->states)
                    {
                        record.headingsDegrees.push_back(s.headingDegrees);
                        record.reverse.push_back(s.reverse);
                    }
                    record.geometry = trackPoints(path.vehicle->track);
                }
                writePathFile(outputs, pathOut, grid, record);
            }
            if (!imageOut.empty())
            {
                const auto shade = problem.dem ? maps::hillshadeMap(*problem.dem) : std::vector<std::uint8_t>();
                DrawnPath drawn{points, {{0, 0, 230}}, o.planner, {}, {}};
                QueryHeadings headings;
                if (path.vehicle)
                {
                    drawn = vehicleDrawnPath(problem, *path.vehicle, {0, 0, 230}, o.planner);
                    headings = {headingRadians(*start.headingDegrees), headingRadians(*goal.headingDegrees)};
                }
                outputs.write(imageOut, encodePathImage(imageOut, *problem.roads, {drawn}, start.point, goal.point,
                                                        problem.dem ? &shade : nullptr, headings));
            }
        }

        std::string planJsonFields(const PlanOptions &o, const Problem &problem, const PlanReport &r)
        {
            std::ostringstream s;
            s << "\"planner\": " << jsonString(o.planner) << ", \"status\": " << jsonString(r.status)
              << ", \"cost\": " << jsonNumber(r.cost) << ", \"paper_cost\": " << jsonNumber(r.paper)
              << ", \"time_s\": " << jsonNumber(r.seconds) << ", \"memory_bytes\": " << r.memory
              << ", \"expansions\": " << optionalText(r.expansions, "null")
              << ", \"path_cells\": " << optionalText(r.cells, "null");
            if (o.simplify)
                s << ", \"unsimplified_cost\": " << jsonNumber(r.unsimplified);
            if (problem.forVehicle())
                s << ", \"vehicle\": " << vehicleJson(problem.vehicle)
                  << ", \"length_m\": " << jsonNumber(r.lengthMetres);
            return s.str();
        }

        void printPlanText(const PlanOptions &o, const Problem &problem, const PlanReport &r)
        {
            if (problem.forVehicle())
                std::cout << "vehicle       " << vehicleText(problem.vehicle) << "\n";
            std::cout << std::setprecision(10) << "planner       " << o.planner << "\n"
                      << "status        " << r.status << "\n"
                      << "cost          " << numberText(r.cost) << "  (" << problem.costDescription() << ")\n"
                      << "paper_cost    "
                      << (problem.forVehicle()
                              ? std::string("-  (the paper's step model is for a point robot)")
                              : numberText(r.paper) + "  (paper step model; the paper prints it + w(start) = " +
                                    numberText(r.paperPrinted) + ")")
                      << "\n"
                      << "time_s        " << numberText(r.seconds) << "\n"
                      << "memory_bytes  " << r.memory << "\n"
                      << "expansions    " << optionalText(r.expansions, "-") << "\n"
                      << "path_cells    " << optionalText(r.cells, "-") << std::endl;
            if (problem.forVehicle())
                std::cout << "length_m      " << numberText(r.lengthMetres) << "  (the reference point's curve)"
                          << std::endl;
            if (o.simplify)
                std::cout << "unsimplified  " << numberText(r.unsimplified)
                          << "  (the planner's cost; cost above is the simplified path's)" << std::endl;
        }
    }  // namespace apps
}  // namespace terraplan
