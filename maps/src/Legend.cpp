#include <terraplan/maps/Legend.h>

#include <terraplan/maps/MapError.h>
#include <terraplan/maps/TextEscape.h>
#include <terraplan/maps/TextFile.h>
#include <terraplan/maps/TextNumber.h>
#include <terraplan/maps/Types.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace
{
    using terraplan::maps::ChannelRange;
    using terraplan::maps::MapError;

    ChannelRange parseRange(const std::string &tok, const std::string &where)
    {
        auto value = [&](const std::string &s) -> std::uint8_t
        {
            std::size_t used = 0;
            long v = -1;
            try
            {
                v = std::stol(s, &used);
            }
            catch (const std::exception &)
            {
                used = 0;
            }
            if (used != s.size() || v < 0 || v > 255)
                throw MapError(where, "channel range '" + terraplan::maps::escapeText(tok) +
                                          "' is not lo-hi with 0 <= lo <= hi <= 255");
            return static_cast<std::uint8_t>(v);
        };
        const auto dash = tok.find('-', 1);
        ChannelRange r;
        if (dash == std::string::npos)
            r.lo = r.hi = value(tok);
        else
        {
            r.lo = value(tok.substr(0, dash));
            r.hi = value(tok.substr(dash + 1));
        }
        if (r.lo > r.hi)
            throw MapError(where, "channel range '" + terraplan::maps::escapeText(tok) + "' has lo > hi");
        return r;
    }

    float parseWeight(const std::string &tok, const std::string &where)
    {
        if (tok == "blocked")
            return terraplan::maps::BLOCKED;
        const auto w = terraplan::maps::parseFiniteNumber(tok);
        // As a float, the weight's type: 1e-50 would become 0, and 1e39 infinity (= BLOCKED).
        if (!w || !(static_cast<float>(*w) > 0.f) || !std::isfinite(static_cast<float>(*w)))
            throw MapError(
                where, "weight '" + terraplan::maps::escapeText(tok) + "' is not a finite number > 0 nor 'blocked'");
        return static_cast<float>(*w);
    }
}  // namespace

terraplan::maps::Legend::Legend(std::vector<LegendRule> rules, std::string name)
    : rules_(std::move(rules)), name_(std::move(name))
{
    if (rules_.empty())
        throw MapError(name_, "legend has no rules");
}

terraplan::maps::Legend terraplan::maps::Legend::paper()
{
    std::vector<LegendRule> rules;
    rules.push_back({false, {0, 9}, {221, 255}, {0, 9}, 1.f});            // green: good road
    rules.push_back({false, {250, 255}, {250, 255}, {250, 255}, 100.f});  // white: poor road
    rules.push_back({false, {0, 9}, {0, 9}, {0, 9}, BLOCKED});            // black: no road
    return Legend(std::move(rules), "paper");
}

terraplan::maps::Legend terraplan::maps::Legend::parse(const std::string &text, const std::string &source)
{
    std::vector<LegendRule> rules;
    std::istringstream in(text);
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo)
    {
        const auto hash = line.find('#');
        if (hash != std::string::npos)
            line.resize(hash);
        std::istringstream words(line);
        std::vector<std::string> tok;
        for (std::string w; words >> w;)
            tok.push_back(w);
        if (tok.empty())
            continue;
        const std::string where = source + ":" + std::to_string(lineNo);
        LegendRule rule;
        if (tok[0] == "grey" || tok[0] == "gray")
        {
            if (tok.size() != 3)
                throw MapError(where, "expected 'grey RANGE WEIGHT', got '" + escapeText(line) + "'");
            rule.grey = true;
            rule.r = parseRange(tok[1], where);
            rule.weight = parseWeight(tok[2], where);
        }
        else
        {
            if (tok.size() != 4)
                throw MapError(where, "expected 'R G B WEIGHT' (ranges lo-hi, weight or 'blocked'), got '" +
                                          escapeText(line) + "'");
            rule.r = parseRange(tok[0], where);
            rule.g = parseRange(tok[1], where);
            rule.b = parseRange(tok[2], where);
            rule.weight = parseWeight(tok[3], where);
        }
        rules.push_back(rule);
    }
    if (rules.empty())
        throw MapError(source, "legend has no rules");
    return Legend(std::move(rules), source);
}

terraplan::maps::Legend terraplan::maps::Legend::fromFile(const std::string &path)
{
    return parse(readTextFile(path, "legend file"), path);
}

terraplan::maps::Legend terraplan::maps::Legend::byName(const std::string &nameOrPath)
{
    return nameOrPath == "paper" ? paper() : fromFile(nameOrPath);
}

std::optional<float> terraplan::maps::Legend::classify(std::uint8_t r, std::uint8_t g, std::uint8_t b) const
{
    for (const auto &rule : rules_)
    {
        if (rule.grey)
        {
            // OpenCV's BGR2GRAY weights, rounded as cv::cvtColor does.
            const auto grey = static_cast<std::uint8_t>(std::lround(0.299 * r + 0.587 * g + 0.114 * b));
            if (rule.r.contains(grey))
                return rule.weight;
        }
        else if (rule.r.contains(r) && rule.g.contains(g) && rule.b.contains(b))
            return rule.weight;
    }
    return std::nullopt;
}
