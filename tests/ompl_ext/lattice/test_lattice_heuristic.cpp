// LatticeSE2's heuristic against the brute-force lattice cost-to-go: on random small maps (0.5 m
// and 0.5 x 0.7 m cells, the car, 8 and 16 headings), the SE(2) lattice's cost-to-go of a goal
// state by Bellman-Ford backwards over all lattice states, every motion costed by
// VehicleRoadObjective::motionCost and checked by si->checkMotion (the primitives' curves, not the
// tables); then for every state s with a finite cost-to-go V(s): the 2D field (LowerBoundField,
// with its tight cells) at s's cell <= V(s), and w_min x the curve length from s to the goal
// <= V(s).
#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/PrimitiveCosts.h>
#include <terraplan/objectives/VehicleRoadObjective.h>
#include <terraplan/ompl_ext/src/lattice/LowerBoundField.h>
#include <terraplan/state_spaces/MotionPrimitives.h>
#include <terraplan/state_spaces/VehicleModel.h>
#include <terraplan/state_spaces/VehicleSpaceInformation.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{
    namespace mp = terraplan::maps;
    namespace ss = terraplan::state_spaces;
    namespace to = terraplan::objectives;
    namespace tl = terraplan::ompl_ext::detail::lattice;
    namespace ob = ompl::base;
    constexpr double INF = std::numeric_limits<double>::infinity();

    /** A w x h map: free at random weights (1, 2 or 5), with random blocked boxes. */
    mp::RoadMapPtr randomMap(std::mt19937 &rng, int w, int h, mp::CellSize cell)
    {
        std::vector<float> weights(static_cast<std::size_t>(w) * h);
        std::uniform_int_distribution<int> pick(0, 2), bx(0, w - 1), by(0, h - 1), side(1, 4);
        const float classes[] = {1.f, 2.f, 5.f};
        for (auto &v : weights)
            v = classes[pick(rng)];
        for (int b = 0; b < 3; ++b)
        {
            const int x0 = bx(rng), y0 = by(rng), x1 = std::min(w, x0 + side(rng)), y1 = std::min(h, y0 + side(rng));
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x)
                    weights[static_cast<std::size_t>(y) * w + x] = mp::BLOCKED;
        }
        return std::make_shared<mp::RoadMap>(w, h, std::move(weights), cell, "random");
    }

    struct Edge
    {
        std::uint32_t from, to;
        double cost;
    };

    /** One trial: the brute-force cost-to-go and both heuristics; returns the states checked. */
    int checkTrial(std::mt19937 &rng, int w, int h, mp::CellSize cell, unsigned headings, const ss::VehicleModel &car,
                   int trial)
    {
        const auto roads = randomMap(rng, w, h, cell);
        const auto si = ss::makeVehicleSpaceInformation(roads, car);
        const auto opt = to::makeVehicleRoadObjective(si, roads);
        const ss::VehicleSpace &space = *ss::vehicleSpaceOf(si->getStateSpace().get());
        ss::PrimitiveOptions options;
        options.headings = headings;
        const ss::MotionPrimitives prims = ss::makeMotionPrimitives(space, options);
        const to::PrimitiveCostTable table(roads, prims, car.reverseFactor);

        const std::uint32_t cells = static_cast<std::uint32_t>(w * h);
        const auto id = [&](std::uint32_t c, unsigned k) { return c * headings + k; };
        ob::ScopedState<> a(si), b(si);
        const auto pose = [&](ob::ScopedState<> &s, std::uint32_t c, unsigned k)
        { ss::VehicleSpace::setPose(s.get(), c % w + 0.5, c / w + 0.5, prims.headingYaw(k)); };

        // Every lattice motion between valid states, by the objective and the motion validator.
        std::vector<char> valid(static_cast<std::size_t>(cells) * headings);
        for (std::uint32_t c = 0; c < cells; ++c)
            for (unsigned k = 0; k < headings; ++k)
            {
                pose(a, c, k);
                valid[id(c, k)] = si->isValid(a.get());
            }
        std::vector<Edge> edges;
        for (std::uint32_t c = 0; c < cells; ++c)
            for (unsigned k = 0; k < headings; ++k)
            {
                if (!valid[id(c, k)])
                    continue;
                pose(a, c, k);
                for (const ss::MotionPrimitive &p : prims.from(k))
                {
                    const int x = static_cast<int>(c % w) + p.end.dx, y = static_cast<int>(c / w) + p.end.dy;
                    if (x < 0 || y < 0 || x >= w || y >= h)
                        continue;
                    const std::uint32_t e = static_cast<std::uint32_t>(y * w + x);
                    if (!valid[id(e, p.toHeading)])
                        continue;
                    pose(b, e, p.toHeading);
                    const double cost = opt->motionCost(a.get(), b.get()).value();
                    if (std::isfinite(cost) && si->checkMotion(a.get(), b.get()))
                        edges.push_back({id(c, k), id(e, p.toHeading), cost});
                }
            }

        // The goal: a random valid lattice state; of up to 5 drawn, the first that at least 100
        // states reach (a forward-only car reaches few goals on a small map), else the best.
        std::vector<std::uint32_t> validIds;
        for (std::uint32_t i = 0; i < valid.size(); ++i)
            if (valid[i])
                validIds.push_back(i);
        if (validIds.empty())
            return 0;
        const auto costToGo = [&](std::uint32_t goal)
        {
            std::vector<double> V(valid.size(), INF);
            V[goal] = 0.0;
            for (std::size_t round = 0; round < V.size(); ++round)
            {
                bool changed = false;
                for (const Edge &e : edges)
                    if (V[e.to] + e.cost < V[e.from])
                    {
                        V[e.from] = V[e.to] + e.cost;
                        changed = true;
                    }
                if (!changed)
                    break;
            }
            return V;
        };
        std::uint32_t goal = 0;
        std::vector<double> V;
        long reached = -1;
        for (int draw = 0; draw < 5 && reached < 100; ++draw)
        {
            const std::uint32_t g = validIds[std::uniform_int_distribution<std::size_t>(0, validIds.size() - 1)(rng)];
            std::vector<double> v = costToGo(g);
            const long n = std::count_if(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
            if (n > reached)
            {
                reached = n;
                goal = g;
                V = std::move(v);
            }
        }

        // The field as LatticeSE2 builds it: one relaxed move per primitive (PrimitiveCostTable's
        // reference cells), the tight cells blocked, seeded at the goal's cell.
        std::vector<tl::RelaxedMove> moves;
        for (unsigned k = 0; k < headings; ++k)
            for (unsigned i = 0; i < prims.from(k).size(); ++i)
            {
                tl::RelaxedMove m;
                m.dx = prims.from(k)[i].end.dx;
                m.dy = prims.from(k)[i].end.dy;
                for (const to::CellLength &cl : table.cells(k, i))
                {
                    m.weightedMetres += cl.metres * (cl.reverse ? car.reverseFactor : 1.0);
                    m.cells.push_back({cl.cell.dx, cl.cell.dy});
                }
                moves.push_back(std::move(m));
            }
        tl::LowerBoundField field(
            w, h, [&table](std::uint32_t c) { return table.weight(c); }, moves);
        field.blockTightCells(cell, tl::referenceRadius(car));
        field.compute({goal / headings}, INF);

        const double wMin = table.minWeight();
        ob::ScopedState<> g(si);
        pose(g, goal / headings, goal % headings);
        int checked = 0, informative = 0;
        for (std::uint32_t i = 0; i < V.size(); ++i)
        {
            if (!std::isfinite(V[i]))
                continue;
            ++checked;
            const double tol = 1e-9 * std::max(1.0, V[i]);
            const double f = field.at(i / headings);
            EXPECT_LE(f, V[i] + tol) << "trial " << trial << ": field at cell " << i / headings << " heading "
                                     << i % headings;
            pose(a, i / headings, i % headings);
            const double curve = wMin * space.curveLengthBetween(a.get(), g.get());
            EXPECT_LE(curve, V[i] + tol) << "trial " << trial << ": w_min x curve length at cell " << i / headings
                                         << " heading " << i % headings;
            informative += f > curve + tol;
        }
        // The field is not vacuous: somewhere it is tighter than the curve bound.
        if (checked > 20)
        {
            EXPECT_GT(informative, 0) << "trial " << trial;
        }
        return checked;
    }
}  // namespace

TEST(LatticeHeuristic, FieldAndCurveBoundsBelowTheBruteForceCostToGo)
{
    std::mt19937 rng(1603);
    const ss::VehicleModel car = ss::carVehicle();
    ss::VehicleModel forward = car;
    forward.reverse = false;
    int checked = 0;
    const mp::CellSize cells[] = {{0.5, 0.5}, {0.5, 0.7}};
    // (K, cells, vehicle): 8 and 16 headings, both cell shapes, the car and the forward-only car.
    for (int trial = 0; trial < 5; ++trial)
    {
        const unsigned k = trial < 3 ? 8u : 16u;
        const bool forwardOnly = trial == 2 || trial == 4;  // on a larger map: it turns round in fewer places
        checked += checkTrial(rng, forwardOnly ? 48 : 30, forwardOnly ? 36 : 22, cells[trial % 2], k,
                              forwardOnly ? forward : car, trial);
        if (::testing::Test::HasFailure())
            return;
    }
    EXPECT_GT(checked, 500);
}
