#ifndef TERRAPLAN_APPS_BENCH_CONFIG_H
#define TERRAPLAN_APPS_BENCH_CONFIG_H

#include "apps/Problem.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief One start/goal query of an experiment. */
        struct BenchQuery
        {
            std::string name;  ///< from [query.NAME]; safe for file names
            std::array<double, 2> start{}, goal{};
            std::string startText, goalText;
            /** \brief A vehicle's headings [deg] (start = X,Y,HEADING; 0 = east, counter-clockwise
                as the map is seen); none for the point robot. */
            std::optional<double> startHeading, goalHeading;
            int startThetaLine{0}, goalThetaLine{0};  ///< OMPL.app's start.theta, goal.theta lines (0: none)
        };

        /** \brief One planner configuration: [planner.NAME] with type (default NAME) and params. */
        struct BenchPlanner
        {
            std::string name;                   ///< as logged (several configurations of a type differ by it)
            std::string type;                   ///< registry name
            std::vector<std::string> settings;  ///< "param=value"
            std::vector<int> lines;             ///< the config line of each setting (0: none)
            int line{0};                        ///< the config line of its OMPL.app [planner] line (0: none)
            std::string section;                ///< "planner.NAME", or "planner" (OMPL.app's form)
        };

        /** \brief A benchmark experiment read from an INI config: terraplan's sections ([problem],
            [query.NAME], [benchmark], [planner.NAME]) or OMPL.app's form ([problem] name, start.x,
            ..., one [planner] section of lower-case names), or a mix. */
        struct BenchConfig
        {
            std::string file;
            ProblemSpec problem;
            std::vector<BenchQuery> queries;
            std::vector<BenchPlanner> planners;
            double timeLimit{10.0};      ///< [s] per run
            double memoryLimit{4096.0};  ///< [MB]
            unsigned runCount{10};
            std::uint32_t seed{1};
            std::uint64_t iterations{0};          ///< planner iterations per run (apps/Iterations.h); 0: no limit
            bool simplify{true};                  ///< simplify each solution with the objective (apps/Simplify.h)
            std::string output;                   ///< results folder
            bool plots{true};                     ///< plots.pdf and summary.png ([benchmark] plots; bench --no-plots)
            std::string isolate{"ompl"};          ///< ompl | all | none: whose runs run in child processes
            std::string savePaths{"none"};        ///< none | all | shortest (OMPL.app's save_paths)
            std::optional<double> costThreshold;  ///< OMPL.app's objective.threshold, in cost units
            int vehicleLine{0};                   ///< the config line of [problem] vehicle = (0: none), for messages
        };

        /** \brief Whether \e name is a query or planner name: letters, digits, _ and - (it names
            files). */
        bool isSafeName(const std::string &name);

        /** \brief Read and check a config. Relative paths in [problem] are relative to the config
            file's folder. Every error is one message naming the file, the key and the problem
            (std::invalid_argument). Map-level checks (files, queries on the map, planner
            parameters) are done by checkBenchConfig. */
        BenchConfig readBenchConfig(const std::string &path);

        /** \brief The config format, both dialects, as bench --help prints it. */
        const char *benchConfigFormat();

        /** \brief Check what needs the maps: the problem loads, every query lies on a free cell,
            every planner type exists and accepts its parameters. Returns the loaded problem. */
        Problem checkBenchConfig(const BenchConfig &config);
    }  // namespace apps
}  // namespace terraplan

#endif
