#include "apps/BenchConfig.h"

#include "apps/BenchRunKeys.h"
#include "apps/CommandLine.h"
#include "apps/Iterations.h"
#include "apps/PointText.h"
#include <terraplan/maps/TextEscape.h>
#include <terraplan/maps/TextFile.h>
#include <terraplan/maps/TextNumber.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace
{
    /** One key = value line, with its line number for messages. */
    struct Key
    {
        std::string first, second;  ///< key, value
        int line{0};
    };
    /** One [section] of the INI file: its keys in order (a section may be empty). */
    struct Section
    {
        std::string name;
        std::vector<Key> keys;
    };

    using terraplan::maps::escapeText;

    /** Config text as echoed in a message: quoted, control bytes escaped. */
    std::string echoed(const std::string &s)
    {
        return "'" + escapeText(s) + "'";
    }

    std::string trim(const std::string &s)
    {
        const auto a = s.find_first_not_of(" \t\r");
        if (a == std::string::npos)
            return "";
        return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
    }

    /** INI as OMPL.app's benchmark configs: [section], key = value, '#' or ';' comments.
        (Boost.PropertyTree's reader drops empty sections, which are meaningful here: a
        [planner.NAME] with default parameters.) */
    std::vector<Section> readIni(const std::string &path)
    {
        std::istringstream in(terraplan::maps::readTextFile(path, "config file"));
        if (in.str().find_first_not_of(" \t\r\n") == std::string::npos)
            throw std::invalid_argument(path +
                                        ": the config file is empty (it needs [problem], [query.NAME] and "
                                        "[planner.NAME] sections)");
        std::vector<Section> sections;
        std::string line;
        for (int lineNo = 1; std::getline(in, line); ++lineNo)
        {
            // A config is text: a control byte (a NUL, an ESC) is refused before it can reach a
            // key, a value or a planner parameter, and shown escaped.
            for (char ch : line)
                if ((static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\r') || ch == 0x7f)
                    throw std::invalid_argument(path + ":" + std::to_string(lineNo) + ": control byte " +
                                                escapeText(std::string(1, ch)) + " in " + echoed(line) +
                                                " (a config is text)");
            const auto comment = line.find_first_of("#;");
            line = trim(comment == std::string::npos ? line : line.substr(0, comment));
            if (line.empty())
                continue;
            const std::string where = path + ":" + std::to_string(lineNo) + ": ";
            if (line.front() == '[')
            {
                if (line.back() != ']' || line.size() < 3)
                    throw std::invalid_argument(where + echoed(line) + " is not a [section]");
                const std::string name = trim(line.substr(1, line.size() - 2));
                for (const auto &s : sections)
                    if (s.name == name)
                        throw std::invalid_argument(where + "section [" + escapeText(name) + "] appears twice");
                sections.push_back({name, {}});
                continue;
            }
            const auto eq = line.find('=');
            if (eq == std::string::npos)
                throw std::invalid_argument(where + echoed(line) + " is not key = value");
            if (sections.empty())
                throw std::invalid_argument(where + echoed(line) + " is outside any [section]");
            const std::string key = trim(line.substr(0, eq));
            if (key.empty())
                throw std::invalid_argument(where + "empty key");
            // OMPL.app's single [planner] section names a planner once per instance (rrtconnect=
            // twice is two RRTConnects).
            for (const auto &kv : sections.back().keys)
                if (kv.first == key && sections.back().name != "planner")
                    throw std::invalid_argument(where + "key " + echoed(key) + " appears twice in [" +
                                                escapeText(sections.back().name) + "]");
            sections.back().keys.push_back({key, trim(line.substr(eq + 1)), lineNo});
        }
        return sections;
    }

    struct Where
    {
        std::string file;
        std::string section;
        int line{0};  ///< of the key in hand, 0 if none
        /** Throws "FILE:LINE: [SECTION] KEY: PROBLEM" (no LINE if 0); \e problem escapes what it
            echoes itself. */
        [[noreturn]] void fail(const std::string &key, const std::string &problem) const
        {
            throw std::invalid_argument(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": [" +
                                        escapeText(section) + "] " + escapeText(key) + ": " + problem);
        }
        /** The same place at \e key's line. */
        Where at(const Key &key) const { return {file, section, key.line}; }
    };

    double number(const Where &w, const std::string &key, const std::string &text)
    {
        const auto v = terraplan::maps::parseFiniteNumber(text);
        if (!v)
            w.fail(key, echoed(text) + " is not a number");
        return *v;
    }

    /** A whole number from \e lo to 2^32 - 1 (the range of the unsigned 32-bit fields it fills). */
    std::uint32_t whole(const Where &w, const std::string &key, const std::string &text, std::uint32_t lo)
    {
        const auto v = terraplan::apps::parseWhole(text, lo, 4294967295u);
        if (!v)
            w.fail(key, echoed(text) + " is not a whole number from " + std::to_string(lo) + " to 4294967295");
        return static_cast<std::uint32_t>(*v);
    }

    bool safeName(const std::string &s)
    {
        if (s.empty())
            return false;
        for (char c : s)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
                return false;
        return true;
    }

    std::string resolve(const std::string &base, const std::string &p)
    {
        if (p.empty() || std::filesystem::path(p).is_absolute())
            return p;
        return (std::filesystem::path(base) / p).lexically_normal().string();
    }
}  // namespace

namespace
{
    const char *const PROBLEM_KEYS =
        "map, legend, mask, weights, weight, nodata, cell_size, dem, z_scale, z_offset, k_up, k_down, max_grade, "
        "max_cells, cost; OMPL.app's name, start.x, start.y, goal.x, goal.y, objective, objective.threshold, "
        "threshold, sampler";
    const char *const BENCHMARK_KEYS =
        "time_limit, memory_limit (or OMPL.app's mem_limit), run_count, seed, output, iterations, simplify, plots, "
        "save_paths";

    /** Why an OMPL.app [problem] key has no meaning here (empty: it is not one of OMPL.app's). */
    std::string omplAppRefusal(const std::string &k)
    {
        if (k == "world" || k == "robot")
            return "not applicable: OMPL.app's meshes; terraplan plans for a point vehicle on a raster (give map = "
                   "ROADS.png and legend = ..., or mask = ..., instead)";
        if (k == "start.theta" || k == "goal.theta" || k.rfind("start.axis.", 0) == 0 || k.rfind("goal.axis.", 0) == 0)
            return "not applicable: a heading needs an SE(2) vehicle, which terraplan does not have yet (a state is "
                   "a point x, y)";
        if (k == "start.z" || k == "goal.z")
            return "not applicable: a state is a point x, y on the raster (the height comes from the dem)";
        if (k.rfind("volume.", 0) == 0)
            return "not applicable: the bounds are the raster's, [0, width) x [0, height) pixels";
        if (k == "control")
            return "not applicable: terraplan has no kinodynamic systems (geometric planning only)";
        if (k == "solution_length")
            return "not supported (use objective.threshold for optimising planners)";
        if (k == "longest_valid_segment_fraction" || k.rfind("projection.", 0) == 0)
            return "not applicable: motions are checked exactly, cell by cell, by terraplan's motion validator";
        return "";
    }

    /** OMPL.app's lower-case planner names that are not the registry name in lower case. */
    std::string registryName(const std::string &lower)
    {
        static const std::map<std::string, std::string> ALIASES = {
            {"kpiece", "KPIECE1"}, {"bkpiece", "BKPIECE1"}, {"lbkpiece", "LBKPIECE1"}, {"spars2", "SPARStwo"}};
        const auto alias = ALIASES.find(lower);
        if (alias != ALIASES.end())
            return alias->second;
        for (const auto &n : terraplan::ompl_ext::PlannerRegistry::instance().names())
        {
            std::string l = n;
            std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
            if (l == lower)
                return n;
        }
        return "";
    }

    std::string validPlanners()
    {
        std::string names;
        for (const auto &n : terraplan::ompl_ext::PlannerRegistry::instance().names())
            names += (names.empty() ? "" : ", ") + n;
        return names;
    }

    /** One planner instance of OMPL.app's [planner] section, while it is read. */
    struct Instance
    {
        terraplan::apps::BenchPlanner planner;
        bool named{false};  ///< by NAME.name = ...
        int line{0};
    };

    /** OMPL.app's [planner] section, in its order: "NAME=" makes an instance of NAME (any case;
        kpiece, bkpiece, lbkpiece, spars2 as OMPL.app names them), "NAME.PARAM=VALUE" sets PARAM of
        the last instance of NAME (making one if there is none), "NAME.name=X" names it. */
    std::vector<Instance> omplAppPlanners(const Where &section, const std::vector<Key> &keys)
    {
        std::vector<Instance> out;
        for (const auto &kv : keys)
        {
            const Where w = section.at(kv);
            std::string k = kv.first;
            std::transform(k.begin(), k.end(), k.begin(), [](unsigned char c) { return std::tolower(c); });
            if (k.rfind("problem.", 0) == 0)
                w.fail(kv.first,
                       "not supported: every planner here runs the one problem of [problem] (OMPL.app's "
                       "per-planner problem settings, such as problem.sampler, do not apply)");
            const auto dot = k.find('.');
            const std::string lower = k.substr(0, dot);
            const std::string type = registryName(lower);
            if (type.empty())
                w.fail(kv.first, "unknown planner " + echoed(lower) +
                                     " (names are case-insensitive); valid planners: " + validPlanners());
            if (dot == std::string::npos)
            {
                if (!kv.second.empty())
                    w.fail(kv.first, "a planner line has no value (" + lower + "=); its parameters are " + lower +
                                         ".PARAM = VALUE");
                out.push_back({{"", type, {}, {}, kv.line, "planner"}, false, kv.line});
                continue;
            }
            const std::string param = kv.first.substr(dot + 1);
            auto last =
                std::find_if(out.rbegin(), out.rend(), [&](const Instance &i) { return i.planner.type == type; });
            if (last == out.rend())
            {
                out.push_back({{"", type, {}, {}, kv.line, "planner"}, false, kv.line});
                last = out.rbegin();
            }
            if (param == "name")
            {
                if (!safeName(kv.second))
                    w.fail(kv.first, echoed(kv.second) + ": planner names use letters, digits, _ and -");
                last->planner.name = kv.second;
                last->named = true;
            }
            else
            {
                last->planner.settings.push_back(param + "=" + kv.second);
                last->planner.lines.push_back(kv.line);
            }
        }
        // Unnamed instances: the registry name, then NAME_2, NAME_3, ... (logs, the table and the
        // pictures tell configurations apart by name).
        std::map<std::string, int> count;
        for (auto &i : out)
            if (!i.named)
            {
                const int n = ++count[i.planner.type];
                i.planner.name = n == 1 ? i.planner.type : i.planner.type + "_" + std::to_string(n);
            }
        return out;
    }
}  // namespace

terraplan::apps::BenchConfig terraplan::apps::readBenchConfig(const std::string &path)
{
    BenchConfig c;
    c.file = path;
    c.problem.map.limits.overrideHint = "max_cells in [problem] or bench --max-cells N";
    const auto sections = readIni(path);
    const std::string base = std::filesystem::path(path).parent_path().string();
    std::set<std::string> plannerNames, queryNames;
    bool sawProblem = false, sawBenchmark = false;
    auto addPlanner = [&](const Where &w, const BenchPlanner &p)
    {
        if (!plannerNames.insert(p.name).second)
            w.fail(p.name, "planner named twice (give the instance another name)");
        if (!ompl_ext::PlannerRegistry::instance().has(p.type))
            w.fail("type", "unknown planner " + echoed(p.type) + "; valid planners: " + validPlanners());
        c.planners.push_back(p);
    };
    for (const auto &section : sections)
    {
        const std::string &name = section.name;
        const Where ws{path, name};
        if (name == "problem")
        {
            sawProblem = true;
            auto &p = c.problem;
            // OMPL.app's one query: name, start.x, start.y, goal.x, goal.y.
            std::map<std::string, std::pair<std::string, int>> single;
            for (const auto &kv : section.keys)
            {
                const Where w = ws.at(kv);
                const std::string &k = kv.first;
                const std::string &v = kv.second;
                if (k == "map")
                    p.map.map = resolve(base, v);
                else if (k == "legend")
                    p.map.legend = v == "paper" ? v : resolve(base, v);
                else if (k == "mask" || k == "roads")
                    p.map.mask = resolve(base, v);
                else if (k == "weights")
                    p.map.weights = resolve(base, v);
                else if (k == "weight")
                    p.map.weight = static_cast<float>(number(w, k, v));
                else if (k == "nodata")
                    p.map.noData = number(w, k, v);
                else if (k == "cell_size")
                    p.map.cellSize = number(w, k, v);
                else if (k == "dem")
                    p.dem = resolve(base, v);
                else if (k == "z_scale")
                    p.demOptions.zScale = number(w, k, v);
                else if (k == "z_offset")
                    p.demOptions.zOffset = number(w, k, v);
                else if (k == "k_up")
                    p.slope.kUp = number(w, k, v);
                else if (k == "k_down")
                    p.slope.kDown = number(w, k, v);
                else if (k == "max_grade")
                    p.slope.maxGrade = number(w, k, v);
                else if (k == "max_cells")
                {
                    p.map.limits.maxCells = parseWhole(v, 1, terraplan::maps::MAX_INDEXABLE_CELLS);
                    if (!p.map.limits.maxCells)
                        w.fail(k, echoed(v) + " is not a whole number from 1 to " +
                                      std::to_string(terraplan::maps::MAX_INDEXABLE_CELLS));
                }
                else if (k == "cost" || k == "objective")
                {
                    // OMPL.app's objective names its objectives; ours are the cost models.
                    if (k == "objective" && (v == "length" || v == "max_min_clearance" || v == "mechanical_work"))
                        w.fail(k, echoed(v) +
                                      " is not offered: terraplan's objectives are the road costs exact, "
                                      "paper and slope (exact: the path length weighted by the road "
                                      "under it)");
                    if (v != "exact" && v != "paper" && v != "slope")
                        w.fail(k, echoed(v) + " is not exact, paper or slope");
                    if (!p.cost.empty() && p.cost != v)
                        w.fail(k, "cost and objective disagree");
                    p.cost = v;
                }
                else if (k == "objective.threshold")
                {
                    const double t = number(w, k, v);
                    if (!(t >= 0))
                        w.fail(k, echoed(v) + " is not a cost >= 0");
                    c.costThreshold = t;
                }
                else if (k == "threshold")
                {
                    // OMPL.app's goal threshold (default 1e-6); terraplan's goal is the goal state.
                    const double t = number(w, k, v);
                    if (!(t >= 0 && t <= 1e-6))
                        w.fail(k, echoed(v) +
                                      ": a goal region is not supported (the goal is the goal state; "
                                      "a threshold up to 1e-6 is accepted as that)");
                }
                else if (k == "sampler")
                {
                    if (v != "uniform")
                        w.fail(k, echoed(v) + " is not supported (only uniform, OMPL's default)");
                }
                else if (k == "name" || k == "start.x" || k == "start.y" || k == "goal.x" || k == "goal.y")
                    single[k] = {v, kv.line};
                else if (!omplAppRefusal(k).empty())
                    w.fail(k, omplAppRefusal(k));
                else
                    w.fail(k, std::string("unknown key (") + PROBLEM_KEYS + ")");
            }
            if (p.map.map.empty() && p.map.mask.empty())
                ws.fail("map", "missing: give map (and legend) or mask");
            if (!single.empty())
            {
                for (const char *k : {"start.x", "start.y", "goal.x", "goal.y"})
                    if (!single.count(k))
                        ws.fail(k, single.size() == 1 && single.count("name")
                                       ? "missing: name names the query of start.x, start.y, goal.x, goal.y "
                                         "([query.NAME] sections are named by their section)"
                                       : "missing (start.x, start.y, goal.x and goal.y go together)");
                BenchQuery q;
                q.name = single.count("name") ? single["name"].first : std::filesystem::path(path).stem().string();
                if (!safeName(q.name))
                {
                    if (single.count("name"))
                        ws.at({"", "", single["name"].second})
                            .fail("name", echoed(q.name) + ": query names use letters, digits, _ and -");
                    q.name = "query";
                }
                // As start = X,Y: whole numbers are a cell's centre, others continuous pixel
                // coordinates (x = column, y = row).
                q.startText = single["start.x"].first + "," + single["start.y"].first;
                q.goalText = single["goal.x"].first + "," + single["goal.y"].first;
                try
                {
                    q.start = parsePoint(q.startText, "start");
                }
                catch (const std::invalid_argument &e)
                {
                    ws.at({"", "", single["start.x"].second}).fail("start.x, start.y", e.what());
                }
                try
                {
                    q.goal = parsePoint(q.goalText, "goal");
                }
                catch (const std::invalid_argument &e)
                {
                    ws.at({"", "", single["goal.x"].second}).fail("goal.x, goal.y", e.what());
                }
                if (!queryNames.insert(q.name).second)
                    ws.fail("name", "query " + echoed(q.name) + " named twice");
                c.queries.push_back(q);
            }
        }
        else if (name == "benchmark")
        {
            sawBenchmark = true;
            for (const auto &kv : section.keys)
            {
                const Where w = ws.at(kv);
                const std::string &k = kv.first;
                const std::string &v = kv.second;
                if (k == "time_limit")
                {
                    const auto seconds = parseTimeLimit(v);
                    if (!seconds)
                        w.fail(k, echoed(v) + " is not " + TIME_LIMIT_RULE);
                    c.timeLimit = *seconds;
                }
                else if (k == "memory_limit" || k == "mem_limit")
                {
                    const auto m = terraplan::maps::parseFiniteNumber(v);
                    if (!m || !(*m > 0))
                        w.fail(k, echoed(v) + " is not a number of megabytes > 0");
                    c.memoryLimit = *m;
                }
                else if (k == "run_count")
                {
                    c.runCount = whole(w, k, v, 1);
                }
                else if (k == "seed")
                    c.seed = whole(w, k, v, 0);
                else if (k == "output")
                    c.output = v;
                else if (k == "iterations")
                {
                    const auto n = parseIterations(v);
                    if (!n)
                        w.fail(k, echoed(v) + " is not a whole number from 1 to " + std::to_string(MAX_ITERATIONS));
                    c.iterations = *n;
                }
                else if (k == "simplify" || k == "plots")
                {
                    const auto on = parseSwitch(v);
                    if (!on)
                        w.fail(k, echoed(v) + " is not true or false");
                    (k == "simplify" ? c.simplify : c.plots) = *on;
                }
                else if (k == "save_paths")
                {
                    // OMPL.app: none (default), all, shortest (or best).
                    if (v != "none" && v != "all" && v != "shortest" && v != "best")
                        w.fail(k, echoed(v) + " is not none, all or shortest");
                    c.savePaths = v == "best" ? "shortest" : v;
                }
                else
                    w.fail(k, std::string("unknown key (") + BENCHMARK_KEYS + ")");
            }
        }
        else if (name.rfind("query.", 0) == 0)
        {
            BenchQuery q;
            q.name = name.substr(6);
            if (!safeName(q.name))
                throw std::invalid_argument(path + ": [" + escapeText(name) +
                                            "]: query names use letters, digits, _ and -");
            for (const auto &kv : section.keys)
            {
                const Where w = ws.at(kv);
                const std::string &k = kv.first;
                const std::string &v = kv.second;
                try
                {
                    if (k == "start")
                    {
                        q.start = parsePoint(v, "start");
                        q.startText = v;
                    }
                    else if (k == "goal")
                    {
                        q.goal = parsePoint(v, "goal");
                        q.goalText = v;
                    }
                    else
                        w.fail(k, "unknown key (start, goal)");
                }
                catch (const std::invalid_argument &e)
                {
                    if (std::string(e.what()).rfind(path, 0) == 0)
                        throw;
                    w.fail(k, e.what());
                }
            }
            if (q.startText.empty())
                ws.fail("start", "missing");
            if (q.goalText.empty())
                ws.fail("goal", "missing");
            if (!queryNames.insert(q.name).second)
                ws.fail("name", "query " + echoed(q.name) + " named twice ([problem] name and a [query.NAME])");
            c.queries.push_back(q);
        }
        else if (name == "planner")
        {
            for (const auto &i : omplAppPlanners(ws, section.keys))
                addPlanner(ws.at({"", "", i.line}), i.planner);
        }
        else if (name.rfind("planner.", 0) == 0)
        {
            BenchPlanner p;
            p.section = name;
            p.name = name.substr(8);
            p.type = p.name;
            if (!safeName(p.name))
                throw std::invalid_argument(path + ": [" + escapeText(name) +
                                            "]: planner names use letters, digits, _ and -");
            if (plannerNames.count(p.name))
                throw std::invalid_argument(path + ": [" + escapeText(name) + "]: planner named twice");
            for (const auto &kv : section.keys)
            {
                if (kv.first == "type")
                    p.type = kv.second;
                else
                {
                    p.settings.push_back(kv.first + "=" + kv.second);
                    p.lines.push_back(kv.line);
                }
            }
            addPlanner(ws, p);
        }
        else
            throw std::invalid_argument(path + ": unknown section [" + escapeText(name) +
                                        "] (problem, benchmark, query.NAME, planner.NAME, or OMPL.app's planner)");
    }
    if (!sawProblem)
        throw std::invalid_argument(path + ": [problem] section missing");
    (void)sawBenchmark;  // all of [benchmark] has defaults
    if (c.queries.empty())
        throw std::invalid_argument(path +
                                    ": no query ([query.NAME] sections, or OMPL.app's start.x, start.y, goal.x, "
                                    "goal.y in [problem])");
    if (c.planners.empty())
        throw std::invalid_argument(path + ": no planner ([planner.NAME] sections, or OMPL.app's [planner])");
    return c;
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
        const Where w{config.file, "query." + q.name};
        try
        {
            checkPoint(problem, q.start, "start");
        }
        catch (const std::invalid_argument &e)
        {
            w.fail("start", e.what());
        }
        try
        {
            checkPoint(problem, q.goal, "goal");
        }
        catch (const std::invalid_argument &e)
        {
            w.fail("goal", e.what());
        }
    }
    for (const auto &p : config.planners)
    {
        const Where w{config.file, p.section.empty() ? "planner." + p.name : p.section, p.line};
        auto planner = ompl_ext::PlannerRegistry::instance().allocate(p.type, problem.si);
        // One setting at a time, so that an error names its line.
        for (std::size_t i = 0; i < p.settings.size(); ++i)
            try
            {
                ompl_ext::applySettings(*planner, {p.settings[i]});
            }
            catch (const ompl_ext::RegistryError &e)
            {
                Where at = w;
                at.line = i < p.lines.size() ? p.lines[i] : p.line;
                at.fail("parameter", e.what());
            }
    }
    return problem;
}

const char *terraplan::apps::benchConfigFormat()
{
    return R"(
config (INI; '#' or ';' starts a comment; paths relative to the config file):
  [problem]      map, legend (a file or paper), mask (or roads), weights, weight, nodata,
                 cell_size [m], dem, z_scale, z_offset, k_up, k_down, max_grade,
                 max_cells, cost = exact | paper | slope
  [query.NAME]   start = X,Y   goal = X,Y   (pixels: x = column, y = row; whole numbers
                 are the cell's centre, e.g. 8,30 is (8.5, 30.5))
  [benchmark]    time_limit [s] (inf: none), memory_limit or mem_limit [MB], run_count,
                 seed, output (results folder), plots = true | false,
                 save_paths = none | all | shortest
  [planner.NAME] type = REGISTRY_NAME (default NAME), then PARAM = VALUE lines
OMPL.app's form (ompl_benchmark) is read too:
  [problem]      name = QUERY, start.x, start.y, goal.x, goal.y (pixels, as above),
                 objective = exact | paper | slope (as cost), objective.threshold (a cost),
                 threshold (<= 1e-6: the goal state), sampler = uniform
  [planner]      rrtconnect=  (a new instance; any case; kpiece, bkpiece, lbkpiece, spars2 as
                 in OMPL.app), rrtconnect.range=100 (a parameter of the last instance),
                 rrtconnect.name=wide (its name; unnamed instances: RRTConnect, RRTConnect_2, ...)
  refused, naming the key: world, robot (use map =), start.theta, goal.theta, start.z,
  *.axis.*, volume.*, control, solution_length, problem.* in [planner], objective = length,
  max_min_clearance or mechanical_work
)";
}
