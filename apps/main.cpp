// terraplan: plan paths over remote-sensing rasters with OMPL.
#include "apps/BenchCommand.h"
#include "apps/MergeCommand.h"
#include "apps/Phase.h"
#include "apps/PlanCommand.h"
#include "apps/ProgressLine.h"
#include "apps/SynthCommand.h"
#include "apps/Version.h"
#include "apps/WeightsCommand.h"

#include <terraplan/maps/GdalMessages.h>

#include <ompl/util/Console.h>
#include <opencv2/core/utils/logger.hpp>

#include <exception>
#include <new>
#include <iostream>
#include <string>
#include <vector>

namespace
{
    const char *USAGE =
        "usage: terraplan <command> [options]\n"
        "commands:\n"
        "  plan    plan one path on a road map or terrain (terraplan plan --help)\n"
        "  bench   run an experiment config with OMPL's Benchmark (terraplan bench --help)\n"
        "  merge   merge the results folders of an experiment's shards (terraplan merge --help)\n"
        "  synth   generate the synthetic demo maps (terraplan synth --help)\n"
        "  weights a weighted road map from imagery and a road mask (terraplan weights --help)\n"
        "terraplan --version prints the versions of terraplan, OMPL, GDAL and OpenCV.\n";
}

int main(int argc, char **argv)
{
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
    {
        std::cout << USAGE;
        return argc < 2 ? 2 : 0;
    }
    const std::string command = argv[1];
    if (command == "--version")
    {
        std::cout << terraplan::apps::versionText();
        return 0;
    }
    const std::vector<std::string> args(argv + 2, argv + argc);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // One line per problem on stderr, ours: GDAL's messages join our error or note lines
    // (buildProblem); OpenCV's own log is dropped (its image writers report by return value).
    terraplan::maps::routeGdalMessages();
    terraplan::apps::installLoadProgressLine();  // rasters above 50 M cells
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    try
    {
        if (command == "plan")
            return terraplan::apps::planCommand(args);
        if (command == "bench")
            return terraplan::apps::benchCommand(args);
        if (command == "merge")
            return terraplan::apps::mergeCommand(args);
        if (command == "synth")
            return terraplan::apps::synthCommand(args);
        if (command == "weights")
            return terraplan::apps::weightsCommand(args);
        std::cerr << "terraplan: error: unknown command '" << command << "'\n" << USAGE;
        return 2;
    }
    catch (const std::bad_alloc &)
    {
        // A size no check foresaw: say where, rather than "std::bad_alloc".
        const std::string &phase = terraplan::apps::Phase::current();
        std::cerr << "terraplan: error: out of memory" << (phase.empty() ? "" : " while " + phase) << std::endl;
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "terraplan: error: " << e.what() << std::endl;
        return 2;
    }
}
