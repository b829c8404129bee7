#include <terraplan/imagery/SurfaceRules.h>

#include <terraplan/maps/MapError.h>
#include <terraplan/maps/TextEscape.h>
#include <terraplan/maps/TextFile.h>
#include <terraplan/maps/TextNumber.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
    using terraplan::imagery::Feature;
    using terraplan::imagery::FEATURE_COUNT;
    using terraplan::imagery::FeatureRange;
    using terraplan::imagery::SurfaceRule;
    using terraplan::maps::MapError;

    /** The most elementary boxes the partition check visits. */
    constexpr double MAX_BOXES = 4e6;

    [[noreturn]] void fail(const std::string &source, int line, const std::string &problem)
    {
        throw MapError(source + ":" + std::to_string(line), problem);
    }

    std::optional<double> bound(const std::string &t)
    {
        if (t == "-inf")
            return -HUGE_VAL;
        if (t == "inf" || t == "+inf")
            return HUGE_VAL;
        return terraplan::maps::parseFiniteNumber(t);
    }

    std::string numberText(double v)
    {
        if (v == HUGE_VAL)
            return "inf";
        if (v == -HUGE_VAL)
            return "-inf";
        std::ostringstream s;
        s << v;
        return s.str();
    }

    SurfaceRule parseRule(const std::vector<std::string> &words, const std::string &source, int line)
    {
        using terraplan::maps::escapeText;
        if (words.size() < 3)
            fail(source, line,
                 "expected NAME WEIGHT R,G,B [FEATURE=LO..HI ...], found " + std::to_string(words.size()) + " word(s)");
        SurfaceRule rule;
        rule.line = line;
        rule.surface.name = words[0];
        if (words[1] == "blocked")
            rule.surface.weight = terraplan::maps::BLOCKED;
        else
        {
            const auto w = terraplan::maps::parseFiniteNumber(words[1]);
            if (!w || !(*w > 0.0) || !std::isfinite(static_cast<float>(*w)))
                fail(source, line, "weight must be a number > 0 or 'blocked', got '" + escapeText(words[1]) + "'");
            rule.surface.weight = static_cast<float>(*w);
        }
        {
            std::istringstream c(words[2]);
            std::string part;
            int k = 0;
            bool ok = true;
            while (std::getline(c, part, ','))
            {
                const auto v = terraplan::maps::parseFiniteNumber(part);
                if (k >= 3 || !v || *v < 0 || *v > 255 || *v != std::floor(*v))
                {
                    ok = false;
                    break;
                }
                rule.surface.colour[static_cast<std::size_t>(k++)] = static_cast<std::uint8_t>(*v);
            }
            if (!ok || k != 3 || words[2].back() == ',')
                fail(source, line, "colour must be R,G,B with whole numbers 0-255, got '" + escapeText(words[2]) + "'");
        }
        for (std::size_t i = 3; i < words.size(); ++i)
        {
            const std::string &t = words[i];
            const auto eq = t.find('='), dots = t.find("..");
            if (eq == std::string::npos || dots == std::string::npos || dots < eq)
                fail(source, line, "expected FEATURE=LO..HI, got '" + escapeText(t) + "'");
            const auto f = terraplan::imagery::featureByName(t.substr(0, eq));
            if (!f)
                fail(source, line,
                     "unknown feature '" + escapeText(t.substr(0, eq)) +
                         "' (ndvi, exg, vari, brightness, texture, width, slope)");
            const auto lo = bound(t.substr(eq + 1, dots - eq - 1)), hi = bound(t.substr(dots + 2));
            if (!lo || !hi || !(*lo < *hi) || *lo == HUGE_VAL || *hi == -HUGE_VAL)
                fail(source, line,
                     "range must be LO..HI with numbers (or -inf, inf) and LO < HI, got '" + escapeText(t) + "'");
            auto &slot = rule.ranges[static_cast<int>(*f)];
            if (slot)
                fail(source, line, "feature '" + t.substr(0, eq) + "' given twice");
            slot = FeatureRange{*lo, *hi};
        }
        return rule;
    }

    /** A point inside the elementary interval [a, b) of a feature. */
    double inside(double a, double b)
    {
        if (a == -HUGE_VAL && b == HUGE_VAL)
            return 0.0;
        if (a == -HUGE_VAL)
            return b - 1.0;
        if (b == HUGE_VAL)
            return a + 1.0;
        return a + 0.5 * (b - a);
    }

    /** Refuses rules that do not partition the space of the features they name: every
        elementary box of the grid their bounds make must be taken by exactly one rule. */
    void checkPartition(const std::vector<SurfaceRule> &rules, const std::vector<Feature> &features,
                        const std::string &source, int lastLine)
    {
        std::vector<std::vector<double>> cuts;  // per named feature: its least value, the bounds above, inf
        double boxes = 1.0;
        for (Feature f : features)
        {
            // Values below the feature's least value never occur: no rule need cover them.
            const double least = terraplan::imagery::featureLeast(f);
            std::vector<double> c{least, HUGE_VAL};
            for (const auto &r : rules)
                if (const auto &range = r.ranges[static_cast<int>(f)])
                    for (double b : {range->lo, range->hi})
                        if (b > least)
                            c.push_back(b);
            std::sort(c.begin(), c.end());
            c.erase(std::unique(c.begin(), c.end()), c.end());
            boxes *= static_cast<double>(c.size() - 1);
            cuts.push_back(std::move(c));
        }
        if (boxes > MAX_BOXES)
            fail(source, lastLine,
                 "the rules' ranges cut the feature space into too many boxes to check (" + numberText(boxes) + " > " +
                     numberText(MAX_BOXES) + "); use fewer bounds");
        std::vector<std::size_t> at(features.size(), 0);
        std::array<float, FEATURE_COUNT> point{};
        auto where = [&]
        {
            std::string s;
            for (std::size_t d = 0; d < features.size(); ++d)
                s += std::string(d ? " and " : "") + terraplan::imagery::featureName(features[d]) + " in [" +
                     numberText(cuts[d][at[d]]) + ", " + numberText(cuts[d][at[d] + 1]) + ")";
            return s.empty() ? std::string("everywhere") : s;
        };
        for (;;)
        {
            for (std::size_t d = 0; d < features.size(); ++d)
                point[static_cast<int>(features[d])] = static_cast<float>(inside(cuts[d][at[d]], cuts[d][at[d] + 1]));
            const SurfaceRule *first = nullptr;
            for (const auto &r : rules)
                if (r.matches(point))
                {
                    if (first)
                        fail(source, r.line,
                             "rule '" + r.surface.name + "' overlaps rule '" + first->surface.name + "' (line " +
                                 std::to_string(first->line) + ") where " + where() +
                                 "; the rules' ranges must not overlap");
                    first = &r;
                }
            if (!first)
                fail(source, lastLine, "no rule covers " + where() + "; the rules' ranges must leave no gap");
            std::size_t d = 0;
            while (d < features.size() && ++at[d] == cuts[d].size() - 1)
                at[d++] = 0;
            if (d == features.size())
                break;
        }
    }
}  // namespace

bool terraplan::imagery::SurfaceRule::matches(const std::array<float, FEATURE_COUNT> &v) const
{
    for (int f = 0; f < FEATURE_COUNT; ++f)
        if (ranges[f] && !ranges[f]->contains(v[f]))
            return false;
    return true;
}

terraplan::imagery::SurfaceRules terraplan::imagery::SurfaceRules::parse(const std::string &text,
                                                                         const std::string &source)
{
    SurfaceRules out;
    out.source_ = source;
    std::istringstream in(text);
    std::string raw;
    int line = 0, lastLine = 0;
    while (std::getline(in, raw))
    {
        ++line;
        const auto hash = raw.find('#');
        std::istringstream words(hash == std::string::npos ? raw : raw.substr(0, hash));
        std::vector<std::string> w;
        for (std::string t; words >> t;)
            w.push_back(t);
        if (w.empty())
            continue;
        SurfaceRule r = parseRule(w, source, line);
        for (const auto &o : out.rules_)
            if (o.surface.name == r.surface.name &&
                (o.surface.weight != r.surface.weight || o.surface.colour != r.surface.colour))
                fail(source, line,
                     "class '" + r.surface.name + "' has another weight or colour at line " + std::to_string(o.line));
        out.rules_.push_back(std::move(r));
        lastLine = line;
        if (out.rules_.size() > 250)
            fail(source, line, "more than 250 rules");
    }
    if (out.rules_.empty())
        throw MapError(source, "has no rules (NAME WEIGHT R,G,B [FEATURE=LO..HI ...] per line)");
    checkPartition(out.rules_, out.features(), source, lastLine);
    return out;
}

terraplan::imagery::SurfaceRules terraplan::imagery::SurfaceRules::fromFile(const std::string &path)
{
    return parse(maps::readTextFile(path, "rules file"), path);
}

std::vector<terraplan::imagery::Feature> terraplan::imagery::SurfaceRules::features() const
{
    std::vector<Feature> out;
    for (int f = 0; f < FEATURE_COUNT; ++f)
        for (const auto &r : rules_)
            if (r.ranges[f])
            {
                out.push_back(static_cast<Feature>(f));
                break;
            }
    return out;
}

terraplan::imagery::Classification terraplan::imagery::SurfaceRules::classify(const SurfaceFeatures &f) const
{
    const std::vector<Feature> used = features();
    for (Feature u : used)
        if (!f.has(u))
            for (const auto &r : rules_)
                if (r.ranges[static_cast<int>(u)])
                    fail(source_, r.line,
                         std::string("rule '") + r.surface.name + "' needs " + featureName(u) +
                             (u == Feature::NDVI ? ", which needs a near-infrared band (--nir BAND)"
                                                 : ", which needs a DEM (--dem FILE)"));
    Classification out;
    // Classes: one per distinct name, in the order of their first rule.
    std::vector<int> classOfRule;
    for (const auto &r : rules_)
    {
        int c = -1;
        for (std::size_t k = 0; k < out.classes.size(); ++k)
            if (out.classes[k].name == r.surface.name)
                c = static_cast<int>(k);
        if (c < 0)
        {
            c = static_cast<int>(out.classes.size());
            SurfaceClass s = r.surface;
            s.description = "rule line " + std::to_string(r.line);
            out.classes.push_back(s);
        }
        classOfRule.push_back(c);
    }
    const std::size_t m = f.roadCells.size();
    out.classOf.assign(m, Classification::NO_CLASS);
    std::array<float, FEATURE_COUNT> v{};
    for (std::size_t k = 0; k < m; ++k)
    {
        for (Feature u : used)
            v[static_cast<int>(u)] = f.value(u, k);
        for (std::size_t r = 0; r < rules_.size(); ++r)
            if (rules_[r].matches(v))
            {
                out.classOf[k] = static_cast<std::uint8_t>(classOfRule[r]);
                break;
            }
    }
    return out;
}
