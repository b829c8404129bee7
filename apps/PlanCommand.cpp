#include "apps/PlanCommand.h"

#include "apps/AtomicFile.h"
#include "apps/CommandLine.h"
#include "apps/Interrupt.h"
#include "apps/Iterations.h"
#include "apps/MapInput.h"
#include "apps/PlanProblemOptions.h"
#include "apps/Problem.h"
#include "apps/PathImage.h"
#include "apps/Phase.h"
#include "apps/PointText.h"
#include "apps/RunLimits.h"
#include "apps/Simplify.h"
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
        bool json{false};
    };

    std::string usage(const po::options_description &desc)
    {
        std::ostringstream s;
        s << "usage: terraplan plan --map FILE [--legend paper|FILE] --start X,Y --goal X,Y [options]\n"
          << "       terraplan plan --mask FILE [--weight W | --weights FILE] --start X,Y --goal X,Y [options]\n"
          << "       terraplan plan --roads MASK --dem DEM [--z-scale M] [--k-up K] [--k-down K] [--max-grade G] ...\n"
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

    /** The path as CSV: pixel coordinates, z [m] and the grade of the segment arriving at each
        point on terrain, map coordinates when georeferenced. */
    std::string pathCsv(const terraplan::apps::Problem &problem, const std::vector<std::array<double, 2>> &points)
    {
        const auto &geo = problem.roads->geoReference();
        const auto &dem = problem.dem;
        std::ostringstream csv;
        csv << std::setprecision(12) << "x,y" << (dem ? ",z,grade" : "") << (geo ? ",map_x,map_y" : "") << "\n";
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            const auto &p = points[i];
            csv << p[0] << "," << p[1];
            if (dem)
            {
                const double z = dem->at(p[0], p[1]);
                csv << "," << z << ",";
                if (i > 0)
                {
                    const auto &q = points[i - 1];
                    const double run = std::hypot(p[0] - q[0], p[1] - q[1]) * dem->cellSize();
                    csv << (run > 0.0 ? (z - dem->at(q[0], q[1])) / run : 0.0);
                }
            }
            if (geo)
            {
                const auto mc = geo->toMap(p[0], p[1]);
                csv << "," << mc[0] << "," << mc[1];
            }
            csv << "\n";
        }
        return csv.str();
    }

    /** A number as JSON: finite values with 10 significant digits, others as null. */
    std::string num(double v)
    {
        if (!std::isfinite(v))
            return "null";
        std::ostringstream s;
        s << std::setprecision(10) << v;
        return s.str();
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
                           "start X,Y (pixel column,row; integers mean the cell centre)")(
            "goal", po::value(&o.goal)->required(), "goal X,Y")(
            "planner", po::value(&o.planner), "planner name (default GridAStar; see --list-planners)")(
            "set", po::value(&o.settings)->composing(), "planner setting name.param=value (repeatable)")(
            "time", po::value<std::string>(),
            "time limit [s] (default 1, or none with --iterations; inf or more than 1e9: no limit)")(
            "iterations", po::value<std::string>(),
            "end the search after N planner iterations (termination-condition checks: one per RRT* iteration, "
            "one per 4096 grid expansions), or-ed with --time: the same --seed gives the same path on any machine")(
            "simplify", po::bool_switch(&o.simplify),
            "simplify the path with the cost objective (kept only if its cost does not rise)")(
            "seed", po::value<std::string>(), "random seed for sampling planners (0 to 4294967295)")(
            "path", po::value(&o.pathOut), "write the path as CSV")(
            "image", po::value(&o.imageOut), "write a PNG of the path over the map (over a hillshade with --dem)")(
            "json", po::bool_switch(&o.json), "print one JSON object instead of text")(
            "list-planners", "print the planner names and exit")("help", "print this help");
        po::variables_map vm;
        po::store(po::command_line_parser(args).options(desc).run(), vm);
        if (vm.count("help"))
        {
            std::cout << usage(desc);
            return std::nullopt;
        }
        if (vm.count("list-planners"))
        {
            for (const auto &n : terraplan::ompl_ext::PlannerRegistry::instance().names())
                std::cout << n << "\n";
            return std::nullopt;
        }
        po::notify(vm);
        if (vm.count("mask") && vm.count("roads"))
            throw std::invalid_argument("give --mask or --roads, not both");
        if (vm.count("seed"))
            o.seed = static_cast<std::uint32_t>(wholeArgument("--seed", vm["seed"].as<std::string>(), 0, UINT32_MAX));
        if (vm.count("time"))
            o.time = timeLimitArgument("--time", vm["time"].as<std::string>());
        if (vm.count("iterations"))
        {
            o.iterations = iterationsArgument("--iterations", vm["iterations"].as<std::string>());
            if (!vm.count("time"))
                o.time = std::numeric_limits<double>::infinity();  // the count alone ends the run
        }
        o.problem.map.limits.overrideHint = "--max-cells N";
        readProblemOptions(vm, o.problem);
        return o;
    }

    /** What plan runs on. */
    struct PlanInput
    {
        terraplan::apps::Problem problem;
        std::array<double, 2> start, goal;
    };

    /** The problem and query of \e o, everything the user named checked before planning starts. */
    PlanInput checkedInput(const PlanOptions &o)
    {
        using namespace terraplan::apps;
        const auto &m = o.problem.map;
        // Outputs that would lose something (a folder, one file for two outputs, an input) are
        // refused before any work.
        checkOutputs({{"--path", o.pathOut}, {"--image", o.imageOut}},
                     {{"--map", m.map},
                      {"--legend", m.legend == "paper" ? "" : m.legend},
                      {"--mask", m.mask},
                      {"--weights", m.weights},
                      {"--dem", o.problem.dem}});
        checkImageFormat(o.imageOut);
        if (o.seed)
            ompl::RNG::setSeed(*o.seed);  // before any planner makes its RNG
        PlanInput in{buildProblem(o.problem), {}, {}};
        if (!in.problem.note.empty())
            std::cerr << "terraplan: note: " << in.problem.note << std::endl;
        in.start = parsePoint(o.start, "start");
        in.goal = parsePoint(o.goal, "goal");
        checkPoint(in.problem, in.start, "start");
        checkPoint(in.problem, in.goal, "goal");
        return in;
    }
}  // namespace

int terraplan::apps::planCommand(const std::vector<std::string> &args)
{
    // Ctrl-C (or SIGTERM) ends the search; nothing is written then.
    catchInterrupts("");
    const auto options = readPlanOptions(args);
    if (!options)
        return 0;
    const PlanOptions &o = *options;
    const PlanInput input = checkedInput(o);
    const Problem &problem = input.problem;
    const auto &map = problem.roads;
    const auto &si = problem.si;
    const auto &start = input.start;
    const auto &goal = input.goal;
    const Phase planning("planning with " + o.planner + " on " + map->source());
    auto planner = ompl_ext::PlannerRegistry::instance().allocate(o.planner, si);
    ompl_ext::applySettings(*planner, o.settings);

    const auto &opt = problem.objective;
    const auto pdef = state_spaces::makeRasterProblem(si, start[0], start[1], goal[0], goal[1], opt);
    planner->setProblemDefinition(pdef);
    planner->setup();
    // Build the lattice before timing: it belongs to the objective, not to the search.
    if (const auto *lattice = dynamic_cast<const objectives::LatticeObjective *>(opt.get()))
        lattice->latticeView();

    const std::size_t heapBefore = ompl_ext::heapInUse();
    const auto t0 = std::chrono::steady_clock::now();
    // A time-checking termination condition (solve(double) adds a watchdog thread whose sleep
    // steps would be timed too).
    const auto iterations = std::make_shared<IterationLimit>(o.iterations);
    const ompl::base::PlannerTerminationCondition timeUp = timeLimitCondition(o.time);
    const ompl::base::PlannerStatus status = planner->solve(ompl::base::plannerOrTerminationCondition(
        ompl::base::plannerOrTerminationCondition(timeUp, interruptCondition()), iterationCondition(iterations)));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (o.iterations != 0 && !iterations->reached() && timeUp() && !interruptSignal())
        std::cerr << "terraplan: warning: the time limit ended the search before " << o.iterations
                  << " iterations: the path depends on this machine's speed (raise --time, or leave it out)"
                  << std::endl;
    const std::size_t heapAfter = ompl_ext::heapInUse();

    // The planner's own memory: what it reports, else its heap growth during solve().
    const ompl_ext::PlannerFigures figures = ompl_ext::plannerFigures(*planner, heapBefore, heapAfter);
    const std::size_t memory = figures.memoryBytes;
    const std::optional<std::uint64_t> expansions = figures.expansions;

    if (const int signal = interruptSignal())
    {
        std::cerr << "terraplan: interrupted by " << signalName(signal) << "; nothing written" << std::endl;
        return 128 + signal;
    }
    const bool solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
    std::vector<std::array<double, 2>> points;
    std::optional<SimplifiedPath> simplified;
    if (solved)
    {
        const auto *path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        if (o.simplify)
        {
            simplified = simplifyForProblem(problem, *path, pdef->getGoal());
            points = simplified->points;
        }
        else
            points = pathPoints(*path);
    }
    const auto score = problem.score(points);
    const double nan = std::numeric_limits<double>::quiet_NaN();

    if (solved)
    {
        OutputSet outputs;
        if (!o.pathOut.empty())
            outputs.write(o.pathOut, pathCsv(problem, points));
        if (!o.imageOut.empty())
        {
            const auto shade = problem.dem ? maps::hillshadeMap(*problem.dem) : std::vector<std::uint8_t>();
            outputs.write(o.imageOut, encodePathImage(o.imageOut, *map, {{points, {{0, 0, 230}}, o.planner}}, start,
                                                      goal, problem.dem ? &shade : nullptr));
        }
        outputs.commit();
    }

    const double cost = solved ? score.exact : nan;
    const double paper = solved ? score.paper : nan;
    // "Aborted: goal unreachable", "Crashed: <exception>" (OMPL 1.5.2 prints ABORT as "Unknown status").
    const std::string statusText = ompl_ext::statusText(*planner, status);
    if (o.json)
    {
        std::cout << "{\"planner\": " << jsonString(o.planner) << ", \"status\": " << jsonString(statusText)
                  << ", \"cost\": " << num(cost) << ", \"paper_cost\": " << num(paper)
                  << ", \"time_s\": " << num(seconds) << ", \"memory_bytes\": " << memory
                  << ", \"expansions\": " << (expansions ? std::to_string(*expansions) : "null")
                  << ", \"path_cells\": " << (solved ? std::to_string(score.cells) : "null");
        if (o.simplify)
            std::cout << ", \"unsimplified_cost\": " << num(simplified ? simplified->before.exact : nan);
        std::cout << "}" << std::endl;
    }
    else
    {
        std::cout << std::setprecision(10) << "planner       " << o.planner << "\n"
                  << "status        " << statusText << "\n"
                  << "cost          " << num(cost) << "  (" << problem.costDescription() << ")\n"
                  << "paper_cost    " << num(paper) << "  (paper step model; the paper prints it + w(start) = "
                  << num(solved ? paper + score.startWeight : nan) << ")\n"
                  << "time_s        " << num(seconds) << "\n"
                  << "memory_bytes  " << memory << "\n"
                  << "expansions    " << (expansions ? std::to_string(*expansions) : "-") << "\n"
                  << "path_cells    " << (solved ? std::to_string(score.cells) : "-") << std::endl;
        if (o.simplify)
            std::cout << "unsimplified  " << num(simplified ? simplified->before.exact : nan)
                      << "  (the planner's cost; cost above is the simplified path's)" << std::endl;
    }
    return solved ? 0 : 1;
}
