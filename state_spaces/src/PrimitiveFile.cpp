// The primitives file: a text header (format version, headings, cell size, turning radius,
// reverse) and one line per primitive "from to dx dy reverse".
#include <terraplan/state_spaces/MotionPrimitives.h>

#include "MotionPrimitivesData.h"

#include <terraplan/maps/MapError.h>
#include <terraplan/maps/TextFile.h>
#include <terraplan/maps/TextNumber.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>
#include <sstream>
#include <tuple>
#include <unistd.h>

namespace tss = terraplan::state_spaces;
using terraplan::maps::MapError;

namespace
{
    constexpr const char *MAGIC = "terraplan-primitives";

    /** Whitespace-separated words of a line. */
    std::vector<std::string> words(const std::string &line)
    {
        std::istringstream in(line);
        std::vector<std::string> out;
        for (std::string w; in >> w;)
            out.push_back(w);
        return out;
    }

    /** A number as a person reads it. */
    std::string fmt(double v)
    {
        std::ostringstream s;
        s.precision(10);
        s << v;
        return s.str();
    }

    /** Relative equality to 1e-9. */
    bool close(double a, double b)
    {
        return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
    }

    /** The reader: the file's name and the line being read, for the error lines. */
    class Reader
    {
    public:
        Reader(std::string path, const std::string &text) : path_(std::move(path))
        {
            std::istringstream in(text);
            for (std::string line; std::getline(in, line);)
            {
                if (!line.empty() && line.back() == '\r')
                    line.pop_back();
                lines_.push_back(line);
            }
        }

        /** The next line that is not blank nor a comment, as words; empty at the end. */
        std::vector<std::string> next()
        {
            while (at_ < lines_.size())
            {
                auto w = words(lines_[at_++]);
                if (!w.empty() && w[0][0] != '#')
                    return w;
            }
            return {};
        }

        /** Throws "FILE:LINE: problem" for the line last returned (or the end of the file). */
        [[noreturn]] void fail(const std::string &problem) const
        {
            throw MapError(path_ + ":" + std::to_string(std::max<std::size_t>(at_, 1)), problem);
        }

        /** A header line "key values..." with \e count values. */
        std::vector<std::string> header(const std::string &key, std::size_t count)
        {
            auto w = next();
            if (w.empty())
                fail("ends before the '" + key + "' line");
            if (w[0] != key || w.size() != count + 1)
                fail("expected '" + key + "' and " + std::to_string(count) + " value(s), found '" + joined(w) + "'");
            return {w.begin() + 1, w.end()};
        }

        /** A finite number. */
        double number(const std::string &word, const std::string &what) const
        {
            const auto v = terraplan::maps::parseFiniteNumber(word);
            if (!v)
                fail(what + " is not a number: '" + word + "'");
            return *v;
        }

        /** An integer in [lo, hi]. */
        long integer(const std::string &word, const std::string &what, long lo, long hi) const
        {
            const double v = number(word, what);
            if (v != std::floor(v) || v < lo || v > hi)
                fail(what + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not '" +
                     word + "'");
            return static_cast<long>(v);
        }

        static std::string joined(const std::vector<std::string> &w)
        {
            std::string s;
            for (const auto &x : w)
                s += (s.empty() ? "" : " ") + x;
            return s;
        }

    private:
        std::string path_;
        std::vector<std::string> lines_;
        std::size_t at_{0};
    };
}  // namespace

void tss::writeMotionPrimitives(std::ostream &out, const MotionPrimitives &primitives)
{
    std::ostringstream s;
    s.precision(17);
    const bool cellVectors = primitives.scheme() == HeadingScheme::CELL_VECTORS && primitives.headings() == 16;
    s << MAGIC << " 1\n";
    s << "# motion primitives of '" << primitives.vehicle().name << "': every line is the vehicle space's own curve\n"
      << "# from the centre of cell (0,0) at heading 'from' to the centre of cell (dx, dy) at heading 'to'\n"
      << "# (dx columns east, dy rows south); reverse = 1 when it drives a piece backwards\n";
    s << "headings " << primitives.headings() << ' ' << (cellVectors ? "cell_vectors" : "uniform") << '\n';
    s << "cell " << primitives.cell().dx << ' ' << primitives.cell().dy << '\n';
    s << "radius " << primitives.vehicle().turningRadius << '\n';
    s << "reverse " << (primitives.vehicle().reverse ? 1 : 0) << '\n';
    s << "primitives " << primitives.size() << '\n';
    s << "# from to dx dy reverse\n";
    for (unsigned k = 0; k < primitives.headings(); ++k)
        for (const auto &p : primitives.from(k))
            s << p.fromHeading << ' ' << p.toHeading << ' ' << p.end.dx << ' ' << p.end.dy << ' ' << (p.reverse ? 1 : 0)
              << '\n';
    out << s.str();
}

void tss::writeMotionPrimitivesFile(const std::string &path, const MotionPrimitives &primitives)
{
    std::error_code ec;
    if (std::filesystem::exists(path, ec))
    {
        // Replace only a file of ours.
        std::ifstream in(path);
        std::string first;
        in >> first;
        if (first != MAGIC)
            throw MapError(path, "exists and is not a primitives file: not replaced");
    }
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw MapError(path, "cannot write the primitives file");
        writeMotionPrimitives(out, primitives);
        out.close();
        if (!out)
        {
            std::filesystem::remove(tmp, ec);
            throw MapError(path, "cannot write the primitives file");
        }
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec)
    {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw MapError(path, "cannot write the primitives file (" + ec.message() + ")");
    }
}

tss::MotionPrimitives tss::readMotionPrimitivesFile(const std::string &path, const VehicleSpace &space,
                                                    double sweepStep)
{
    const auto t0 = std::chrono::steady_clock::now();
    Reader in(path, maps::readTextFile(path, "primitives file"));
    {
        const auto w = in.next();
        if (w.size() != 2 || w[0] != MAGIC)
            in.fail(std::string("is not a primitives file (expected '") + MAGIC + " 1' first)");
        if (w[1] != "1")
            in.fail("format version " + w[1] + " is not known (expected 1)");
    }
    auto data = std::make_shared<MotionPrimitives::Data>();
    data->cell = space.frame().cell;
    data->vehicle = space.vehicle();
    const auto h = in.header("headings", 2);
    const auto K = static_cast<unsigned>(in.integer(h[0], "the number of headings", 4, 3600));
    if (h[1] == "cell_vectors")
    {
        if (K != 16)
            in.fail("cell_vectors headings need 16 headings, not " + h[0]);
        data->scheme = HeadingScheme::CELL_VECTORS;
    }
    else if (h[1] == "uniform")
        data->scheme = HeadingScheme::UNIFORM;
    else
        in.fail("the heading scheme must be cell_vectors or uniform, not '" + h[1] + "'");
    data->yaws = latticeHeadings(K, data->scheme, data->cell);
    data->from.resize(K);
    const auto c = in.header("cell", 2);
    const double cdx = in.number(c[0], "the cell size"), cdy = in.number(c[1], "the cell size");
    if (!close(cdx, data->cell.dx) || !close(cdy, data->cell.dy))
        in.fail("made for cells of " + c[0] + " x " + c[1] + " m, the map's are " + fmt(data->cell.dx) + " x " +
                fmt(data->cell.dy) + " m");
    const auto r = in.header("radius", 1);
    const double radius = in.number(r[0], "the turning radius");
    if (!close(radius, data->vehicle.turningRadius))
        in.fail("made for a turning radius of " + r[0] + " m, the vehicle's is " + fmt(data->vehicle.turningRadius) +
                " m");
    const bool reverse = in.integer(in.header("reverse", 1)[0], "reverse", 0, 1) == 1;
    if (reverse && !data->vehicle.reverse)
        in.fail("made for a vehicle that reverses; '" + data->vehicle.name + "' may not");
    const long count = in.integer(in.header("primitives", 1)[0], "the number of primitives", 0, 1000000);
    const MetricFrame frame = space.frame();
    std::set<std::tuple<long, long, long, long>> seen;
    for (long i = 0; i < count; ++i)
    {
        const auto w = in.next();
        if (w.empty())
            in.fail("ends after " + std::to_string(i) + " of the " + std::to_string(count) +
                    " primitives it announces");
        if (w.size() != 5)
            in.fail("expected 'from to dx dy reverse', found '" + Reader::joined(w) + "'");
        const long from = in.integer(w[0], "from", 0, K - 1), to = in.integer(w[1], "to", 0, K - 1);
        const long ex = in.integer(w[2], "dx", -100000, 100000), ey = in.integer(w[3], "dy", -100000, 100000);
        const bool back = in.integer(w[4], "reverse", 0, 1) == 1;
        if (back && !reverse)
            in.fail("a reverse primitive in a file whose header says reverse 0");
        if (!seen.insert({from, to, ex, ey}).second)
            in.fail("the primitive " + Reader::joined(w) + " is there twice");
        const CellOffset end{static_cast<int>(ex), static_cast<int>(ey)};
        VehicleCurve curve = detail::latticeCurve(space, data->yaws[from], end, data->yaws[to]);
        if (curve.empty())
            in.fail("the primitive does not move");
        if (!detail::curveEndsAt(frame, curve, end, data->yaws[to]))
            in.fail("the vehicle's curve does not end on cell (" + w[2] + ", " + w[3] + ") at heading " + w[1]);
        const bool anyBack = std::any_of(curve.begin(), curve.end(), [](const CurvePiece &p) { return p.reverse; });
        if (anyBack != back)
            in.fail(std::string("the vehicle's curve ") + (anyBack ? "drives backwards, the line says reverse 0"
                                                                   : "drives forwards only, the line says reverse 1"));
        MotionPrimitive p;
        p.fromHeading = static_cast<unsigned>(from);
        p.toHeading = static_cast<unsigned>(to);
        p.end = end;
        p.curve = std::move(curve);
        data->from[p.fromHeading].push_back(std::move(p));
    }
    if (!in.next().empty())
        in.fail("more primitive lines than the " + std::to_string(count) + " it announces");
    detail::finishPrimitives(*data, sweepStep);
    data->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return MotionPrimitives(data);
}
