#include "apps/BenchConfig.h"

#include "apps/BenchRunKeys.h"
#include "apps/CommandLine.h"
#include "apps/IniFile.h"
#include "apps/Iterations.h"
#include "apps/OmplAppConfig.h"
#include "apps/PointText.h"
#include "apps/ProblemKeys.h"
#include "apps/VehicleFile.h"
#include "apps/VehicleProblem.h"
#include <terraplan/maps/TextEscape.h>
#include <terraplan/maps/TextFile.h>
#include <terraplan/maps/TextNumber.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>

#include <filesystem>
#include <set>
#include <tuple>
#include <stdexcept>

namespace
{
    using terraplan::apps::echoedText;
    using terraplan::apps::IniKey;
    using terraplan::apps::IniPlace;
    using terraplan::apps::IniSection;
    using terraplan::maps::escapeText;

    const char *const BENCHMARK_KEYS =
        "time_limit, memory_limit (or OMPL.app's mem_limit), run_count, seed, output, iterations, simplify, plots, "
        "save_paths, isolate";

    /** The config's sections: INI as OMPL.app's benchmark configs (apps/IniFile.h), in which
        OMPL.app's single [planner] section names a planner once per instance (rrtconnect= twice
        is two RRTConnects). */
    std::vector<IniSection> readIni(const std::string &path)
    {
        const std::string text = terraplan::maps::readTextFile(path, "config file");
        if (text.find_first_not_of(" \t\r\n") == std::string::npos)
            throw std::invalid_argument(path +
                                        ": the config file is empty (it needs [problem], [query.NAME] and "
                                        "[planner.NAME] sections)");
        return terraplan::apps::parseIni(text, path, {"planner"});
    }

    /** A whole number from \e lo to 2^32 - 1 (the range of the unsigned 32-bit fields it fills). */
    std::uint32_t whole(const IniPlace &w, const IniKey &kv, std::uint32_t lo)
    {
        const auto v = terraplan::apps::parseWhole(kv.value, lo, 4294967295u);
        if (!v)
            w.fail(kv.name,
                   echoedText(kv.value) + " is not a whole number from " + std::to_string(lo) + " to 4294967295");
        return static_cast<std::uint32_t>(*v);
    }

    /** One [benchmark] key into \e c. */
    void readBenchmarkKey(const IniPlace &w, const IniKey &kv, terraplan::apps::BenchConfig &c)
    {
        using namespace terraplan::apps;
        const std::string &k = kv.name;
        const std::string &v = kv.value;
        if (k == "time_limit")
        {
            const auto seconds = parseTimeLimit(v);
            if (!seconds)
                w.fail(k, echoedText(v) + " is not " + TIME_LIMIT_RULE);
            c.timeLimit = *seconds;
        }
        else if (k == "memory_limit" || k == "mem_limit")
        {
            const auto m = terraplan::maps::parseFiniteNumber(v);
            if (!m || !(*m > 0))
                w.fail(k, echoedText(v) + " is not a number of megabytes > 0");
            c.memoryLimit = *m;
        }
        else if (k == "run_count")
            c.runCount = whole(w, kv, 1);
        else if (k == "seed")
            c.seed = whole(w, kv, 0);
        else if (k == "output")
            c.output = v;
        else if (k == "iterations")
        {
            const auto n = parseIterations(v);
            if (!n)
                w.fail(k, echoedText(v) + " is not a whole number from 1 to " + std::to_string(MAX_ITERATIONS));
            c.iterations = *n;
        }
        else if (k == "simplify" || k == "plots")
        {
            const auto on = parseSwitch(v);
            if (!on)
                w.fail(k, echoedText(v) + " is not true or false");
            (k == "simplify" ? c.simplify : c.plots) = *on;
        }
        else if (k == "isolate")
        {
            const auto on = parseSwitch(v);
            if (v != "ompl" && v != "all" && v != "none" && !on)
                w.fail(k, echoedText(v) + " is not ompl, all or none");
            c.isolate = on ? (*on ? "all" : "none") : v;
        }
        else if (k == "save_paths")
        {
            // OMPL.app: none (default), all, shortest (or best).
            if (v != "none" && v != "all" && v != "shortest" && v != "best")
                w.fail(k, echoedText(v) + " is not none, all or shortest");
            c.savePaths = v == "best" ? "shortest" : v;
        }
        else
            w.fail(k, std::string("unknown key (") + BENCHMARK_KEYS + ")");
    }

    /** [query.NAME]: start = X,Y and goal = X,Y (a vehicle's: X,Y,HEADING). */
    terraplan::apps::BenchQuery readQuery(const IniPlace &ws, const IniSection &section)
    {
        using terraplan::apps::parsePoint;
        terraplan::apps::BenchQuery q;
        q.name = section.name.substr(6);
        if (!terraplan::apps::isSafeName(q.name))
            throw std::invalid_argument(ws.file + ": [" + escapeText(section.name) +
                                        "]: query names use letters, digits, _ and -");
        for (const auto &kv : section.keys)
        {
            const IniPlace w = ws.at(kv);
            if (kv.name != "start" && kv.name != "goal")
                w.fail(kv.name, "unknown key (start, goal)");
            const bool start = kv.name == "start";
            try
            {
                const auto pose = terraplan::apps::parsePose(kv.value, kv.name);
                (start ? q.start : q.goal) = pose.point;
                (start ? q.startHeading : q.goalHeading) = pose.headingDegrees;
            }
            catch (const std::invalid_argument &e)
            {
                w.fail(kv.name, e.what());
            }
            (start ? q.startText : q.goalText) = kv.value;
        }
        if (q.startText.empty())
            ws.fail("start", "missing");
        if (q.goalText.empty())
            ws.fail("goal", "missing");
        return q;
    }

    /** [planner.NAME]: type = REGISTRY_NAME (default NAME), then PARAM = VALUE lines. */
    terraplan::apps::BenchPlanner readPlanner(const IniPlace &ws, const IniSection &section)
    {
        terraplan::apps::BenchPlanner p;
        p.section = section.name;
        p.name = section.name.substr(8);
        p.type = p.name;
        if (!terraplan::apps::isSafeName(p.name))
            throw std::invalid_argument(ws.file + ": [" + escapeText(section.name) +
                                        "]: planner names use letters, digits, _ and -");
        for (const auto &kv : section.keys)
        {
            if (kv.name == "type")
                p.type = kv.value;
            else
            {
                p.settings.push_back(kv.name + "=" + kv.value);
                p.lines.push_back(kv.line);
            }
        }
        return p;
    }

    /** A config while it is read: each section in turn, then what must be there. */
    class ConfigReader
    {
    public:
        explicit ConfigReader(const std::string &path) : base_(std::filesystem::path(path).parent_path().string())
        {
            c_.file = path;
            c_.problem.map.limits.overrideHint = "max_cells in [problem] or bench --max-cells N";
        }

        void read(const IniSection &section)
        {
            const std::string &name = section.name;
            const IniPlace ws{c_.file, name};
            if (name == "problem")
                readProblem(ws, section);
            else if (name == "benchmark")
                for (const auto &kv : section.keys)
                    readBenchmarkKey(ws.at(kv), kv, c_);  // all of [benchmark] has defaults
            else if (name.rfind("query.", 0) == 0)
                addQuery(ws, readQuery(ws, section), " ([problem] name and a [query.NAME])");
            else if (name == "planner")
                for (const auto &p : terraplan::apps::omplAppPlanners(ws, section.keys))
                    addPlanner(ws.at(p.line), p);
            else if (name.rfind("planner.", 0) == 0)
                addPlanner(ws, readPlanner(ws, section));
            else if (name == "vehicle")
            {
                c_.problem.vehicle = terraplan::apps::vehicleFromSection(section, c_.file, "vehicle");
                sawVehicle_ = true;
            }
            else
                throw std::invalid_argument(
                    c_.file + ": unknown section [" + escapeText(name) +
                    "] (problem, benchmark, query.NAME, planner.NAME, vehicle, or OMPL.app's planner)");
        }

        terraplan::apps::BenchConfig finish() const
        {
            const std::string &path = c_.file;
            if (!sawProblem_)
                throw std::invalid_argument(path + ": [problem] section missing");
            if (c_.queries.empty())
                throw std::invalid_argument(path +
                                            ": no query ([query.NAME] sections, or OMPL.app's start.x, start.y, "
                                            "goal.x, goal.y in [problem])");
            if (c_.planners.empty())
                throw std::invalid_argument(path + ": no planner ([planner.NAME] sections, or OMPL.app's [planner])");
            checkVehicle();
            return c_;
        }

    private:
        /** The vehicle against the queries and the planners: headings exactly for a vehicle, no
            grid planner for one, and one way of naming it. */
        void checkVehicle() const
        {
            using namespace terraplan::apps;
            const auto &vehicle = c_.problem.vehicle;
            if (sawVehicle_ && c_.vehicleLine > 0)
                IniPlace{c_.file, "problem", c_.vehicleLine}.fail(
                    "vehicle", "give vehicle = in [problem] or a [vehicle] section, not both");
            for (const auto &q : c_.queries)
            {
                const IniPlace w{c_.file, "query." + q.name};
                for (const auto &[heading, key, text, thetaLine] :
                     {std::tuple(q.startHeading, "start", q.startText, q.startThetaLine),
                      std::tuple(q.goalHeading, "goal", q.goalText, q.goalThetaLine)})
                {
                    if (heading && vehicle.isPoint() && thetaLine > 0)
                        IniPlace{c_.file, "problem", thetaLine}.fail(
                            std::string(key) + ".theta",
                            "not applicable: a heading needs an SE(2) vehicle ([vehicle] or [problem] vehicle = "
                            "car|FILE); the point robot's state is x, y");
                    if (heading && vehicle.isPoint())
                        w.fail(key, echoedText(text) +
                                        ": a heading is for a vehicle ([vehicle] or [problem] "
                                        "vehicle = car|FILE); the point robot takes X,Y");
                    if (!heading && !vehicle.isPoint())
                        w.fail(key, echoedText(text) + ": the " + vehicle.name +
                                        " needs a heading: X,Y,HEADING [deg] (0 = east, 90 = north, "
                                        "counter-clockwise)");
                }
            }
            for (const auto &p : c_.planners)  // the point refuses LatticeSE2
            {
                const std::string refusal = vehiclePlannerRefusal(p.type, vehicle);
                if (!refusal.empty())
                    throw std::invalid_argument(c_.file + (p.line > 0 ? ":" + std::to_string(p.line) : "") + ": [" +
                                                escapeText(p.section.empty() ? "planner." + p.name : p.section) +
                                                "]: " + refusal);
            }
        }

        /** [problem]: the problem keys (apps/ProblemKeys.h) and OMPL.app's (apps/OmplAppConfig.h). */
        void readProblem(const IniPlace &ws, const IniSection &section)
        {
            using namespace terraplan::apps;
            sawProblem_ = true;
            OmplAppProblem omplApp;
            for (const auto &kv : section.keys)
            {
                const IniPlace w = ws.at(kv);
                if (const ProblemKey *key = findIniProblemKey(kv.name))
                {
                    readIniProblemKey(w, *key, kv, base_, c_.problem);
                    if (key->kind == ProblemValueKind::VEHICLE)
                        c_.vehicleLine = kv.line;
                }
                else if (!omplApp.read(w, kv, c_))
                    w.fail(kv.name,
                           "unknown key (" + iniProblemKeyList() + "; OMPL.app's " + OMPL_APP_PROBLEM_KEYS + ")");
            }
            if (c_.problem.map.map.empty() && c_.problem.map.mask.empty())
                ws.fail("map", "missing: give map (and legend) or mask");
            if (const auto query = omplApp.query(ws))
                addQuery(ws, *query, "");
        }

        void addQuery(const IniPlace &ws, const terraplan::apps::BenchQuery &q, const std::string &why)
        {
            if (!queryNames_.insert(q.name).second)
                ws.fail("name", "query " + echoedText(q.name) + " named twice" + why);
            c_.queries.push_back(q);
        }

        void addPlanner(const IniPlace &w, const terraplan::apps::BenchPlanner &p)
        {
            if (!p.section.empty() && p.section != "planner" && plannerNames_.count(p.name))
                throw std::invalid_argument(c_.file + ": [" + escapeText(p.section) + "]: planner named twice");
            if (!plannerNames_.insert(p.name).second)
                w.fail(p.name, "planner named twice (give the instance another name)");
            if (!terraplan::ompl_ext::PlannerRegistry::instance().has(p.type))
                w.fail("type", "unknown planner " + echoedText(p.type) +
                                   "; valid planners: " + terraplan::apps::registeredPlanners());
            c_.planners.push_back(p);
        }

        terraplan::apps::BenchConfig c_;
        std::string base_;  ///< the config file's folder: relative paths are relative to it
        std::set<std::string> plannerNames_, queryNames_;
        bool sawProblem_{false};
        bool sawVehicle_{false};  ///< a [vehicle] section
    };
}  // namespace

bool terraplan::apps::isSafeName(const std::string &name)
{
    if (name.empty())
        return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
            return false;
    return true;
}

terraplan::apps::BenchConfig terraplan::apps::readBenchConfig(const std::string &path)
{
    ConfigReader reader(path);
    for (const auto &section : readIni(path))
        reader.read(section);
    return reader.finish();
}

terraplan::apps::Problem terraplan::apps::checkBenchConfig(const BenchConfig &config)
{
    Problem problem;
    try
    {
        problem = buildProblem(config.problem);
    }
    catch (const std::exception &e)
    {
        throw std::invalid_argument(config.file + ": [problem]: " + e.what());
    }
    if (config.costThreshold)
        problem.objective->setCostThreshold(ompl::base::Cost(*config.costThreshold));
    for (const auto &q : config.queries)
    {
        const IniPlace w{config.file, "query." + q.name};
        try
        {
            checkQueryPose(problem, {q.start, q.startHeading}, "start", q.startText);
        }
        catch (const std::invalid_argument &e)
        {
            w.fail("start", e.what());
        }
        try
        {
            checkQueryPose(problem, {q.goal, q.goalHeading}, "goal", q.goalText);
        }
        catch (const std::invalid_argument &e)
        {
            w.fail("goal", e.what());
        }
    }
    for (const auto &p : config.planners)
    {
        const IniPlace w{config.file, p.section.empty() ? "planner." + p.name : p.section, p.line};
        auto planner = ompl_ext::PlannerRegistry::instance().allocate(p.type, problem.si);
        // One setting at a time, so that an error names its line.
        for (std::size_t i = 0; i < p.settings.size(); ++i)
            try
            {
                ompl_ext::applySettings(*planner, {p.settings[i]});
            }
            catch (const ompl_ext::RegistryError &e)
            {
                w.at(i < p.lines.size() ? p.lines[i] : p.line).fail("parameter", e.what());
            }
    }
    return problem;
}

const char *terraplan::apps::benchConfigFormat()
{
    return R"(
config (INI; '#' or ';' starts a comment; paths relative to the config file):
  [problem]      map, legend (a file or paper), mask (or roads), weights, weight, nodata,
                 cell_size = DX[,DY] [m], dem, z_scale, z_offset, k_up, k_down, max_grade,
                 max_cells, cost = exact | paper | slope, warp = utm | none,
                 vehicle = car | point | FILE (a vehicle file; or a [vehicle] section, not both)
  [vehicle]      a vehicle file's keys (plan --help-vehicle): length, width, rear_overhang or
                 footprint, turning_radius, reverse, reverse_factor, max_grade, max_roll, name
  [query.NAME]   start = X,Y   goal = X,Y   (pixels: x = column, y = row; whole numbers
                 are the cell's centre, e.g. 8,30 is (8.5, 30.5)); with a vehicle
                 X,Y,HEADING (degrees, 0 = east, 90 = north, counter-clockwise); a vehicle
                 is planned by OMPL's planners only (not GridDijkstra, GridAStar, NIACO)
  [benchmark]    time_limit [s] (inf: none), memory_limit or mem_limit [MB], run_count,
                 seed, output (results folder), plots = true | false,
                 save_paths = none | all | shortest, isolate = ompl | all | none
                 (which planners run each run in a child process of its own, so that
                 a crash is that run's status Crash: ompl = all but terraplan's own)
  [planner.NAME] type = REGISTRY_NAME (default NAME), then PARAM = VALUE lines
OMPL.app's form (ompl_benchmark) is read too:
  [problem]      name = QUERY, start.x, start.y, goal.x, goal.y (pixels, as above),
                 start.theta, goal.theta (a vehicle's headings [rad], counter-clockwise from east),
                 objective = exact | paper | slope (as cost), objective.threshold (a cost),
                 threshold (<= 1e-6: the goal state), sampler = uniform
  [planner]      rrtconnect=  (a new instance; any case; kpiece, bkpiece, lbkpiece, spars2 as
                 in OMPL.app), rrtconnect.range=100 (a parameter of the last instance),
                 rrtconnect.name=wide (its name; unnamed instances: RRTConnect, RRTConnect_2, ...)
  refused, naming the key: world, robot (use map =), start.z,
  *.axis.*, volume.*, control, solution_length, problem.* in [planner], objective = length,
  max_min_clearance or mechanical_work
)";
}
