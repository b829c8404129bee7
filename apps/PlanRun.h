#ifndef TERRAPLAN_APPS_PLAN_RUN_H
#define TERRAPLAN_APPS_PLAN_RUN_H

#include "apps/AtomicFile.h"
#include "apps/PointText.h"
#include "apps/Problem.h"
#include "apps/Simplify.h"
#include "apps/VehicleProblem.h"
#include <terraplan/ompl_ext/PlannerFigures.h>

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief What `terraplan plan` was asked: one query (--start, --goal) or a file of them
            (--queries). */
        struct PlanOptions
        {
            ProblemSpec problem;
            std::string start, goal;
            std::string queries;  ///< --queries FILE.csv: empty for one query
            std::string planner{"GridAStar"};
            std::vector<std::string> settings;
            double time{1.0};
            std::optional<std::uint32_t> seed;
            std::uint64_t iterations{0};  ///< 0: no iteration limit
            bool simplify{false};
            std::string pathOut, imageOut;
            bool pathCells{false};  ///< --path-cells: every crossed cell instead of the corners
            bool json{false};
            bool timings{false};
            bool force{false};                  ///< --force: --queries' outputs may replace existing files
            std::string pathExtension{".csv"};  ///< --queries: the --path DIR files' extension (--path-format)
            bool sharedGoals{true};  ///< --queries: one backward search per shared goal (GridDijkstra, GridAStar)
        };

        /** \brief What one solve() gave: its status, its time [s] and the planner's own figures. */
        struct SolveRun
        {
            ompl::base::PlannerStatus status;
            double seconds{0.0};
            ompl_ext::PlannerFigures figures;
        };

        /** \brief Solves with the time, iteration and interrupt limits of \e o, timing solve() alone. */
        SolveRun timedSolve(const PlanOptions &o, ompl::base::Planner &planner);

        /** \brief The path plan reports: the planner's, or its simplification with --simplify. */
        struct ReportedPath
        {
            std::vector<std::array<double, 2>> points;
            std::optional<SimplifiedPath> simplified;
            std::optional<VehicleScore> vehicle;  ///< a vehicle's path: its score and curve
        };

        /** \brief The reported path of \e pdef's solution (--simplify, a vehicle's score). */
        ReportedPath reportedPath(const PlanOptions &o, const Problem &problem,
                                  const ompl::base::ProblemDefinition &pdef);

        /** \brief The figures plan prints (NaN and absent where there is no solution). */
        struct PlanReport
        {
            std::string status;
            double cost, paper, paperPrinted, seconds, unsimplified;
            double lengthMetres;  ///< the path's length [m] (a vehicle's: its curve's)
            std::size_t memory;
            std::optional<std::uint64_t> expansions, cells;
        };

        /** \brief The report of one solve. */
        PlanReport planReport(const Problem &problem, ompl::base::Planner &planner, const SolveRun &run,
                              const ReportedPath &path);

        /** \brief Adds the files of \e pathOut (--path, by extension) and \e imageOut (--image)
            to \e outputs (either may be empty); committing is the caller's. */
        void addPathOutputs(OutputSet &outputs, const PlanOptions &o, const std::string &pathOut,
                            const std::string &imageOut, const Problem &problem, const QueryPose &start,
                            const QueryPose &goal, const ReportedPath &path, const PlanReport &report);

        /** \brief The JSON fields of \e r ("planner": ..., "status": ..., ...) without braces. */
        std::string planJsonFields(const PlanOptions &o, const Problem &problem, const PlanReport &r);

        /** \brief The text report of one query on stdout. */
        void printPlanText(const PlanOptions &o, const Problem &problem, const PlanReport &r);

        /** \brief A number as JSON: the shortest text that reads back as the same double; null
            when not finite. */
        std::string jsonNumber(double v);
        /** \brief A JSON string of \e v (quotes and backslashes escaped, control bytes as \\u00XX). */
        std::string jsonString(const std::string &v);
        /** \brief A number for the text output: 10 significant digits; null when not finite. */
        std::string numberText(double v);
    }  // namespace apps
}  // namespace terraplan

#endif
