#ifndef TERRAPLAN_TESTS_SUPPORT_CLI_RUNNER_H
#define TERRAPLAN_TESTS_SUPPORT_CLI_RUNNER_H

// Runs the real `terraplan` binary as a user does, capturing stdout, stderr and the exit code.

#include <string>
#include <vector>

namespace terraplan
{
    namespace test
    {
        /** \brief What one run of the binary produced. */
        struct CliResult
        {
            int code{-1};
            std::string out;
            std::string err;
        };

        /** \brief Run `binary <args>` through /bin/sh (arguments single-quoted), stdin empty. */
        CliResult runCli(const std::string &binary, const std::vector<std::string> &args);

        /** \brief Run `binary command <args>` (runCli with the subcommand first). */
        CliResult runCommand(const std::string &binary, const std::string &command,
                             const std::vector<std::string> &args);

        /** \brief A run's exit code, stdout and stderr, for a failing test's message. */
        std::string describe(const CliResult &r);

        /** \brief The names of the entries of a folder, sorted. */
        std::vector<std::string> filesIn(const std::string &dir);

        /** \brief The whole of a file ("" if it cannot be read). */
        std::string readFile(const std::string &path);

        /** \brief The result of an SQL query on a SQLite database (the sqlite3 program), trailing
            newlines dropped; a failing query fails the calling test. */
        std::string sqlite(const std::string &db, const std::string &query);

        /** \brief (query, planner, runs) of every planner in a results database, one line each,
            "query|planner|runs", sorted. */
        std::string runsPerPlanner(const std::string &db);

        /** \brief Single-quoted for /bin/sh. */
        std::string shellQuoted(const std::string &s);
    }  // namespace test
}  // namespace terraplan

#endif
