#include "apps/PlanCommand.h"

#include "apps/AtomicFile.h"
#include "apps/CommandLine.h"
#include "apps/Interrupt.h"
#include "apps/Iterations.h"
#include "apps/MapInput.h"
#include "apps/PlanProblemOptions.h"
#include "apps/Problem.h"
#include "apps/PathFile.h"
#include "apps/PathImage.h"
#include "apps/Phase.h"
#include "apps/PointText.h"
#include "apps/RunLimits.h"
#include "apps/Simplify.h"
#include "apps/VehicleFile.h"
#include "apps/VehicleProblem.h"
#include <terraplan/objectives/RoadCost.h>
#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/GridPlanner.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/PlannerFigures.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include <terraplan/ompl_ext/StatusReason.h>
#include <terraplan/state_spaces/RasterProblem.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>
#include <opencv2/imgcodecs.hpp>

#include <charconv>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <malloc.h>
#include <sstream>
#include <unistd.h>

namespace po = boost::program_options;

namespace
{
    struct PlanOptions
    {
        terraplan::apps::ProblemSpec problem;
        std::string start, goal;
        std::string planner{"GridAStar"};
        std::vector<std::string> settings;
        double time{1.0};
        std::optional<std::uint32_t> seed;
        std::uint64_t iterations{0};  // 0: no iteration limit
        bool simplify{false};
        std::string pathOut, imageOut;
        bool pathCells{false};  // --path-cells: every crossed cell instead of the corners
        bool json{false};
        bool timings{false};
    };

    std::string usage(const po::options_description &desc)
    {
        std::ostringstream s;
        s << "usage: terraplan plan --map FILE [--legend paper|FILE] --start X,Y --goal X,Y [options]\n"
          << "       terraplan plan --mask FILE [--weight W | --weights FILE] --start X,Y --goal X,Y [options]\n"
          << "       terraplan plan --roads MASK --dem DEM [--z-scale M] [--k-up K] [--k-down K] [--max-grade G] ...\n"
          << "       terraplan plan ... --vehicle car|FILE --start X,Y,HEADING --goal X,Y,HEADING [--planner RRTstar]\n"
          << "         (HEADING [deg]: 0 = east, counter-clockwise as the map is seen, 90 = north; --help-vehicle)\n"
          << desc;
        return s.str();
    }

    /** Checks that the image's extension names a format there is a writer for, before any planning
        (a writer's own error would name the temporary file). */
    void checkImageFormat(const std::string &path)
    {
        if (!path.empty() && !cv::haveImageWriter(path))
            throw std::invalid_argument("--image " + path + ": no image writer for this file extension (use .png)");
    }

    /** A number for the text output: finite values with 10 significant digits, others as null. */
    std::string num(double v)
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
            if (c == '"' || c == '\\')
                out += '\\';
            out += c;
        }
        return out + "\"";
    }
    /** The options of \e args, or nothing when --help or --list-planners printed what they ask. */
    std::optional<PlanOptions> readPlanOptions(const std::vector<std::string> &args)
    {
        using namespace terraplan::apps;
        PlanOptions o;
        po::options_description desc("options");
        addProblemOptions(desc);
        desc.add_options()("start", po::value(&o.start)->required(),
                           "start X,Y (pixel column,row; integers mean the cell centre); with --vehicle X,Y,HEADING "
                           "(degrees, 0 = east, 90 = north, counter-clockwise as the map is seen)")(
            "goal", po::value(&o.goal)->required(), "goal X,Y (with --vehicle X,Y,HEADING)")(
            "planner", po::value(&o.planner),
            "planner name (default GridAStar; RRTstar with a --vehicle; see --list-planners)")(
            "set", po::value(&o.settings)->composing(), "planner setting name.param=value (repeatable)")(
            "time", po::value<std::string>(),
            "time limit [s] (default 1; none with --iterations and for the complete grid planners GridDijkstra and "
            "GridAStar, which end by themselves; inf or more than 1e9: no limit)")(
            "iterations", po::value<std::string>(),
            "end the search after N planner iterations (termination-condition checks: one per RRT* iteration, "
            "one per 4096 grid expansions), or-ed with --time: the same --seed gives the same path on any machine")(
            "simplify", po::bool_switch(&o.simplify),
            "simplify the path with the cost objective (kept only if its cost does not rise)")(
            "seed", po::value<std::string>(), "random seed for sampling planners (0 to 4294967295)")(
            "path", po::value(&o.pathOut),
            "write the path, format by extension: .csv, .geojson, .gpkg or .shp (a LineString in the map's CRS)")(
            "path-cells", po::bool_switch(&o.pathCells),
            "--path with every cell the path crosses (their centres) instead of only the polyline's corners")(
            "image", po::value(&o.imageOut), "write a PNG of the path over the map (over a hillshade with --dem)")(
            "json", po::bool_switch(&o.json), "print one JSON object instead of text")(
            "timings", po::bool_switch(&o.timings),
            "print the phases' wall times [s] on stderr: load (maps), prepare (planner setup, lattice), search "
            "(solve, time_s), write (path, outputs, report), total")("list-planners",
                                                                     "print the planner names and exit")(
            "help-vehicle", "print the vehicle file's format and exit")("help", "print this help");
        po::variables_map vm;
        po::store(po::command_line_parser(args).options(desc).run(), vm);
        if (vm.count("help"))
        {
            std::cout << usage(desc);
            return std::nullopt;
        }
        if (vm.count("help-vehicle"))
        {
            std::cout << vehicleFileFormat();
            return std::nullopt;
        }
        if (vm.count("list-planners"))
        {
            for (const auto &n : terraplan::ompl_ext::PlannerRegistry::instance().names())
                std::cout << n << "\n";
            return std::nullopt;
        }
        po::notify(vm);
        if (o.pathCells && o.pathOut.empty())
            throw std::invalid_argument("--path-cells needs --path FILE");
        if (vm.count("mask") && vm.count("roads"))
            throw std::invalid_argument("give --mask or --roads, not both");
        if (vm.count("seed"))
            o.seed = static_cast<std::uint32_t>(wholeArgument("--seed", vm["seed"].as<std::string>(), 0, UINT32_MAX));
        o.problem.map.limits.overrideHint = "--max-cells N";
        readProblemOptions(vm, o.problem);  // reads --vehicle FILE: its errors come first
        const auto &vehicle = o.problem.vehicle;
        if (!vehicle.isPoint())
        {
            if (!vm.count("planner"))
                o.planner = "RRTstar";  // the grid planners plan for points
            const std::string refusal = vehiclePlannerRefusal(o.planner, vehicle);
            if (!refusal.empty())
                throw std::invalid_argument(refusal);
            if (o.simplify)
                throw std::invalid_argument("--simplify is for the point robot's paths (not for the " + vehicle.name +
                                            "'s curves)");
            if (o.pathCells)
                throw std::invalid_argument("--path-cells is for the point robot's paths (a " + vehicle.name +
                                            "'s path has states with headings)");
        }
        if (vm.count("time"))
            o.time = timeLimitArgument("--time", vm["time"].as<std::string>());
        else if (o.planner == "GridDijkstra" || o.planner == "GridAStar")
            o.time = std::numeric_limits<double>::infinity();  // a complete search ends by itself
        if (vm.count("iterations"))
        {
            o.iterations = iterationsArgument("--iterations", vm["iterations"].as<std::string>());
            if (!vm.count("time"))
                o.time = std::numeric_limits<double>::infinity();  // the count alone ends the run
        }
        return o;
    }

    /** What plan runs on. */
    struct PlanInput
    {
        terraplan::apps::Problem problem;
        terraplan::apps::QueryPose start, goal;
    };

    /** The problem and query of \e o, everything the user named checked before planning starts. */
    PlanInput checkedInput(const PlanOptions &o)
    {
        using namespace terraplan::apps;
        const auto &m = o.problem.map;
        // Outputs that would lose something (a folder, one file for two outputs, an input) are
        // refused before any work.
        std::vector<std::pair<std::string, std::string>> outputs;
        if (!o.pathOut.empty())
            for (const auto &f : pathOutputFiles(o.pathOut))  // a shapefile is several files
                outputs.push_back({"--path", f});
        outputs.push_back({"--image", o.imageOut});
        checkOutputs(outputs, {{"--map", m.map},
                               {"--legend", m.legend == "paper" ? "" : m.legend},
                               {"--mask", m.mask},
                               {"--weights", m.weights},
                               {"--dem", o.problem.dem}});
        if (!o.pathOut.empty())
        {
            try
            {
                pathFormat(o.pathOut);  // an unknown extension: before any input is read
            }
            catch (const std::invalid_argument &e)
            {
                throw std::invalid_argument(std::string("--path ") + e.what());
            }
        }
        checkImageFormat(o.imageOut);
        if (o.seed)
            ompl::RNG::setSeed(*o.seed);  // before any planner makes its RNG
        // The query's form (a heading or not) before the maps load.
        const auto start = parsePose(o.start, "start"), goal = parsePose(o.goal, "goal");
        checkQueryHeading(o.problem.vehicle, start, "start", o.start);
        checkQueryHeading(o.problem.vehicle, goal, "goal", o.goal);
        PlanInput in{buildProblem(o.problem), start, goal};
        if (!in.problem.note.empty())
            std::cerr << "terraplan: note: " << in.problem.note << std::endl;
        const auto geo = gridGeoReference(*in.problem.roads, in.problem.dem.get());
        checkPathSiblings("--path", o.pathOut, geo && !geo->crsWkt.empty());
        if (!o.pathOut.empty() && pathFormat(o.pathOut) == PathFormat::GEOJSON && !(geo && !geo->crsWkt.empty()))
            std::cerr << "terraplan: note: the map has no CRS, so " << o.pathOut << " holds " << (geo ? "map" : "pixel")
                      << " coordinates without one, which GeoJSON readers take for WGS 84 "
                      << "longitude and latitude (.gpkg or .shp say \"no CRS\")" << std::endl;
        checkQueryPose(in.problem, in.start, "start", o.start);
        checkQueryPose(in.problem, in.goal, "goal", o.goal);
        return in;
    }
    /** What one solve() gave: its status, its time and the planner's own figures. */
    struct SolveRun
    {
        ompl::base::PlannerStatus status;
        double seconds{0.0};
        terraplan::ompl_ext::PlannerFigures figures;
    };

    /** Solves with the time, iteration and interrupt limits of \e o, timing solve() alone. */
    SolveRun timedSolve(const PlanOptions &o, ompl::base::Planner &planner)
    {
        using namespace terraplan;
        const std::size_t heapBefore = ompl_ext::heapInUse();
        const auto t0 = std::chrono::steady_clock::now();
        // A time-checking termination condition (solve(double) adds a watchdog thread whose sleep
        // steps would be timed too).
        const auto iterations = std::make_shared<apps::IterationLimit>(o.iterations);
        const ompl::base::PlannerTerminationCondition timeUp = apps::timeLimitCondition(o.time);
        SolveRun run{planner.solve(ompl::base::plannerOrTerminationCondition(
                         ompl::base::plannerOrTerminationCondition(timeUp, apps::interruptCondition()),
                         apps::iterationCondition(iterations))),
                     0.0,
                     {}};
        run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (o.iterations != 0 && !iterations->reached() && timeUp() && !apps::interruptSignal())
            std::cerr << "terraplan: warning: the time limit ended the search before " << o.iterations
                      << " iterations: the path depends on this machine's speed (raise --time, or leave it out)"
                      << std::endl;
        // The planner's own memory: what it reports, else its heap growth during solve().
        run.figures = ompl_ext::plannerFigures(planner, heapBefore, ompl_ext::heapInUse());
        return run;
    }

    /** The path plan reports: the planner's, or its simplification with --simplify. */
    struct ReportedPath
    {
        std::vector<std::array<double, 2>> points;
        std::optional<terraplan::apps::SimplifiedPath> simplified;
        std::optional<terraplan::apps::VehicleScore> vehicle;  ///< a vehicle's path: its score and curve
    };

    ReportedPath reportedPath(const PlanOptions &o, const terraplan::apps::Problem &problem,
                              const ompl::base::ProblemDefinition &pdef)
    {
        ReportedPath r;
        const auto *path = pdef.getSolutionPath()->as<ompl::geometric::PathGeometric>();
        if (problem.forVehicle())
        {
            r.vehicle = terraplan::apps::scoreVehicle(problem, *path);
            // The path as driven, state to state, through the vehicle's motion validator and the
            // cost: a bidirectional planner may have validated a motion the other way round.
            const bool valid = path->check();
            if (!valid || !std::isfinite(r.vehicle->cost))
                std::cerr << "terraplan: warning: the " << o.planner << " path "
                          << (valid ? std::string("passes the motion check between its states, but its cost is ")
                                    : "fails the " + problem.vehicle.name + "'s motion check between its states (cost ")
                          << num(r.vehicle->cost) << (valid ? "" : ")") << ": do not drive it" << std::endl;
            for (const auto &s : r.vehicle->states)
                r.points.push_back({s.x, s.y});
        }
        else if (o.simplify)
        {
            r.simplified = terraplan::apps::simplifyForProblem(problem, *path, pdef.getGoal());
            r.points = r.simplified->points;
        }
        else
            r.points = terraplan::apps::pathPoints(*path);
        return r;
    }

    /** The figures plan prints (NaN and absent where there is no solution). */
    struct PlanReport
    {
        std::string status;
        double cost, paper, paperPrinted, seconds, unsimplified;
        double lengthMetres;  ///< the path's length [m] (a vehicle's: its curve's)
        std::size_t memory;
        std::optional<std::uint64_t> expansions, cells;
    };

    PlanReport planReport(const terraplan::apps::Problem &problem, ompl::base::Planner &planner, const SolveRun &run,
                          const ReportedPath &path)
    {
        const bool solved = run.status == ompl::base::PlannerStatus::EXACT_SOLUTION;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const auto score = problem.forVehicle() ? terraplan::objectives::PathScore{} : problem.score(path.points);
        PlanReport r;
        // "Aborted: goal unreachable", "Crashed: <exception>" (OMPL 1.5.2 prints ABORT as "Unknown status").
        r.status = terraplan::ompl_ext::statusText(planner, run.status);
        r.cost = solved ? score.exact : nan;
        r.paper = solved ? score.paper : nan;
        r.paperPrinted = solved ? score.paper + score.startWeight : nan;
        r.lengthMetres = solved ? terraplan::apps::pathLengthMetres(problem.roads->cell(), path.points) : nan;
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

    /** --path and --image, written together or not at all. */
    void writeOutputs(const PlanOptions &o, const PlanInput &in, const ReportedPath &path, const PlanReport &report)
    {
        using namespace terraplan;
        const apps::Problem &problem = in.problem;
        const auto &points = path.points;
        apps::OutputSet outputs;
        if (!o.pathOut.empty())
        {
            const apps::PathGrid grid{problem.roads.get(), problem.dem.get(),
                                      apps::gridGeoReference(*problem.roads, problem.dem.get())};
            // length_m is the planned path's, also when the vertices are the crossed cells' centres.
            apps::PathAttributes attributes{o.planner, report.status, report.cost, report.paper, report.lengthMetres};
            apps::PathRecord record{o.pathCells ? apps::crossedCellCentres(points) : points, attributes, {}, {}, {}};
            if (path.vehicle)
            {
                record.attributes.vehicle = &problem.vehicle;
                for (const auto &s : path.vehicle->states)
                {
                    record.headingsDegrees.push_back(s.headingDegrees);
                    record.reverse.push_back(s.reverse);
                }
                record.geometry = apps::trackPoints(path.vehicle->track);
            }
            apps::writePathFile(outputs, o.pathOut, grid, record);
        }
        if (!o.imageOut.empty())
        {
            const auto shade = problem.dem ? maps::hillshadeMap(*problem.dem) : std::vector<std::uint8_t>();
            apps::DrawnPath drawn{points, {{0, 0, 230}}, o.planner, {}, {}};
            apps::QueryHeadings headings;
            if (path.vehicle)
            {
                drawn = apps::vehicleDrawnPath(problem, *path.vehicle, {0, 0, 230}, o.planner);
                headings = {apps::headingRadians(*in.start.headingDegrees),
                            apps::headingRadians(*in.goal.headingDegrees)};
            }
            outputs.write(o.imageOut, apps::encodePathImage(o.imageOut, *problem.roads, {drawn}, in.start.point,
                                                            in.goal.point, problem.dem ? &shade : nullptr, headings));
        }
        outputs.commit();
    }

    std::string optionalText(const std::optional<std::uint64_t> &v, const char *none)
    {
        return v ? std::to_string(*v) : none;
    }

    /** The vehicle as a JSON object. */
    std::string vehicleJson(const terraplan::state_spaces::VehicleModel &v)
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

    void printJson(const PlanOptions &o, const terraplan::apps::Problem &problem, const PlanReport &r)
    {
        std::cout << "{\"planner\": " << jsonString(o.planner) << ", \"status\": " << jsonString(r.status)
                  << ", \"cost\": " << jsonNumber(r.cost) << ", \"paper_cost\": " << jsonNumber(r.paper)
                  << ", \"time_s\": " << jsonNumber(r.seconds) << ", \"memory_bytes\": " << r.memory
                  << ", \"expansions\": " << optionalText(r.expansions, "null")
                  << ", \"path_cells\": " << optionalText(r.cells, "null");
        if (o.simplify)
            std::cout << ", \"unsimplified_cost\": " << jsonNumber(r.unsimplified);
        if (problem.forVehicle())
            std::cout << ", \"vehicle\": " << vehicleJson(problem.vehicle)
                      << ", \"length_m\": " << jsonNumber(r.lengthMetres);
        std::cout << "}" << std::endl;
    }

    void printText(const PlanOptions &o, const terraplan::apps::Problem &problem, const PlanReport &r)
    {
        if (problem.forVehicle())
            std::cout << "vehicle       " << terraplan::apps::vehicleText(problem.vehicle) << "\n";
        std::cout << std::setprecision(10) << "planner       " << o.planner << "\n"
                  << "status        " << r.status << "\n"
                  << "cost          " << num(r.cost) << "  (" << problem.costDescription() << ")\n"
                  << "paper_cost    "
                  << (problem.forVehicle() ? std::string("-  (the paper's step model is for a point robot)")
                                           : num(r.paper) + "  (paper step model; the paper prints it + w(start) = " +
                                                 num(r.paperPrinted) + ")")
                  << "\n"
                  << "time_s        " << num(r.seconds) << "\n"
                  << "memory_bytes  " << r.memory << "\n"
                  << "expansions    " << optionalText(r.expansions, "-") << "\n"
                  << "path_cells    " << optionalText(r.cells, "-") << std::endl;
        if (problem.forVehicle())
            std::cout << "length_m      " << num(r.lengthMetres) << "  (the reference point's curve)" << std::endl;
        if (o.simplify)
            std::cout << "unsimplified  " << num(r.unsimplified)
                      << "  (the planner's cost; cost above is the simplified path's)" << std::endl;
    }
}  // namespace

namespace
{
    /** Wall-clock phase times of one plan run [s], printed by --timings. */
    class PhaseClock
    {
    public:
        /** \brief Ends the current phase: its time goes to \e slot. */
        void lap(double &slot)
        {
            const auto now = std::chrono::steady_clock::now();
            slot = std::chrono::duration<double>(now - last_).count();
            last_ = now;
        }
        /** \brief Seconds since the clock started. */
        double total() const
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        }

    private:
        std::chrono::steady_clock::time_point start_{std::chrono::steady_clock::now()}, last_{start_};
    };

    /** One line on stderr: every phase's time [s]. */
    void printTimings(double load, double prepare, double search, double write, double total)
    {
        std::cerr << std::setprecision(6) << "terraplan: timings: load_s " << load << " prepare_s " << prepare
                  << " search_s " << search << " write_s " << write << " total_s " << total << std::endl;
    }
}  // namespace

int terraplan::apps::planCommand(const std::vector<std::string> &args)
{
    PhaseClock clock;
    double loadS = 0.0, prepareS = 0.0, searchS = 0.0, writeS = 0.0;
    // 1. Options and inputs, all checked before any work; Ctrl-C (or SIGTERM) ends the search,
    //    and nothing is written then.
    catchInterrupts("");
    const auto options = readPlanOptions(args);
    if (!options)
        return 0;
    const PlanOptions &o = *options;
    const PlanInput input = checkedInput(o);
    const Problem &problem = input.problem;
    clock.lap(loadS);
    const Phase planning("planning with " + o.planner + " on " + problem.roads->source());

    // 2. The planner on the problem; the lattice is built before timing: it belongs to the
    //    objective, not to the search.
    auto planner = ompl_ext::PlannerRegistry::instance().allocate(o.planner, problem.si);
    ompl_ext::applySettings(*planner, o.settings);
    const auto pdef = makeQueryProblem(problem, input.start, input.goal);
    planner->setProblemDefinition(pdef);
    planner->setup();
    if (const auto *lattice = dynamic_cast<const objectives::LatticeObjective *>(problem.objective.get()))
        lattice->latticeView();
    clock.lap(prepareS);

    // 3. Solve, timed.
    const SolveRun run = timedSolve(o, *planner);
    clock.lap(searchS);
    if (const int signal = interruptSignal())
    {
        std::cerr << "terraplan: interrupted by " << signalName(signal) << "; nothing written" << std::endl;
        return 128 + signal;
    }

    // 4. The path, the outputs, the figures.
    const bool solved = run.status == ompl::base::PlannerStatus::EXACT_SOLUTION;
    const ReportedPath path = solved ? reportedPath(o, problem, *pdef) : ReportedPath{};
    const PlanReport report = planReport(problem, *planner, run, path);
    if (solved)
        writeOutputs(o, input, path, report);
    if (o.json)
        printJson(o, problem, report);
    else
        printText(o, problem, report);
    clock.lap(writeS);
    if (o.timings)
        printTimings(loadS, prepareS, searchS, writeS, clock.total());
    return solved ? 0 : 1;
}
