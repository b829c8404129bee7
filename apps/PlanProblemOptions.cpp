#include "apps/PlanProblemOptions.h"

#include "apps/CommandLine.h"
#include "apps/ProblemKeys.h"
#include <terraplan/maps/RasterLimits.h>

namespace po = boost::program_options;

namespace
{
    using Kind = terraplan::apps::ProblemValueKind;

    std::string helpText(const terraplan::apps::ProblemKey &key)
    {
        const std::string help = key.help;
        return *key.byDefault ? help + " (default: " + key.byDefault + ")" : help;
    }

    po::value_semantic *semantic(Kind kind)
    {
        switch (kind)
        {
            case Kind::NUMBER:
                return po::value<double>();
            case Kind::FLOAT:
                return po::value<float>();
            default:  // text, --max-cells read by wholeArgument (po's unsigned types take -1), --cell-size
                return po::value<std::string>();
        }
    }
}  // namespace

void terraplan::apps::addProblemOptions(po::options_description &desc)
{
    for (const auto &key : problemKeys())
        desc.add_options()(key.cli, semantic(key.kind), helpText(key).c_str());
}

void terraplan::apps::readProblemOptions(const po::variables_map &vm, ProblemSpec &spec)
{
    for (const auto &key : problemKeys())
    {
        if (!vm.count(key.cli))
            continue;
        const auto &value = vm[key.cli];
        switch (key.kind)
        {
            case Kind::NUMBER:
                key.set(spec, value.as<double>());
                break;
            case Kind::FLOAT:
                key.set(spec, value.as<float>());
                break;
            case Kind::CELL:
            {
                const std::string text = value.as<std::string>();
                const auto cell = parseCellSize(text);
                if (!cell)
                    throw std::invalid_argument(std::string("--") + key.cli + " " + echoedText(text) + " " +
                                                CELL_SIZE_EXPECTED);
                key.set(spec, *cell);
                break;
            }
            case Kind::CELLS:
                key.set(spec, wholeArgument(std::string("--") + key.cli, value.as<std::string>(), 1,
                                            maps::MAX_INDEXABLE_CELLS));
                break;
            default:
                key.set(spec, value.as<std::string>());
        }
    }
}
