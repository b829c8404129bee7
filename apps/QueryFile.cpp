#include "apps/QueryFile.h"

#include <terraplan/maps/MapError.h>
#include <terraplan/maps/TextEscape.h>
#include <terraplan/maps/TextFile.h>
#include <terraplan/maps/TextNumber.h>

#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>

namespace
{
    /** The most queries one file may hold: enough for any batch, and each query's line is
        kept in memory. */
    constexpr std::size_t MAX_QUERIES = 10000000;

    std::string trimmed(const std::string &s)
    {
        const auto b = s.find_first_not_of(" \t");
        if (b == std::string::npos)
            return "";
        const auto e = s.find_last_not_of(" \t");
        return s.substr(b, e - b + 1);
    }

    std::vector<std::string> fields(const std::string &line)
    {
        std::vector<std::string> out;
        std::size_t from = 0;
        while (true)
        {
            const auto comma = line.find(',', from);
            out.push_back(trimmed(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from)));
            if (comma == std::string::npos)
                return out;
            from = comma + 1;
        }
    }

    /** The column indices of the header, by name. */
    struct Columns
    {
        int startX{-1}, startY{-1}, goalX{-1}, goalY{-1}, name{-1}, startHeading{-1}, goalHeading{-1};
        std::size_t count{0};
    };

    Columns readHeader(const std::vector<std::string> &names, bool headings, const std::string &where)
    {
        using terraplan::maps::MapError;
        Columns c;
        c.count = names.size();
        std::map<std::string, int *> slots{{"start_x", &c.startX},
                                           {"start_y", &c.startY},
                                           {"goal_x", &c.goalX},
                                           {"goal_y", &c.goalY},
                                           {"name", &c.name},
                                           {"start_heading", &c.startHeading},
                                           {"goal_heading", &c.goalHeading}};
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            const auto it = slots.find(names[i]);
            if (it == slots.end())
                throw MapError(where, "unknown column '" + terraplan::maps::escapeText(names[i]) +
                                          "' in the header (expected " + terraplan::apps::queryFileFormat(headings) +
                                          ")");
            if (*it->second >= 0)
                throw MapError(where, "column " + names[i] + " appears twice in the header");
            *it->second = static_cast<int>(i);
        }
        for (const char *need : {"start_x", "start_y", "goal_x", "goal_y"})
            if (*slots[need] < 0)
                throw MapError(where, std::string("the header has no column ") + need + " (expected " +
                                          terraplan::apps::queryFileFormat(headings) + ")");
        if (headings)
        {
            for (const char *need : {"start_heading", "goal_heading"})
                if (*slots[need] < 0)
                    throw MapError(where, std::string("the header has no column ") + need +
                                              ": a vehicle's queries need headings [deg] (0 = east, 90 = north)");
        }
        else if (c.startHeading >= 0 || c.goalHeading >= 0)
            throw MapError(where,
                           "headings (start_heading, goal_heading) are for a vehicle (--vehicle car or "
                           "--vehicle FILE); the point robot takes start_x,start_y,goal_x,goal_y");
        return c;
    }

    /** "X,Y" or "X,Y,HEADING" of the row, the heading checked as a finite number. */
    std::string poseText(const std::vector<std::string> &row, int x, int y, int heading, const char *what,
                         const std::string &where)
    {
        std::string text = row[x] + "," + row[y];
        if (heading >= 0)
        {
            if (!terraplan::maps::parseFiniteNumber(row[heading]))
                throw terraplan::maps::MapError(where, std::string(what) + "_heading '" +
                                                           terraplan::maps::escapeText(row[heading]) +
                                                           "' is not a finite number of degrees");
            text += "," + row[heading];
        }
        return text;
    }
}  // namespace

std::string terraplan::apps::queryFileFormat(bool headings)
{
    return headings ? "start_x,start_y,start_heading,goal_x,goal_y,goal_heading[,name]"
                    : "start_x,start_y,goal_x,goal_y[,name]";
}

std::string terraplan::apps::safeStem(const std::string &name)
{
    std::string s;
    for (char c : name)
    {
        const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                          c == '_' || c == '.';
        s += keep ? c : '_';
        if (s.size() == 64)
            break;
    }
    if (!s.empty() && s[0] == '.')
        s[0] = '_';
    return s;
}

std::vector<terraplan::apps::Query> terraplan::apps::readQueryFile(const std::string &path, bool headings)
{
    const std::string text = maps::readTextFile(path, "query file");
    const auto where = [&](std::size_t line) { return path + ":" + std::to_string(line); };
    std::optional<Columns> columns;
    std::vector<Query> queries;
    std::size_t lineNo = 0;
    std::size_t from = 0;
    while (from < text.size())
    {
        const auto end = std::min(text.find('\n', from), text.size());
        std::string line = text.substr(from, end - from);
        from = end + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.find('\0') != std::string::npos)
            throw maps::MapError(where(lineNo), "a NUL byte: not a text file of queries");
        if (trimmed(line).empty() || trimmed(line)[0] == '#')
            continue;
        if (line.find('"') != std::string::npos)
            throw maps::MapError(where(lineNo), "quoted fields are not supported (no commas or quotes in names)");
        const auto row = fields(line);
        if (!columns)
        {
            columns = readHeader(row, headings, where(lineNo));
            continue;
        }
        if (row.size() != columns->count)
            throw maps::MapError(where(lineNo), std::to_string(row.size()) + " fields; the header has " +
                                                    std::to_string(columns->count));
        if (queries.size() == MAX_QUERIES)
            throw maps::MapError(where(lineNo), "more than " + std::to_string(MAX_QUERIES) + " queries");
        Query q;
        q.index = queries.size();
        q.line = lineNo;
        q.name = columns->name >= 0 ? row[columns->name] : "";
        q.startText = poseText(row, columns->startX, columns->startY, headings ? columns->startHeading : -1, "start",
                               where(lineNo));
        q.goalText =
            poseText(row, columns->goalX, columns->goalY, headings ? columns->goalHeading : -1, "goal", where(lineNo));
        try
        {
            q.start = parsePose(q.startText, "start");
            q.goal = parsePose(q.goalText, "goal");
        }
        catch (const std::invalid_argument &e)
        {
            throw maps::MapError(where(lineNo), e.what());
        }
        queries.push_back(std::move(q));
    }
    if (!columns)
        throw maps::MapError(path, "no header row (expected " + queryFileFormat(headings) + ")");
    if (queries.empty())
        throw maps::MapError(where(lineNo), "no queries after the header");
    // Output stems: the name's, else q<index>; unique, so that no query's file replaces another's.
    const std::size_t width = std::to_string(queries.size()).size();
    std::map<std::string, std::size_t> lineOfStem;
    for (auto &q : queries)
    {
        q.stem = safeStem(q.name);
        if (q.stem.empty())
        {
            const std::string n = std::to_string(q.index + 1);
            q.stem = "q" + std::string(width - n.size(), '0') + n;
        }
        const auto [it, fresh] = lineOfStem.emplace(q.stem, q.line);
        if (!fresh)
            throw maps::MapError(where(q.line), "query name '" + maps::escapeText(q.name) + "' gives the output name " +
                                                    q.stem + " of line " + std::to_string(it->second) +
                                                    "; give each query its own name");
    }
    return queries;
}
