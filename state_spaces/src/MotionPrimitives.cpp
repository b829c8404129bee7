#include <terraplan/state_spaces/MotionPrimitives.h>

#include "MotionPrimitivesData.h"

#include <terraplan/state_spaces/VehicleCollision.h>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <tuple>

namespace ob = ompl::base;
namespace tss = terraplan::state_spaces;

namespace
{
    constexpr double TWO_PI = 2.0 * M_PI;

    /** The K = 16 cell vectors (east, north) of HeadingScheme::CELL_VECTORS, counter-clockwise
        from east. */
    constexpr int CELL_VECTORS[16][2] = {{1, 0},  {2, 1},   {1, 1},   {1, 2},   {0, 1},  {-1, 2}, {-1, 1}, {-2, 1},
                                         {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2}, {0, -1}, {1, -2}, {1, -1}, {2, -1}};

    /** A yaw normalised as VehicleSpace::setPose stores it: [-pi, pi). */
    double normalisedYaw(double yaw)
    {
        double a = std::remainder(yaw, TWO_PI);
        if (a >= M_PI)
            a -= TWO_PI;
        return a;
    }

    /** |a - b| modulo 2 pi, in [0, pi]. */
    double yawGap(double a, double b)
    {
        return std::abs(std::remainder(a - b, TWO_PI));
    }

    /** The cache key of one generation: every number that changes the primitives, exactly. */
    std::string cacheKey(const tss::VehicleSpace &space, const tss::PrimitiveOptions &o)
    {
        std::ostringstream key;
        key.precision(17);
        const auto &v = space.vehicle();
        const bool rs = dynamic_cast<const tss::ReedsSheppVehicleSpace *>(&space) != nullptr;
        key << (rs ? "rs" : "dubins") << ' ' << v.name.size() << ' ' << v.name << ' ' << v.turningRadius << ' '
            << v.reverse << ' ' << space.frame().cell.dx << ' ' << space.frame().cell.dy << ' ' << o.headings << ' '
            << o.maxLength << ' ' << int(o.scheme) << ' ' << o.maxTurn << ' ' << o.sweepStep << ' ' << o.gentleTurns
            << " |";
        for (const auto &p : v.footprint)
            key << ' ' << p[0] << ' ' << p[1];
        return key.str();
    }

    /** Whether \e curve drives any piece backwards / forwards. */
    bool anyReverse(const tss::VehicleCurve &curve)
    {
        return std::any_of(curve.begin(), curve.end(), [](const tss::CurvePiece &p) { return p.reverse; });
    }
    bool anyForward(const tss::VehicleCurve &curve)
    {
        return std::any_of(curve.begin(), curve.end(), [](const tss::CurvePiece &p) { return !p.reverse; });
    }

    /** A lattice state in an SE(2) state of OMPL (allocated once per generation). */
    class LatticeStates
    {
    public:
        LatticeStates() : from_(se2_.allocState()), to_(se2_.allocState()) {}
        ~LatticeStates()
        {
            se2_.freeState(from_);
            se2_.freeState(to_);
        }
        LatticeStates(const LatticeStates &) = delete;
        LatticeStates &operator=(const LatticeStates &) = delete;

        /** The space's curve from cell (0,0)'s centre at \e yawFrom to \e end's centre at
            \e yawTo. */
        tss::VehicleCurve curve(const tss::VehicleSpace &space, double yawFrom, tss::CellOffset end, double yawTo)
        {
            tss::VehicleSpace::setPose(from_, 0.5, 0.5, yawFrom);
            tss::VehicleSpace::setPose(to_, end.dx + 0.5, end.dy + 0.5, yawTo);
            return space.curve(from_, to_);
        }

    private:
        ob::SE2StateSpace se2_;
        ob::State *from_;
        ob::State *to_;
    };

    /** Whether \e curve ends on \e end's centre with heading \e yawTo (1e-6 m, 1e-6 rad). */
    bool endsAt(const tss::MetricFrame &frame, const tss::VehicleCurve &curve, tss::CellOffset end, double yawTo)
    {
        if (curve.empty())
            return false;
        const tss::Pose e = curve.back().end();
        const tss::Pose want = frame.toMetric(end.dx + 0.5, end.dy + 0.5, yawTo);
        return std::abs(e.x - want.x) <= 1e-6 && std::abs(e.y - want.y) <= 1e-6 && yawGap(e.yaw, yawTo) <= 1e-6;
    }

    /** The automatic sweep step [m]. */
    double sweepStepFor(double step, tss::MetricFrame frame)
    {
        return step > 0.0 ? step : std::min(0.01, std::min(frame.cell.dx, frame.cell.dy) / 50.0);
    }

    /** A candidate primitive of the generation. */
    struct Candidate
    {
        tss::CellOffset end;
        tss::VehicleCurve curve;
        double length{0.0};
        double chord{0.0};
    };

    /** Strict order of candidates: shorter first, then the smaller end offset (determinism). */
    bool shorter(const Candidate &a, const Candidate &b)
    {
        return std::make_tuple(a.length, std::abs(a.end.dx) + std::abs(a.end.dy), a.end.dy, a.end.dx) <
               std::make_tuple(b.length, std::abs(b.end.dx) + std::abs(b.end.dy), b.end.dy, b.end.dx);
    }
}  // namespace

// --- MotionPrimitives --------------------------------------------------------------------------

tss::MotionPrimitives::MotionPrimitives(std::shared_ptr<const Data> data) : data_(std::move(data)) {}

tss::MotionPrimitives::MotionPrimitives() : data_(std::make_shared<const Data>()) {}

unsigned tss::MotionPrimitives::headings() const
{
    return static_cast<unsigned>(data_->yaws.size());
}

double tss::MotionPrimitives::headingYaw(unsigned k) const
{
    return data_->yaws.at(k);
}

std::optional<unsigned> tss::MotionPrimitives::headingOf(double yaw) const
{
    if (!std::isfinite(yaw))
        return std::nullopt;
    for (unsigned k = 0; k < data_->yaws.size(); ++k)
        if (yawGap(yaw, data_->yaws[k]) <= 1e-9)
            return k;
    return std::nullopt;
}

const std::vector<tss::MotionPrimitive> &tss::MotionPrimitives::from(unsigned k) const
{
    return data_->from.at(k);
}

std::size_t tss::MotionPrimitives::size() const
{
    std::size_t n = 0;
    for (const auto &f : data_->from)
        n += f.size();
    return n;
}

int tss::MotionPrimitives::reach() const
{
    return data_->reach;
}

std::size_t tss::MotionPrimitives::bytes() const
{
    std::size_t b = sizeof(Data) + data_->yaws.capacity() * sizeof(double) +
                    data_->from.capacity() * sizeof(std::vector<MotionPrimitive>);
    for (const auto &f : data_->from)
        for (const auto &p : f)
            b += sizeof(MotionPrimitive) + p.curve.capacity() * sizeof(CurvePiece) +
                 p.swept.capacity() * sizeof(CellOffset);
    return b;
}

terraplan::maps::CellSize tss::MotionPrimitives::cell() const
{
    return data_->cell;
}

const tss::VehicleModel &tss::MotionPrimitives::vehicle() const
{
    return data_->vehicle;
}

tss::HeadingScheme tss::MotionPrimitives::scheme() const
{
    return data_->scheme;
}

double tss::MotionPrimitives::seconds() const
{
    return data_->seconds;
}

// --- headings, swept cells ---------------------------------------------------------------------

std::vector<double> tss::latticeHeadings(unsigned headings, HeadingScheme scheme, maps::CellSize cell)
{
    std::vector<double> yaws(headings);
    for (unsigned k = 0; k < headings; ++k)
    {
        if (scheme == HeadingScheme::CELL_VECTORS && headings == 16)
            yaws[k] = normalisedYaw(std::atan2(CELL_VECTORS[k][1] * cell.dy, CELL_VECTORS[k][0] * cell.dx));
        else
            yaws[k] = normalisedYaw(TWO_PI * k / headings);
    }
    return yaws;
}

std::vector<tss::CellOffset> tss::sweptCells(const VehicleModel &vehicle, maps::CellSize cell,
                                             const VehicleCurve &curve, double step)
{
    if (curve.empty() || vehicle.footprint.size() < 3 || !(step > 0.0))
        return {};
    const double R = vehicle.bodyRadius();
    // The cells the body may reach: the curve's box grown by R and a margin [m].
    const Pose start = curve.front().start;
    double xmin = start.x, xmax = start.x, ymin = start.y, ymax = start.y;
    for (const auto &piece : curve)
    {
        // An arc stays within its radius of its chord's ends + the sagitta; a generous bound:
        // its length from the start.
        const Pose a = piece.start;
        xmin = std::min(xmin, a.x - piece.length);
        xmax = std::max(xmax, a.x + piece.length);
        ymin = std::min(ymin, a.y - piece.length);
        ymax = std::max(ymax, a.y + piece.length);
    }
    const double grow = R + 1.0;
    const int c0 = static_cast<int>(std::floor((xmin - grow) / cell.dx));
    const int c1 = static_cast<int>(std::floor((xmax + grow) / cell.dx));
    const int r0 = static_cast<int>(std::floor(-(ymax + grow) / cell.dy));
    const int r1 = static_cast<int>(std::floor(-(ymin - grow) / cell.dy));
    const int w = c1 - c0 + 1, h = r1 - r0 + 1;
    std::vector<char> marked(static_cast<std::size_t>(w) * h, 0);

    // Per row, the columns the latest sample reaching it marked (all marked already): a sample
    // marks only what its interval adds, so the work per sample is about its rows, not its cells.
    std::vector<int> lastA(static_cast<std::size_t>(h), 1), lastB(static_cast<std::size_t>(h), 0);
    auto mark = [&](int r, int a, int b)
    {
        const std::size_t row = static_cast<std::size_t>(r - r0) * static_cast<std::size_t>(w);
        for (int c = a; c <= b; ++c)
            marked[row + static_cast<std::size_t>(c - c0)] = 1;
    };
    for (const auto &piece : curve)
    {
        const int n = std::max(1, static_cast<int>(std::ceil(piece.length / step)));
        const double hStep = piece.length / n;
        // Between two samples every body point moves at most (1 + |k| R) hStep, so each pose in
        // between is within half of that of one of them; 1e-6 m more for the curve's rounding
        // when it is recomputed elsewhere on the map.
        const double rho = 0.5 * (1.0 + std::abs(piece.yawRate()) * R) * hStep + 1e-6;
        for (int i = 0; i <= n; ++i)
        {
            const auto poly = footprintAt(vehicle, piece.at(i == n ? piece.length : hStep * i));
            double yLow = poly[0][1], yHigh = yLow;
            for (const auto &v : poly)
            {
                yLow = std::min(yLow, v[1]);
                yHigh = std::max(yHigh, v[1]);
            }
            const int b0 = std::max(r0, static_cast<int>(std::floor(-(yHigh + rho) / cell.dy)));
            const int b1 = std::min(r1, static_cast<int>(std::floor(-(yLow - rho) / cell.dy)));
            for (int r = b0; r <= b1; ++r)
            {
                // Row r's cells grown by rho on every side overlap the polygon with positive area
                // iff the polygon meets the open strip ylo < Y < yhi and the cell's grown column
                // meets the open x-range (xa, xb) of the polygon within the strip (both convex).
                const double ylo = -(r + 1) * cell.dy - rho, yhi = -r * cell.dy + rho;
                if (!(yHigh > ylo && yLow < yhi))
                    continue;
                double xa = HUGE_VAL, xb = -HUGE_VAL;
                const std::size_t nv = poly.size();
                for (std::size_t e = 0; e < nv; ++e)
                {
                    const auto &p = poly[e];
                    const auto &q = poly[(e + 1) % nv];
                    if (p[1] >= ylo && p[1] <= yhi)
                    {
                        xa = std::min(xa, p[0]);
                        xb = std::max(xb, p[0]);
                    }
                    for (const double line : {ylo, yhi})
                        if ((p[1] - line) * (q[1] - line) < 0.0)
                        {
                            const double x = p[0] + (line - p[1]) * (q[0] - p[0]) / (q[1] - p[1]);
                            xa = std::min(xa, x);
                            xb = std::max(xb, x);
                        }
                }
                if (!(xa < xb))
                    continue;
                const int a = std::max(c0, static_cast<int>(std::floor((xa - rho) / cell.dx)));
                const int b = std::min(c1, static_cast<int>(std::ceil((xb + rho) / cell.dx)) - 1);
                int &la = lastA[static_cast<std::size_t>(r - r0)], &lb = lastB[static_cast<std::size_t>(r - r0)];
                if (la <= lb && a <= lb && b >= la)
                {
                    mark(r, a, la - 1);
                    mark(r, lb + 1, b);
                }
                else
                    mark(r, a, b);
                la = a;
                lb = b;
            }
        }
    }
    std::vector<CellOffset> out;
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c)
            if (marked[static_cast<std::size_t>(r) * w + c] != 0)
                out.push_back({c + c0, r + r0});
    return out;
}

// --- generation --------------------------------------------------------------------------------

namespace
{
    /** Whether \e b is \e a driven backwards: the same pieces in the opposite order, each in the
        other direction (then it sweeps the same cells, shifted by -a's end). */
    bool drivenBackwards(const tss::VehicleCurve &a, const tss::VehicleCurve &b)
    {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            const auto &p = a[a.size() - 1 - i];
            const auto &q = b[i];
            if (p.turn != q.turn || p.reverse == q.reverse || std::abs(p.length - q.length) > 1e-9)
                return false;
        }
        return true;
    }
}  // namespace

void tss::detail::finishPrimitives(MotionPrimitives::Data &data, double sweepStep)
{
    const MetricFrame frame{data.cell};
    const double step = sweepStepFor(sweepStep, frame);
    data.reach = 0;
    // Forward primitives first; a reverse one that drives a forward one backwards sweeps its
    // cells shifted by minus its end (the same set of body poses), so they are not swept again.
    std::map<std::tuple<unsigned, unsigned, int, int>, const MotionPrimitive *> forward;
    for (const bool backwards : {false, true})
        for (auto &list : data.from)
            for (auto &p : list)
            {
                if (anyReverse(p.curve) != backwards)
                    continue;
                p.length = curveLength(p.curve);
                p.reverse = backwards;
                const auto it = forward.find({p.toHeading, p.fromHeading, -p.end.dx, -p.end.dy});
                if (backwards && it != forward.end() && drivenBackwards(it->second->curve, p.curve))
                {
                    p.swept = it->second->swept;
                    for (auto &c : p.swept)
                    {
                        c.dx += p.end.dx;
                        c.dy += p.end.dy;
                    }
                }
                else
                    p.swept = sweptCells(data.vehicle, data.cell, p.curve, step);
                if (!backwards)
                    forward[{p.fromHeading, p.toHeading, p.end.dx, p.end.dy}] = &p;
                data.reach = std::max({data.reach, std::abs(p.end.dx), std::abs(p.end.dy)});
                for (const auto &c : p.swept)
                    data.reach = std::max({data.reach, std::abs(c.dx), std::abs(c.dy)});
            }
}

tss::VehicleCurve tss::detail::latticeCurve(const VehicleSpace &space, double yawFrom, CellOffset end, double yawTo)
{
    LatticeStates states;
    return states.curve(space, yawFrom, end, yawTo);
}

bool tss::detail::curveEndsAt(const MetricFrame &frame, const VehicleCurve &curve, CellOffset end, double yawTo)
{
    return endsAt(frame, curve, end, yawTo);
}

namespace
{
    /** The generation itself (see makeMotionPrimitives). */
    std::shared_ptr<tss::MotionPrimitives::Data> generate(const tss::VehicleSpace &space,
                                                          const tss::PrimitiveOptions &options)
    {
        const auto t0 = std::chrono::steady_clock::now();
        auto data = std::make_shared<tss::MotionPrimitives::Data>();
        const tss::MetricFrame frame = space.frame();
        data->cell = frame.cell;
        data->vehicle = space.vehicle();
        data->scheme = options.scheme;
        data->yaws = tss::latticeHeadings(options.headings, options.scheme, frame.cell);
        const unsigned K = options.headings;
        data->from.resize(K);
        const double radius = space.vehicle().turningRadius;
        const double maxLength = options.maxLength > 0.0 ? options.maxLength : 2.5 * radius;
        const double dx = frame.cell.dx, dy = frame.cell.dy;
        const int maxTurn = int(options.maxTurn > 0 ? options.maxTurn : std::max(1L, std::lround(K / 16.0)));

        // Every end cell within maxLength of the start, with its chord [m] and direction [rad],
        // by chord (then offset, for determinism).
        struct DiskCell
        {
            tss::CellOffset end;
            double chord, angle;
        };
        std::vector<DiskCell> disk;
        const int nx = static_cast<int>(std::floor(maxLength / dx)), ny = static_cast<int>(std::floor(maxLength / dy));
        for (int j = -ny; j <= ny; ++j)
            for (int i = -nx; i <= nx; ++i)
            {
                const double chord = std::hypot(i * dx, j * dy);
                if ((i != 0 || j != 0) && chord <= maxLength)
                    disk.push_back({{i, j}, chord, std::atan2(-j * dy, i * dx)});
            }
        std::sort(disk.begin(), disk.end(),
                  [](const DiskCell &a, const DiskCell &b)
                  { return std::tie(a.chord, a.end.dy, a.end.dx) < std::tie(b.chord, b.end.dy, b.end.dx); });
        const double side = std::max(dx, dy);  // [m]
        LatticeStates states;
        std::set<std::tuple<unsigned, unsigned, int, int>> seen;
        auto add = [&](unsigned from, unsigned to, tss::CellOffset end, tss::VehicleCurve curve)
        {
            if (!seen.insert({from, to, end.dx, end.dy}).second)
                return;
            tss::MotionPrimitive p;
            p.fromHeading = from;
            p.toHeading = to;
            p.end = end;
            p.curve = std::move(curve);
            data->from[from].push_back(std::move(p));
        };
        std::vector<Candidate> candidates;
        std::vector<tss::MotionPrimitive> forward;
        for (unsigned k = 0; k < K; ++k)
        {
            const double yaw = data->yaws[k];
            for (int delta = -maxTurn; delta <= maxTurn; ++delta)
            {
                const unsigned k2 = static_cast<unsigned>((int(k) + delta + int(K)) % int(K));
                const double yaw2 = data->yaws[k2];
                const double turn = yawGap(yaw2, yaw);  // [rad]
                // A candidate: the space's curve to `end`, kept when it is what it claims.
                auto consider = [&](const tss::CellOffset &end, double chord) -> bool
                {
                    tss::VehicleCurve curve = states.curve(space, yaw, end, yaw2);
                    if (curve.empty() || anyReverse(curve) || !endsAt(frame, curve, end, yaw2))
                        return false;
                    const double length = tss::curveLength(curve);
                    if (length > 1.3 * chord + radius * turn)
                        return false;
                    candidates.push_back({end, std::move(curve), length, chord});
                    return true;
                };
                // The shortest: the disk in order of chord, a lower bound of the length, so the
                // search stops at the first chord longer than the best length found. A curve with
                // no loop and no backward piece turning by `turn` leaves within about turn + 30
                // degrees of its heading: the other cells are not tried.
                candidates.clear();
                double best = HUGE_VAL;
                for (const auto &[end, chord, angle] : disk)
                {
                    if (chord > best + 1e-9)
                        break;
                    if (yawGap(angle, yaw) > turn + M_PI / 6.0)
                        continue;
                    if (consider(end, chord))
                        best = std::min(best, candidates.back().length);
                }
                if (candidates.empty())
                    continue;
                std::sort(candidates.begin(), candidates.end(), shorter);
                add(k, k2, candidates.front().end, candidates.front().curve);
                if (delta != 0 && options.gentleTurns)
                {
                    // The gentle turn: the shortest one at least twice as far as the tightest.
                    const double from = 2.0 * candidates.front().chord;
                    candidates.clear();
                    best = HUGE_VAL;
                    for (const auto &[end, chord, angle] : disk)
                    {
                        if (chord < from || yawGap(angle, yaw) > turn + M_PI / 6.0)
                            continue;
                        if (chord > best + 1e-9)
                            break;
                        if (consider(end, chord))
                            best = std::min(best, candidates.back().length);
                    }
                    if (!candidates.empty())
                    {
                        std::sort(candidates.begin(), candidates.end(), shorter);
                        add(k, k2, candidates.front().end, candidates.front().curve);
                    }
                }
                if (delta == 0)
                {
                    // The long straight: among the cells at least half maxLength away and at most
                    // one cell off the heading's line, the curve with the least excess over its
                    // chord (an exact straight for lattice-aligned headings), then the longest.
                    candidates.clear();
                    for (const auto &[end, chord, angle] : disk)
                        if (chord >= 0.5 * maxLength && std::sin(std::min(M_PI_2, yawGap(angle, yaw))) * chord <= side)
                            consider(end, chord);
                    const Candidate *longest = nullptr;
                    for (const auto &c : candidates)
                    {
                        const double excess = c.length - c.chord;
                        if (longest == nullptr || excess < longest->length - longest->chord - 1e-9 ||
                            (excess <= longest->length - longest->chord + 1e-9 && c.chord > longest->chord + 1e-9))
                            longest = &c;
                    }
                    if (longest != nullptr)
                        add(k, k2, longest->end, longest->curve);
                }
            }
        }
        if (space.vehicle().reverse)
        {
            // Reverse copies: each forward primitive driven backwards, from its end heading to its
            // start heading, when the space's own curve between those states is all backwards.
            for (unsigned k = 0; k < K; ++k)
                forward.insert(forward.end(), data->from[k].begin(), data->from[k].end());
            for (const auto &p : forward)
            {
                const tss::CellOffset end{-p.end.dx, -p.end.dy};
                tss::VehicleCurve curve = states.curve(space, data->yaws[p.toHeading], end, data->yaws[p.fromHeading]);
                if (curve.empty() || anyForward(curve) || !endsAt(frame, curve, end, data->yaws[p.fromHeading]))
                    continue;
                const double chord = std::hypot(end.dx * dx, end.dy * dy);
                const double turn = yawGap(data->yaws[p.toHeading], data->yaws[p.fromHeading]);
                if (tss::curveLength(curve) > 1.3 * chord + radius * turn)
                    continue;
                add(p.toHeading, p.fromHeading, end, std::move(curve));
            }
        }
        tss::detail::finishPrimitives(*data, options.sweepStep);
        data->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return data;
    }
}  // namespace

tss::MotionPrimitives tss::makeMotionPrimitives(const VehicleSpace &space, const PrimitiveOptions &options)
{
    if (options.headings < 4 || options.headings > 3600)
        throw ompl::Exception("makeMotionPrimitives",
                              "the number of headings must be in [4, 3600], not " + std::to_string(options.headings));
    if (options.maxTurn > options.headings / 4)
        throw ompl::Exception("makeMotionPrimitives", "the largest turn must be at most K / 4 heading steps");
    if (!(options.maxLength >= 0.0 && std::isfinite(options.maxLength)) ||
        !(options.sweepStep >= 0.0 && std::isfinite(options.sweepStep)))
        throw ompl::Exception("makeMotionPrimitives", "the maximum length and sweep step must be finite and >= 0");
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const MotionPrimitives::Data>> cache;
    const std::string key = cacheKey(space, options);
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it == cache.end())
        it = cache.emplace(key, generate(space, options)).first;
    return MotionPrimitives(it->second);
}
