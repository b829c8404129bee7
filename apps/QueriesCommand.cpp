#include "apps/QueriesCommand.h"

#include "apps/Interrupt.h"
#include "apps/PathFile.h"
#include "apps/Phase.h"
#include "apps/SharedGoals.h"
#include <terraplan/maps/TextEscape.h>
#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>

#include <ompl/util/RandomNumbers.h>

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
    using namespace terraplan;
    using namespace terraplan::apps;

    /** One output folder of --queries (--path DIR or --image DIR): its files go in by query stem. */
    struct OutputFolder
    {
        std::string option;     ///< "--path" or "--image"
        std::string dir;        ///< as given; empty: not asked for
        std::string extension;  ///< ".csv", ".png", ...
        bool created{false};    ///< made by this run (removed again if it stays empty)

        /** \brief The file of \e q. */
        std::string file(const Query &q) const { return (fs::path(dir) / (q.stem + extension)).string(); }
    };

    /** Removes the folders this run made, if nothing was committed into them (declared before the
        OutputSet, so it runs after the set has removed its temporary files). */
    struct CreatedFolders
    {
        std::vector<OutputFolder> *folders{nullptr};
        ~CreatedFolders()
        {
            for (const auto &f : *folders)
                if (f.created)
                {
                    std::error_code ec;
                    if (fs::is_empty(f.dir, ec))
                        fs::remove(f.dir, ec);
                }
        }
    };

    /** Refuses, before any work, an output folder that is a file, whose parent cannot take it,
        or (without --force) that holds a file a query would write; and files that are inputs. */
    void checkFolder(const OutputFolder &f, const std::vector<Query> &queries, const PlanOptions &o)
    {
        if (f.dir.empty())
            return;
        std::error_code ec;
        const std::string shown = f.option + " " + f.dir;
        if (fs::exists(f.dir, ec) && !fs::is_directory(f.dir, ec))
            throw std::invalid_argument(shown + ": with --queries give a folder (one file per query), not a file");
        if (!fs::exists(f.dir, ec))
        {
            const fs::path parent =
                fs::path(f.dir).parent_path().empty() ? fs::path(".") : fs::path(f.dir).parent_path();
            if (::access(parent.c_str(), W_OK) != 0)
                throw std::invalid_argument(shown + ": folder " + parent.string() +
                                            " does not exist or is not writable");
            return;  // made when the first query's files are written
        }
        if (::access(f.dir.c_str(), W_OK) != 0)
            throw std::invalid_argument(shown + ": folder is not writable");
        std::vector<std::pair<std::string, std::string>> outputs;
        for (const auto &q : queries)
            for (const auto &file : f.option == "--path" ? pathOutputFiles(f.file(q)) : std::vector{f.file(q)})
            {
                if (!o.force && fs::exists(file, ec))
                    throw std::invalid_argument(shown + ": " + file + " exists (query '" + q.stem + "', line " +
                                                std::to_string(q.line) + "); give --force to replace it");
                outputs.push_back({f.option, file});
            }
        const auto &m = o.problem.map;
        checkOutputs(outputs, {{"--map", m.map},
                               {"--legend", m.legend == "paper" ? "" : m.legend},
                               {"--mask", m.mask},
                               {"--weights", m.weights},
                               {"--dem", o.problem.dem},
                               {"--queries", o.queries}});
    }

    /** Makes \e f's folder if it is asked for and missing. */
    void makeFolder(OutputFolder &f)
    {
        std::error_code ec;
        if (f.dir.empty() || fs::is_directory(f.dir, ec))
            return;
        if (!fs::create_directory(f.dir, ec))
            throw std::runtime_error(f.option + " " + f.dir + ": cannot make the folder (" + ec.message() + ")");
        f.created = true;
    }

    std::string queryJsonPrefix(const Query &q)
    {
        return "\"index\": " + std::to_string(q.index) + ", \"name\": " + jsonString(q.name) +
               ", \"line\": " + std::to_string(q.line) + ", \"start\": " + jsonString(q.startText) +
               ", \"goal\": " + jsonString(q.goalText) + ", ";
    }

    void printTableHeader()
    {
        std::cout << std::left << std::setw(7) << "index"
                  << " " << std::setw(16) << "name"
                  << " " << std::setw(14) << "cost"
                  << " " << std::setw(14) << "paper_cost"
                  << " " << std::setw(12) << "time_s"
                  << " " << std::setw(11) << "expansions"
                  << " " << std::setw(10) << "path_cells"
                  << " status" << std::right << std::endl;
    }

    std::string optionalCount(const std::optional<std::uint64_t> &v)
    {
        return v ? std::to_string(*v) : "-";
    }

    void printTableRow(const Query &q, const PlanReport &r, const std::string &error)
    {
        const auto n = [](double v) { return std::isfinite(v) ? numberText(v) : std::string("-"); };
        std::cout << std::left << std::setw(7) << q.index << " " << std::setw(16)
                  << (q.name.empty() ? std::string("-") : maps::escapeText(q.name)) << " " << std::setw(14) << n(r.cost)
                  << " " << std::setw(14) << n(r.paper) << " " << std::setw(12) << n(r.seconds) << " " << std::setw(11)
                  << optionalCount(r.expansions) << " " << std::setw(10) << optionalCount(r.cells) << " " << r.status
                  << (error.empty() ? "" : ": " + error) << std::right << std::endl;
    }

    PlanReport invalidReport(const std::string &status)
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return PlanReport{status, nan, nan, nan, nan, nan, nan, 0, std::nullopt, std::nullopt};
    }

    double since(std::chrono::steady_clock::time_point t0)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
}  // namespace

void terraplan::apps::readQueriesOptions(const std::string &format, PlanOptions &o)
{
    if (format != "csv" && format != "geojson" && format != "gpkg" && format != "shp")
        throw std::invalid_argument("--path-format must be csv, geojson, gpkg or shp, got '" +
                                    maps::escapeText(format) + "'");
    o.pathExtension = "." + format;
    if (!o.imageOut.empty() && !cv::haveImageWriter(".png"))
        throw std::invalid_argument("--image " + o.imageOut + ": no PNG writer in this OpenCV");
}

int terraplan::apps::queriesCommand(const PlanOptions &o)
{
    const auto t0 = std::chrono::steady_clock::now();
    // 1. The query file and the output folders, checked before any map is read.
    const std::vector<Query> queries = readQueryFile(o.queries, !o.problem.vehicle.isPoint());
    std::vector<OutputFolder> folders{{"--path", o.pathOut, o.pathExtension}, {"--image", o.imageOut, ".png"}};
    for (const auto &f : folders)
        checkFolder(f, queries, o);
    if (o.seed)
        ompl::RNG::setSeed(*o.seed);  // before any planner makes its RNG
    // The file's columns already agree with the vehicle (readQueryFile); kept as a guard.
    for (const auto &q : queries)
    {
        const std::string where = o.queries + ":" + std::to_string(q.line) + ": ";
        checkQueryHeading(o.problem.vehicle, q.start, where + "start", q.startText);
        checkQueryHeading(o.problem.vehicle, q.goal, where + "goal", q.goalText);
    }

    // 2. The map, once; the planner, once.
    const Problem problem = buildProblem(o.problem);
    if (!problem.note.empty())
        std::cerr << "terraplan: note: " << problem.note << std::endl;
    const auto geo = gridGeoReference(*problem.roads, problem.dem.get());
    if (!o.pathOut.empty())
        for (const auto &q : queries)
            checkPathSiblings("--path", folders[0].file(q), geo && !geo->crsWkt.empty());
    const double loadS = since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    const Phase planning("planning " + std::to_string(queries.size()) + " queries with " + o.planner + " on " +
                         problem.roads->source());
    auto planner = ompl_ext::PlannerRegistry::instance().allocate(o.planner, problem.si);
    ompl_ext::applySettings(*planner, o.settings);
    if (const auto *lattice = dynamic_cast<const objectives::LatticeObjective *>(problem.objective.get()))
        lattice->latticeView();  // built once, before any timing: it belongs to the objective
    SharedGoals shared(problem, o, queries);
    const double prepareS = since(t1);

    // 3. The queries in file order, each line printed as it is answered.
    const auto t2 = std::chrono::steady_clock::now();
    CreatedFolders createdGuard{&folders};
    OutputSet outputs;
    if (!o.json)
        printTableHeader();
    bool allSolved = true, setUp = false;
    double searchS = 0.0;
    std::size_t done = 0;
    for (const auto &q : queries)
    {
        if (interruptSignal())
            break;
        std::string error, status;
        try
        {
            checkQueryPose(problem, q.start, "start", q.startText);
        }
        catch (const std::invalid_argument &e)
        {
            status = "Invalid start";
            error = e.what();
        }
        if (error.empty())
        {
            try
            {
                checkQueryPose(problem, q.goal, "goal", q.goalText);
            }
            catch (const std::invalid_argument &e)
            {
                status = "Invalid goal";
                error = e.what();
            }
        }
        PlanReport report = invalidReport(status);
        if (error.empty())
        {
            const auto pdef = makeQueryProblem(problem, q.start, q.goal);
            SolveRun run{ompl::base::PlannerStatus::UNKNOWN, 0.0, {}};
            const bool fromField = shared.solve(q, pdef, run);
            if (!fromField)
            {
                // OMPL's life cycle for a new query: clearQuery(), then the new problem
                // definition. Multi-query planners keep what serves every query (PRM, PRMstar,
                // LazyPRM, SPARS keep their roadmap); for the others clearQuery() is clear() (a
                // grid planner keeps its working memory; a sampling planner starts a new tree).
                if (setUp)
                    planner->clearQuery();
                planner->setProblemDefinition(pdef);
                if (!setUp)
                    planner->setup();
                setUp = true;
                run = timedSolve(o, *planner);
            }
            if (interruptSignal())
                break;
            searchS += run.seconds;
            const bool solved = run.status == ompl::base::PlannerStatus::EXACT_SOLUTION;
            const ReportedPath path = solved ? reportedPath(o, problem, *pdef) : ReportedPath{};
            report = planReport(problem, *planner, run, path);
            if (fromField && run.status == ompl::base::PlannerStatus::ABORT)
                report.status = "Aborted: goal unreachable";
            if (solved && (!o.pathOut.empty() || !o.imageOut.empty()))
            {
                for (auto &f : folders)
                    makeFolder(f);
                addPathOutputs(outputs, o, o.pathOut.empty() ? "" : folders[0].file(q),
                               o.imageOut.empty() ? "" : folders[1].file(q), problem, q.start, q.goal, path, report);
            }
            allSolved = allSolved && solved;
        }
        else
            allSolved = false;
        if (o.json)
            std::cout << "{" << queryJsonPrefix(q) << planJsonFields(o, problem, report)
                      << (error.empty() ? "" : ", \"error\": " + jsonString(error)) << "}" << std::endl;
        else
            printTableRow(q, report, error);
        ++done;
    }
    if (const int signal = interruptSignal())
    {
        std::cerr << "terraplan: interrupted by " << signalName(signal) << " after " << done << " of " << queries.size()
                  << " queries; nothing written" << std::endl;
        return 128 + signal;
    }
    const double queriesS = since(t2);
    outputs.commit();
    for (auto &f : folders)
        f.created = false;  // committed: the folders are the user's now
    if (o.timings)
        std::cerr << std::setprecision(6) << "terraplan: timings: load_s " << loadS << " prepare_s " << prepareS
                  << " search_s " << searchS << " queries_s " << queriesS << " total_s " << since(t0) << " queries "
                  << queries.size() << " shared_searches " << shared.searches() << " shared_search_s "
                  << shared.searchSeconds() << std::endl;
    return allSolved ? 0 : 1;
}
