#ifndef TERRAPLAN_APPS_PROBLEM_KEYS_H
#define TERRAPLAN_APPS_PROBLEM_KEYS_H

#include "apps/IniFile.h"
#include "apps/Problem.h"

#include <terraplan/maps/Types.h>

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief How a problem key's value is read. */
        enum class ProblemValueKind
        {
            PATH,    ///< a file (bench: relative to the config file's folder)
            LEGEND,  ///< "paper" or a legend file (a PATH)
            COST,    ///< exact | paper | slope
            NUMBER,  ///< a double (plan: as boost::program_options reads it; bench: finite)
            FLOAT,   ///< a float (the same)
            CELLS,   ///< a whole number of cells from 1 to maps::MAX_INDEXABLE_CELLS
            CELL,    ///< a cell size [m]: DX (square) or DX,DY, each finite and > 0 (parseCellSize)
            WARP,    ///< utm | none (apps/WarpInput.h)
            VEHICLE  ///< car | point | a vehicle file (bench: relative to the config file's folder)
        };

        /** \brief A problem key's value once read: std::string for PATH, LEGEND, COST, WARP and VEHICLE, double
            for NUMBER, float for FLOAT, std::uint64_t for CELLS, maps::CellSize for CELL. */
        using ProblemValue = std::variant<std::string, double, float, std::uint64_t, maps::CellSize>;

        /** \brief A cell size [m] as plan's --cell-size and bench's cell_size give it: "DX" (a
            square cell) or "DX,DY" (DX along x, east-west; DY along y), each a finite number > 0
            (no spaces, at most one comma); nullopt for anything else ("0", "-1", "nan", "1,",
            "1,2,3"). */
        std::optional<maps::CellSize> parseCellSize(const std::string &text);

        /** \brief What a refused cell size is not, after its echoed text: "is not a cell size
            (DX or DX,DY, each a number > 0 [m])". */
        extern const char *const CELL_SIZE_EXPECTED;

        /** \brief One key of the problem (what to plan on), in both dialects: `terraplan plan
            --cli-name VALUE` and bench's `[problem] ini_name = VALUE`. The one list of them is
            problemKeys(): both commands are made from it, so they cannot drift. */
        struct ProblemKey
        {
            const char *ini;        ///< bench's [problem] key, e.g. cell_size
            const char *cli;        ///< plan's option without "--", e.g. cell-size
            ProblemValueKind kind;  ///< how the value is read
            const char *help;       ///< for plan --help
            const char *byDefault;  ///< what holds without the key, for people ("" if nothing does)
            bool listed;            ///< named in bench's list of keys (false for a synonym: roads)
            void (*set)(ProblemSpec &spec, const ProblemValue &value);  ///< stores the value
        };

        /** \brief Every problem key, in the order plan --help and bench's messages list them. */
        const std::vector<ProblemKey> &problemKeys();

        /** \brief The key bench calls \e ini, or null. */
        const ProblemKey *findIniProblemKey(const std::string &ini);

        /** \brief The listed keys' bench names: "map, legend, mask, ...". */
        std::string iniProblemKeyList();

        /** \brief \e key's value as bench reads \e text: paths relative to \e base (the config
            file's folder), numbers finite. Throws std::invalid_argument saying what is wrong with
            the value (e.g. "'x' is not a number"), for the caller to place in the file. */
        ProblemValue iniProblemValue(const ProblemKey &key, const std::string &text, const std::string &base);

        /** \brief Bench's [problem] line \e line, a \e key, into \e spec (iniProblemValue); an error
            is \e place .at(line).fail(KEY, ...) (\e place: the section). A cost that disagrees with one
            already given (OMPL.app's objective) is refused. */
        void readIniProblemKey(const IniPlace &place, const ProblemKey &key, const IniKey &line,
                               const std::string &base, ProblemSpec &spec);
    }  // namespace apps
}  // namespace terraplan

#endif
