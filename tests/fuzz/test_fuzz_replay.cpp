// Every checked-in fuzz input (tests/fuzz/<target>/corpus and regressions) replayed through the
// entry its fuzz target calls, so that the plain and sanitizer builds check them with any compiler.
#include "tests/fuzz/FuzzEntries.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <vector>

namespace terraplan
{
    namespace fuzz
    {
        /** \brief GoogleTest prints a parameter by its name. */
        void PrintTo(const NamedEntry &e, std::ostream *os)
        {
            *os << e.name;
        }
    }  // namespace fuzz
}  // namespace terraplan

namespace
{
    namespace fs = std::filesystem;
    using terraplan::fuzz::NamedEntry;

    std::vector<std::uint8_t> bytes(const fs::path &file)
    {
        std::ifstream in(file, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    std::vector<fs::path> filesIn(const fs::path &dir)
    {
        std::vector<fs::path> files;
        if (fs::is_directory(dir))
            for (const auto &e : fs::directory_iterator(dir))
                if (e.is_regular_file())
                    files.push_back(e.path());
        std::sort(files.begin(), files.end());  // a fixed order
        return files;
    }

    class FuzzReplay : public ::testing::TestWithParam<NamedEntry>
    {
    };

    TEST_P(FuzzReplay, CorpusAndRegressionsRunClean)
    {
        const fs::path dir = fs::path(TERRAPLAN_SOURCE_DIR) / "tests" / "fuzz" / GetParam().name;
        const auto seeds = filesIn(dir / "corpus");
        EXPECT_FALSE(seeds.empty()) << "no seed corpus in " << dir / "corpus";
        auto inputs = seeds;
        const auto regressions = filesIn(dir / "regressions");
        inputs.insert(inputs.end(), regressions.begin(), regressions.end());
        for (const auto &file : inputs)
        {
            const auto data = bytes(file);
            try
            {
                GetParam().run(data.data(), data.size());
            }
            catch (const std::exception &e)
            {
                ADD_FAILURE() << file << ": " << e.what();
            }
        }
    }

    INSTANTIATE_TEST_SUITE_P(Fuzz, FuzzReplay, ::testing::ValuesIn(terraplan::fuzz::entries()),
                             [](const ::testing::TestParamInfo<NamedEntry> &p) { return std::string(p.param.name); });
}  // namespace
