#include "apps/PlanCommand.h"

#include "apps/PlanRun.h"
#include "apps/QueriesCommand.h"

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
    using terraplan::apps::PlanOptions;

    std::string usage(const po::options_description &desc)
    {
        std::ostringstream s;
        s << "usage: terraplan plan --map FILE [--legend paper|FILE] --start X,Y --goal X,Y [options]\n"
          << "       terraplan plan --mask FILE [--weight W | --weights FILE] --start X,Y --goal X,Y [options]\n"
          << "       terraplan plan --roads MASK --dem DEM [--z-scale M] [--k-up K] [--k-down K] [--max-grade G] ...\n"
          << "       terraplan plan ... --vehicle car|FILE --start X,Y,HEADING --goal X,Y,HEADING [--planner RRTstar]\n"
          << "         (HEADING [deg]: 0 = east, counter-clockwise as the map is seen, 90 = north; --help-vehicle)\n"
          << "       terraplan plan ... --queries FILE.csv [--json] [--path DIR] [--image DIR] [--force]\n"
          << "         (many queries on one map: a CSV with a header row, " << terraplan::apps::queryFileFormat(false)
          << "; with --vehicle also start_heading,goal_heading)\n"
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

    /** The options of \e args, or nothing when --help or --list-planners printed what they ask. */
    std::optional<PlanOptions> readPlanOptions(const std::vector<std::string> &args)
    {
        using namespace terraplan::apps;
        PlanOptions o;
        po::options_description desc("options");
        addProblemOptions(desc);
        desc.add_options()("start", po::value(&o.start),
                           "start X,Y (pixel column,row; integers mean the cell centre); with --vehicle X,Y,HEADING "
                           "(degrees, 0 = east, 90 = north, counter-clockwise as the map is seen)")(
            "goal", po::value(&o.goal), "goal X,Y (with --vehicle X,Y,HEADING)")(
            "queries", po::value(&o.queries),
            "plan every query of a CSV file on the one map (instead of --start/--goal): header row "
            "start_x,start_y,goal_x,goal_y[,name] (with --vehicle also start_heading,goal_heading [deg]); one JSON "
            "line per query with --json, else a table; --path and --image name folders (one file per query)")(
            "path-format", po::value<std::string>()->default_value("csv"),
            "with --queries: the --path files' format, csv, geojson, gpkg or shp")(
            "force", po::bool_switch(&o.force),
            "with --queries: replace files of --path DIR and --image DIR that exist")(
            "no-shared-goals",
            "with --queries: solve every query by itself, also queries that share a goal (by "
            "default GridDijkstra and GridAStar answer those from one backward search)")(
            "planner", po::value(&o.planner),
            "planner name (default GridAStar; RRTstar with a --vehicle; see --list-planners)")(
            "set", po::value(&o.settings)->composing(), "planner setting name.param=value (repeatable)")(
            "time", po::value<std::string>(),
            "time limit [s] (default 1; none with --iterations and for the complete searches GridDijkstra, "
            "GridAStar and LatticeSE2, which end by themselves; inf or more than 1e9: no limit)")(
            "iterations", po::value<std::string>(),
            "end the search after N planner iterations (termination-condition checks: one per RRT* iteration, "
            "one per 4096 grid expansions), or-ed with --time: the same --seed gives the same path on any machine")(
            "simplify", po::bool_switch(&o.simplify),
            "simplify the path with the cost objective (kept only if its cost does not rise)")(
            "seed", po::value<std::string>(), "random seed for sampling planners (0 to 4294967295)")(
            "path", po::value(&o.pathOut),
            "write the path, format by extension: .csv, .geojson, .gpkg or .shp (a LineString in the map's CRS); with "
            "--queries a folder: one file per query")(
            "path-cells", po::bool_switch(&o.pathCells),
            "--path with every cell the path crosses (their centres) instead of only the polyline's corners")(
            "image", po::value(&o.imageOut),
            "write a PNG of the path over the map (over a hillshade with --dem); with --queries a folder: one "
            "PNG per query")("json", po::bool_switch(&o.json), "print one JSON object instead of text")(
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
        if (!o.queries.empty())
        {
            for (const char *single : {"start", "goal"})
                if (vm.count(single))
                    throw std::invalid_argument(std::string("--") + single +
                                                " is for one query; --queries FILE gives every query's start and goal");
            o.sharedGoals = !vm.count("no-shared-goals");
            readQueriesOptions(vm["path-format"].as<std::string>(), o);
        }
        else
        {
            for (const char *single : {"start", "goal"})
                if (!vm.count(single))
                    throw std::invalid_argument(std::string("the option '--") + single +
                                                "' is required but missing (or give --queries FILE)");
            for (const char *many : {"force", "no-shared-goals"})
                if (vm.count(many) && (std::string(many) != "force" || o.force))
                    throw std::invalid_argument(std::string("--") + many + " is for --queries FILE");
            if (!vm["path-format"].defaulted())
                throw std::invalid_argument("--path-format is for --queries FILE (--path FILE goes by its extension)");
        }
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
            if (o.planner == "LatticeSE2" && !o.problem.dem.empty())
                throw std::invalid_argument(
                    "LatticeSE2 plans on road maps only: the terrain's slope cost (--dem) is "
                    "not supported; use RRTstar or BITstar on terrain");
            if (o.simplify)
                throw std::invalid_argument("--simplify is for the point robot's paths (not for the " + vehicle.name +
                                            "'s curves)");
            if (o.pathCells)
                throw std::invalid_argument("--path-cells is for the point robot's paths (a " + vehicle.name +
                                            "'s path has states with headings)");
        }
        else if (const std::string refusal = vehiclePlannerRefusal(o.planner, vehicle); !refusal.empty())
            throw std::invalid_argument(refusal);  // LatticeSE2 without a vehicle
        if (vm.count("time"))
            o.time = timeLimitArgument("--time", vm["time"].as<std::string>());
        else if (o.planner == "GridDijkstra" || o.planner == "GridAStar" || o.planner == "LatticeSE2")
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
    if (!o.queries.empty())
        return queriesCommand(o);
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
    // A lattice the planner's connectivity cannot serve is a bad option, refused before solving.
    if (const auto *grid = ompl_ext::plannerAs<ompl_ext::GridPlanner>(*planner))
        if (const std::string refusal = grid->connectivityRefusal(); !refusal.empty())
            throw std::invalid_argument(refusal);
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
    {
        OutputSet outputs;  // --path and --image, written together or not at all
        addPathOutputs(outputs, o, o.pathOut, o.imageOut, problem, input.start, input.goal, path, report);
        outputs.commit();
    }
    if (o.json)
        std::cout << "{" << planJsonFields(o, problem, report) << "}" << std::endl;
    else
        printPlanText(o, problem, report);
    clock.lap(writeS);
    if (o.timings)
        printTimings(loadS, prepareS, searchS, writeS, clock.total());
    return solved ? 0 : 1;
}
