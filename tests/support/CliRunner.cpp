#include "tests/support/CliRunner.h"

#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

std::string terraplan::test::readFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string terraplan::test::shellQuoted(const std::string &s)
{
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

terraplan::test::CliResult terraplan::test::runCli(const std::string &binary, const std::vector<std::string> &args)
{
    static int counter = 0;
    const std::string base = tempDir() + "/run" + std::to_string(++counter);
    std::string cmd = shellQuoted(binary);
    for (const auto &a : args)
        cmd += " " + shellQuoted(a);
    cmd += " >" + shellQuoted(base + ".out") + " 2>" + shellQuoted(base + ".err") + " </dev/null";
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
    r.out = readFile(base + ".out");
    r.err = readFile(base + ".err");
    return r;
}

std::string terraplan::test::sqlite(const std::string &db, const std::string &query)
{
    const auto r = runCli("sqlite3", {db, query});
    EXPECT_EQ(r.code, 0) << r.err;
    std::string out = r.out;
    while (!out.empty() && out.back() == '\n')
        out.pop_back();
    return out;
}

std::string terraplan::test::runsPerPlanner(const std::string &db)
{
    return sqlite(db,
                  "SELECT experiments.name, plannerConfigs.name, COUNT(*) FROM runs "
                  "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                  "JOIN experiments ON runs.experimentid = experiments.id "
                  "GROUP BY 1, 2 ORDER BY 1, 2");
}

terraplan::test::CliResult terraplan::test::runCommand(const std::string &binary, const std::string &command,
                                                       const std::vector<std::string> &args)
{
    std::vector<std::string> all{command};
    all.insert(all.end(), args.begin(), args.end());
    return runCli(binary, all);
}

std::string terraplan::test::describe(const CliResult &r)
{
    return "exit code " + std::to_string(r.code) + "\n--- stdout ---\n" + r.out + "--- stderr ---\n" + r.err;
}

std::vector<std::string> terraplan::test::filesIn(const std::string &dir)
{
    std::vector<std::string> names;
    for (const auto &e : std::filesystem::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}
