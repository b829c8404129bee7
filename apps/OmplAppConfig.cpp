#include "apps/OmplAppConfig.h"

#include "apps/PointText.h"
#include "apps/ProblemKeys.h"
#include <terraplan/maps/TextNumber.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

const char *const terraplan::apps::OMPL_APP_PROBLEM_KEYS =
    "name, start.x, start.y, goal.x, goal.y, objective, objective.threshold, threshold, sampler";

namespace
{
    using terraplan::apps::echoedText;
    using terraplan::apps::IniKey;
    using terraplan::apps::IniPlace;

    /** Why an OMPL.app [problem] key has no meaning here (empty: it is not one of OMPL.app's). */
    std::string refusal(const std::string &k)
    {
        if (k == "world" || k == "robot")
            return "not applicable: OMPL.app's meshes; terraplan plans for a point vehicle on a raster (give map = "
                   "ROADS.png and legend = ..., or mask = ..., instead)";
        if (k.rfind("start.axis.", 0) == 0 || k.rfind("goal.axis.", 0) == 0)
            return "not applicable: a vehicle's heading is start.theta, goal.theta [rad] (SE(2)); axis-angle "
                   "rotations are SE(3)'s";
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

    double number(const IniPlace &w, const IniKey &kv)
    {
        const auto v = terraplan::maps::parseFiniteNumber(kv.value);
        if (!v)
            w.fail(kv.name, echoedText(kv.value) + " is not a number");
        return *v;
    }

    /** objective (OMPL.app names its objectives; ours are the cost models), as cost. */
    void readObjective(const IniPlace &w, const IniKey &kv, terraplan::apps::ProblemSpec &problem)
    {
        const std::string &v = kv.value;
        if (v == "length" || v == "max_min_clearance" || v == "mechanical_work")
            w.fail(kv.name, echoedText(v) +
                                " is not offered: terraplan's objectives are the road costs exact, paper and slope "
                                "(exact: the path length weighted by the road under it)");
        terraplan::apps::readIniProblemKey(w, *terraplan::apps::findIniProblemKey("cost"), kv, "", problem);
    }

    /** objective.threshold, threshold or sampler; false for other keys. */
    bool readSetting(const IniPlace &w, const IniKey &kv, terraplan::apps::BenchConfig &config)
    {
        if (kv.name == "objective.threshold")
        {
            const double t = number(w, kv);
            if (!(t >= 0))
                w.fail(kv.name, echoedText(kv.value) + " is not a cost >= 0");
            config.costThreshold = t;
        }
        else if (kv.name == "threshold")
        {
            // OMPL.app's goal threshold (default 1e-6); terraplan's goal is the goal state.
            const double t = number(w, kv);
            if (!(t >= 0 && t <= 1e-6))
                w.fail(kv.name, echoedText(kv.value) +
                                    ": a goal region is not supported (the goal is the goal state; a threshold up to "
                                    "1e-6 is accepted as that)");
        }
        else if (kv.name == "sampler")
        {
            if (kv.value != "uniform")
                w.fail(kv.name, echoedText(kv.value) + " is not supported (only uniform, OMPL's default)");
        }
        else
            return false;
        return true;
    }
}  // namespace

bool terraplan::apps::OmplAppProblem::read(const IniPlace &place, const IniKey &key, BenchConfig &config)
{
    const std::string &k = key.name;
    if (k == "objective")
        readObjective(place, key, config.problem);
    else if (readSetting(place, key, config))
        return true;
    else if (k == "name" || k == "start.x" || k == "start.y" || k == "goal.x" || k == "goal.y" || k == "start.theta" ||
             k == "goal.theta")
        query_[k] = {key.value, key.line};
    else if (!refusal(k).empty())
        place.fail(k, refusal(k));
    else
        return false;
    return true;
}

std::optional<terraplan::apps::BenchQuery> terraplan::apps::OmplAppProblem::query(const IniPlace &section) const
{
    if (query_.empty())
        return std::nullopt;
    for (const char *k : {"start.x", "start.y", "goal.x", "goal.y"})
        if (!query_.count(k))
            section.fail(k, query_.size() == 1 && query_.count("name")
                                ? "missing: name names the query of start.x, start.y, goal.x, goal.y ([query.NAME] "
                                  "sections are named by their section)"
                                : "missing (start.x, start.y, goal.x and goal.y go together)");
    const auto value = [&](const char *k) { return query_.at(k).first; };
    const auto line = [&](const char *k) { return query_.at(k).second; };
    BenchQuery q;
    q.name = query_.count("name") ? value("name") : std::filesystem::path(section.file).stem().string();
    if (!isSafeName(q.name))
    {
        if (query_.count("name"))
            section.at(line("name")).fail("name", echoedText(q.name) + ": query names use letters, digits, _ and -");
        q.name = "query";
    }
    // As start = X,Y: whole numbers are a cell's centre, others continuous pixel coordinates
    // (x = column, y = row).
    q.startText = value("start.x") + "," + value("start.y");
    q.goalText = value("goal.x") + "," + value("goal.y");
    try
    {
        q.start = parsePoint(q.startText, "start");
    }
    catch (const std::invalid_argument &e)
    {
        section.at(line("start.x")).fail("start.x, start.y", e.what());
    }
    try
    {
        q.goal = parsePoint(q.goalText, "goal");
    }
    catch (const std::invalid_argument &e)
    {
        section.at(line("goal.x")).fail("goal.x, goal.y", e.what());
    }
    // OMPL.app's SE(2) headings [rad], counter-clockwise from x, as terraplan's (degrees, 0 = east,
    // counter-clockwise as the map is seen): a vehicle's query.
    struct Heading
    {
        const char *key;
        std::optional<double> &heading;
        std::string &text;
        int &line;
    };
    for (const Heading &h : {Heading{"start.theta", q.startHeading, q.startText, q.startThetaLine},
                             Heading{"goal.theta", q.goalHeading, q.goalText, q.goalThetaLine}})
    {
        const char *key = h.key;
        auto &heading = h.heading;
        auto &text = h.text;
        if (!query_.count(key))
            continue;
        const auto theta = maps::parseFiniteNumber(value(key));
        if (!theta)
            section.at(line(key)).fail(key, echoedText(value(key)) + " is not a number (radians)");
        heading = *theta * (180.0 / M_PI);
        h.line = line(key);
        std::ostringstream degrees;
        degrees << std::setprecision(15) << *heading;
        text += "," + degrees.str();
    }
    return q;
}

namespace
{
    std::string lowerCase(std::string s)
    {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
        return s;
    }

    /** The registry name of OMPL.app's lower-case planner name (empty if none): kpiece, bkpiece,
        lbkpiece, spars2 are not the registry name in lower case; the others are. */
    std::string registryName(const std::string &lower)
    {
        static const std::map<std::string, std::string> ALIASES = {
            {"kpiece", "KPIECE1"}, {"bkpiece", "BKPIECE1"}, {"lbkpiece", "LBKPIECE1"}, {"spars2", "SPARStwo"}};
        const auto alias = ALIASES.find(lower);
        if (alias != ALIASES.end())
            return alias->second;
        for (const auto &n : terraplan::ompl_ext::PlannerRegistry::instance().names())
            if (lowerCase(n) == lower)
                return n;
        return "";
    }

    /** One planner instance of OMPL.app's [planner] section, while it is read. */
    struct Instance
    {
        terraplan::apps::BenchPlanner planner;
        bool named{false};  ///< by NAME.name = ...
    };

    /** The registry name of the planner \e kv is about. */
    std::string plannerType(const IniPlace &w, const IniKey &kv, const std::string &lower)
    {
        if (lower.rfind("problem.", 0) == 0)
            w.fail(kv.name,
                   "not supported: every planner here runs the one problem of [problem] (OMPL.app's "
                   "per-planner problem settings, such as problem.sampler, do not apply)");
        const std::string name = lower.substr(0, lower.find('.'));
        const std::string type = registryName(name);
        if (type.empty())
            w.fail(kv.name, "unknown planner " + echoedText(name) + " (names are case-insensitive); valid planners: " +
                                terraplan::apps::registeredPlanners());
        return type;
    }

    /** "NAME.PARAM=VALUE" (PARAM: \e param) into the last instance of \e type, made if none. */
    void setParam(std::vector<Instance> &out, const IniPlace &w, const IniKey &kv, const std::string &type,
                  const std::string &param)
    {
        auto last = std::find_if(out.rbegin(), out.rend(), [&](const Instance &i) { return i.planner.type == type; });
        if (last == out.rend())
        {
            out.push_back({{"", type, {}, {}, kv.line, "planner"}, false});
            last = out.rbegin();
        }
        if (param == "name")
        {
            if (!terraplan::apps::isSafeName(kv.value))
                w.fail(kv.name, echoedText(kv.value) + ": planner names use letters, digits, _ and -");
            last->planner.name = kv.value;
            last->named = true;
        }
        else
        {
            last->planner.settings.push_back(param + "=" + kv.value);
            last->planner.lines.push_back(kv.line);
        }
    }
}  // namespace

std::vector<terraplan::apps::BenchPlanner> terraplan::apps::omplAppPlanners(const IniPlace &section,
                                                                            const std::vector<IniKey> &keys)
{
    std::vector<Instance> out;
    for (const auto &kv : keys)
    {
        const IniPlace w = section.at(kv);
        const std::string lower = lowerCase(kv.name);
        const std::string type = plannerType(w, kv, lower);
        const auto dot = lower.find('.');
        if (dot != std::string::npos)
            setParam(out, w, kv, type, kv.name.substr(dot + 1));
        else if (!kv.value.empty())
            w.fail(kv.name,
                   "a planner line has no value (" + lower + "=); its parameters are " + lower + ".PARAM = VALUE");
        else
            out.push_back({{"", type, {}, {}, kv.line, "planner"}, false});
    }
    // Unnamed instances: the registry name, then NAME_2, NAME_3, ... (logs, the table and the
    // pictures tell configurations apart by name).
    std::map<std::string, int> count;
    std::vector<BenchPlanner> planners;
    for (auto &i : out)
    {
        if (!i.named)
        {
            const int n = ++count[i.planner.type];
            i.planner.name = n == 1 ? i.planner.type : i.planner.type + "_" + std::to_string(n);
        }
        planners.push_back(i.planner);
    }
    return planners;
}

std::string terraplan::apps::registeredPlanners()
{
    std::string names;
    for (const auto &n : ompl_ext::PlannerRegistry::instance().names())
        names += (names.empty() ? "" : ", ") + n;
    return names;
}
