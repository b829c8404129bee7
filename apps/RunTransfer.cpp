#include "apps/RunTransfer.h"

#include <ompl/geometric/PathGeometric.h>

#include <cstdio>
#include <stdexcept>

namespace
{
    using terraplan::apps::BestPath;
    using terraplan::apps::SavedPath;
    using Properties = std::map<std::string, std::string>;

    /** Fields as text: a count or a number is its digits and a newline, a string its length, a
        colon and its bytes. */
    class Writer
    {
    public:
        void count(std::size_t n) { out_ += std::to_string(n) + '\n'; }
        void real(double v)
        {
            char text[40];
            std::snprintf(text, sizeof text, "%.17g\n", v);
            out_ += text;
        }
        void text(const std::string &s)
        {
            out_ += std::to_string(s.size()) + ':';
            out_ += s;
        }
        void properties(const Properties &p)
        {
            count(p.size());
            for (const auto &[key, value] : p)
            {
                text(key);
                text(value);
            }
        }
        void points(const terraplan::apps::BenchPoints &pts)
        {
            count(pts.size());
            for (const auto &p : pts)
            {
                real(p[0]);
                real(p[1]);
            }
        }
        void reals(const std::vector<double> &v)
        {
            count(v.size());
            for (double x : v)
                real(x);
        }
        std::string bytes() const { return out_; }

    private:
        std::string out_;
    };

    class Reader
    {
    public:
        explicit Reader(const std::string &in) : in_(in) {}

        std::size_t count() { return static_cast<std::size_t>(std::stoull(line())); }
        double real() { return std::stod(line()); }
        std::string text()
        {
            const auto colon = in_.find(':', at_);
            if (colon == std::string::npos)
                fail();
            const auto n = static_cast<std::size_t>(std::stoull(in_.substr(at_, colon - at_)));
            if (colon + 1 + n > in_.size())
                fail();
            std::string s = in_.substr(colon + 1, n);
            at_ = colon + 1 + n;
            return s;
        }
        Properties properties()
        {
            Properties p;
            for (std::size_t i = count(); i > 0; --i)
            {
                std::string key = text();
                p[key] = text();
            }
            return p;
        }
        terraplan::apps::BenchPoints points()
        {
            terraplan::apps::BenchPoints pts(count());
            for (auto &p : pts)
                p = {real(), real()};
            return pts;
        }
        std::vector<double> reals()
        {
            std::vector<double> v(count());
            for (double &x : v)
                x = real();
            return v;
        }
        bool done() const { return at_ == in_.size(); }

    private:
        std::string line()
        {
            const auto end = in_.find('\n', at_);
            if (end == std::string::npos || end == at_)
                fail();
            std::string s = in_.substr(at_, end - at_);
            at_ = end + 1;
            return s;
        }
        [[noreturn]] static void fail() { throw std::runtime_error("a run's results came back cut short"); }

        const std::string &in_;
        std::size_t at_{0};
    };
}  // namespace

std::string terraplan::apps::encodeRunTransfer(const RunTransfer &t)
{
    Writer w;
    w.properties(t.run);
    w.properties(t.common);
    w.count(t.progressNames.size());
    for (const auto &name : t.progressNames)
        w.text(name);
    w.count(t.progress ? 1 : 0);
    if (t.progress)
    {
        w.count(t.progress->size());
        for (const auto &point : *t.progress)
            w.properties(point);
    }
    w.count(t.best ? 1 : 0);
    if (t.best)
    {
        w.real(t.best->cost);
        w.points(t.best->points);
        w.count(t.best->run);
        const auto &path = t.best->path;
        w.count(path ? path->getStateCount() : 0);
        if (path)
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
            {
                std::vector<double> reals;
                path->getSpaceInformation()->getStateSpace()->copyToReals(reals, path->getState(i));
                w.reals(reals);
            }
    }
    w.count(t.saved.size());
    for (const auto &s : t.saved)
    {
        w.count(s.planner);
        w.count(s.run);
        w.points(s.points);
        w.reals(s.yaws);
    }
    return w.bytes();
}

terraplan::apps::RunTransfer terraplan::apps::decodeRunTransfer(const std::string &bytes,
                                                                const ompl::base::SpaceInformationPtr &si)
{
    Reader r(bytes);
    RunTransfer t;
    try
    {
        t.run = r.properties();
        t.common = r.properties();
        t.progressNames.resize(r.count());
        for (auto &name : t.progressNames)
            name = r.text();
        if (r.count() != 0)
        {
            t.progress.emplace(r.count());
            for (auto &point : *t.progress)
                point = r.properties();
        }
        if (r.count() != 0)
        {
            BestPath b{r.real(), r.points(), r.count(), nullptr};
            const std::size_t states = r.count();
            if (states > 0)
            {
                auto path = std::make_shared<ompl::geometric::PathGeometric>(si);
                ompl::base::State *state = si->allocState();
                for (std::size_t i = 0; i < states; ++i)
                {
                    si->getStateSpace()->copyFromReals(state, r.reals());
                    path->append(state);
                }
                si->freeState(state);
                b.path = path;
            }
            t.best = b;
        }
        t.saved.resize(r.count());
        for (auto &s : t.saved)
        {
            s.planner = r.count();
            s.run = r.count();
            s.points = r.points();
            s.yaws = r.reals();
        }
    }
    catch (const std::logic_error &)  // stoull, stod: not a number
    {
        throw std::runtime_error("a run's results came back garbled");
    }
    if (!r.done())
        throw std::runtime_error("a run's results came back garbled");
    return t;
}
