#include "apps/BenchConfig.h"

#include "apps/CommandLine.h"
#include "apps/Query.h"
#include <terraplan/maps/TextEscape.h>
#include <terraplan/maps/TextFile.h>
#include <terraplan/maps/TextNumber.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace
{
    /** One [section] of the INI file: its keys in order (a section may be empty). */
    struct Section
    {
        std::string name;
        std::vector<std::pair<std::string, std::string>> keys;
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
            for (const auto &kv : sections.back().keys)
                if (kv.first == key)
                    throw std::invalid_argument(where + "key " + echoed(key) + " appears twice in [" +
                                                escapeText(sections.back().name) + "]");
            sections.back().keys.emplace_back(key, trim(line.substr(eq + 1)));
        }
        return sections;
    }

    struct Where
    {
        const std::string &file;
        std::string section;
        /** Throws "FILE: [SECTION] KEY: PROBLEM"; \e problem escapes what it echoes itself. */
        [[noreturn]] void fail(const std::string &key, const std::string &problem) const
        {
            throw std::invalid_argument(file + ": [" + escapeText(section) + "] " + escapeText(key) + ": " + problem);
        }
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

terraplan::apps::BenchConfig terraplan::apps::readBenchConfig(const std::string &path)
{
    BenchConfig c;
    c.file = path;
    c.problem.map.limits.overrideHint = "max_cells in [problem] or bench --max-cells N";
    const auto sections = readIni(path);
    const std::string base = std::filesystem::path(path).parent_path().string();
    std::set<std::string> plannerNames;
    bool sawProblem = false, sawBenchmark = false;
    for (const auto &section : sections)
    {
        const std::string &name = section.name;
        const Where w{path, name};
        if (name == "problem")
        {
            sawProblem = true;
            auto &p = c.problem;
            for (const auto &kv : section.keys)
            {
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
                else if (k == "cost")
                {
                    if (v != "exact" && v != "paper" && v != "slope")
                        w.fail(k, echoed(v) + " is not exact, paper or slope");
                    p.cost = v;
                }
                else
                    w.fail(k,
                           "unknown key (map, legend, mask, weights, weight, nodata, cell_size, dem, z_scale, "
                           "z_offset, k_up, k_down, max_grade, max_cells, cost)");
            }
            if (p.map.map.empty() && p.map.mask.empty())
                w.fail("map", "missing: give map (and legend) or mask");
        }
        else if (name == "benchmark")
        {
            sawBenchmark = true;
            for (const auto &kv : section.keys)
            {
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
                else if (k == "plots")
                {
                    if (v == "true" || v == "yes" || v == "1")
                        c.plots = true;
                    else if (v == "false" || v == "no" || v == "0")
                        c.plots = false;
                    else
                        w.fail(k, echoed(v) + " is not true or false");
                }
                else
                    w.fail(k, "unknown key (time_limit, memory_limit, mem_limit, run_count, seed, output, plots)");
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
                w.fail("start", "missing");
            if (q.goalText.empty())
                w.fail("goal", "missing");
            c.queries.push_back(q);
        }
        else if (name.rfind("planner.", 0) == 0)
        {
            BenchPlanner p;
            p.name = name.substr(8);
            p.type = p.name;
            if (!safeName(p.name))
                throw std::invalid_argument(path + ": [" + escapeText(name) +
                                            "]: planner names use letters, digits, _ and -");
            if (!plannerNames.insert(p.name).second)
                throw std::invalid_argument(path + ": [" + escapeText(name) + "]: planner named twice");
            for (const auto &kv : section.keys)
            {
                if (kv.first == "type")
                    p.type = kv.second;
                else
                    p.settings.push_back(kv.first + "=" + kv.second);
            }
            if (!ompl_ext::PlannerRegistry::instance().has(p.type))
            {
                std::string names;
                for (const auto &n : ompl_ext::PlannerRegistry::instance().names())
                    names += (names.empty() ? "" : ", ") + n;
                w.fail("type", "unknown planner " + echoed(p.type) + "; valid planners: " + names);
            }
            c.planners.push_back(p);
        }
        else
            throw std::invalid_argument(path + ": unknown section [" + escapeText(name) +
                                        "] (problem, benchmark, query.NAME, planner.NAME)");
    }
    if (!sawProblem)
        throw std::invalid_argument(path + ": [problem] section missing");
    (void)sawBenchmark;  // all of [benchmark] has defaults
    if (c.queries.empty())
        throw std::invalid_argument(path + ": no [query.NAME] section");
    if (c.planners.empty())
        throw std::invalid_argument(path + ": no [planner.NAME] section");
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
        const Where w{config.file, "planner." + p.name};
        auto planner = ompl_ext::PlannerRegistry::instance().allocate(p.type, problem.si);
        try
        {
            ompl_ext::applySettings(*planner, p.settings);
        }
        catch (const ompl_ext::RegistryError &e)
        {
            w.fail(p.settings.empty() ? "type" : "parameter", e.what());
        }
    }
    return problem;
}
