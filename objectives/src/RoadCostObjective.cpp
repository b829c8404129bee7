#include <terraplan/objectives/RoadCostObjective.h>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
    const double *xy(const ompl::base::State *s)
    {
        return s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    }
}  // namespace

terraplan::objectives::RoadCostObjective::RoadCostObjective(const ompl::base::SpaceInformationPtr &si,
                                                            maps::RoadMapPtr map, CostModel model)
    : ompl::base::OptimizationObjective(si), map_(std::move(map)), model_(model)
{
    if (!map_)
        throw ompl::Exception("RoadCostObjective", "no road map");
    description_ = model_ == CostModel::EXACT ? "Road cost (exact line integral)" : "Road cost (paper step model)";
    setCostToGoHeuristic([this](const ompl::base::State *s, const ompl::base::Goal *g) { return goalHeuristic(s, g); });
}

ompl::base::Cost terraplan::objectives::RoadCostObjective::stateCost(const ompl::base::State *) const
{
    return identityCost();
}

ompl::base::Cost terraplan::objectives::RoadCostObjective::motionCost(const ompl::base::State *s1,
                                                                      const ompl::base::State *s2) const
{
    const double *a = xy(s1);
    const double *b = xy(s2);
    return ompl::base::Cost(model_ == CostModel::EXACT ? exactSegmentCost(*map_, a[0], a[1], b[0], b[1])
                                                       : paperSegmentCost(*map_, a[0], a[1], b[0], b[1]));
}

ompl::base::Cost terraplan::objectives::RoadCostObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                                               const ompl::base::State *s2) const
{
    const double *a = xy(s1);
    const double *b = xy(s2);
    const double wMin = map_->minWeight();
    if (model_ == CostModel::EXACT)  // w_min x the straight length [m]
        return ompl::base::Cost(map_->cell().scaledLength(wMin, b[0] - a[0], b[1] - a[1]));
    // Paper: the chain needs at least max(|dcx|, |dcy|) steps between the two cells, of which
    // min(...) can be diagonal at 1.4 each: w_min (max + 0.4 min).
    const double dcx = std::abs(std::floor(b[0]) - std::floor(a[0]));
    const double dcy = std::abs(std::floor(b[1]) - std::floor(a[1]));
    return ompl::base::Cost(wMin * (std::max(dcx, dcy) + 0.4 * std::min(dcx, dcy)));
}

ompl::base::Cost terraplan::objectives::RoadCostObjective::goalHeuristic(const ompl::base::State *s,
                                                                         const ompl::base::Goal *goal) const
{
    const auto *region = dynamic_cast<const ompl::base::GoalRegion *>(goal);
    if (!region)
        return identityCost();
    const double d = std::max(0.0, region->distanceGoal(s));  // [cells]
    const double wMin = map_->minWeight();
    // A path d cells long in pixel coordinates is at least d x min(dx, dy) metres long.
    if (model_ == CostModel::EXACT)
        return ompl::base::Cost(wMin * d * std::min(map_->cell().dx, map_->cell().dy));
    // Paper: cells at Euclidean distance d differ by at least d / sqrt(2) - 1 in the larger
    // coordinate, and every step costs at least w_min.
    return ompl::base::Cost(wMin * std::max(0.0, d / std::sqrt(2.0) - 1.0));
}

terraplan::objectives::LatticeViewPtr terraplan::objectives::RoadCostObjective::latticeView() const
{
    std::call_once(
        latticeOnce_,
        [this]
        {
            const int w = map_->width();
            const int h = map_->height();
            const maps::RoadMap &map = *map_;
            CellBits free;
            // Free flags per class (or per float weight), read a row at a time.
            std::array<std::uint8_t, 256> freeClass{};
            // When the free classes are exactly 1 to k - 1 (as every loader builds them: class 0
            // blocked, the unused rest of the table blocked), a cell is free iff
            // uint8(class - 1) < k - 1: a comparison, which vectorises, rather than a look-up.
            int freeEnd = -1;  // k, or -1 when the table is not of that shape
            if (const float *table = map.weightTable())
            {
                for (std::size_t c = 0; c < 256; ++c)
                    freeClass[c] = table[c] != maps::BLOCKED ? 1 : 0;
                int k = 1;
                while (k < 256 && freeClass[static_cast<std::size_t>(k)])
                    ++k;
                bool shaped = !freeClass[0];
                for (int c = k; c < 256; ++c)
                    shaped = shaped && !freeClass[static_cast<std::size_t>(c)];
                freeEnd = shaped ? k : -1;
            }
            auto edges = latticeEdgesByRows(
                w, h,
                [&map, &freeClass, freeEnd, w](int y, std::uint8_t *row)
                {
                    const std::size_t base = map.index(0, y);
                    if (const std::uint8_t *cls = map.weightClasses())
                    {
                        if (freeEnd > 0)
                        {
                            // Locals and restrict: the row overlaps neither the map nor this
                            // closure (whose w a byte store could otherwise change), so the loop
                            // count is known and the loop vectorises.
                            const auto last = static_cast<std::uint8_t>(freeEnd - 1);
                            const int width = w;
                            const std::uint8_t *__restrict in = cls + base;
                            std::uint8_t *__restrict out = row;
                            for (int x = 0; x < width; ++x)
                                out[x] = static_cast<std::uint8_t>(in[x] - 1) < last ? 1 : 0;
                        }
                        else
                            for (int x = 0; x < w; ++x)
                                row[x] = freeClass[cls[base + x]];
                    }
                    else
                    {
                        const float *wt = map.floatWeights();
                        for (int x = 0; x < w; ++x)
                            row[x] = wt[base + x] != maps::BLOCKED ? 1 : 0;
                    }
                },
                free);
            auto view = std::make_shared<LatticeView>(w, h, std::move(edges), std::move(free), map_);
            const double wMin = map_->minWeight();
            // The kernels read the weights as the map keeps them: classes + table, or floats.
            auto setKernels = [&](auto weights)
            {
                using W = decltype(weights);
                if (model_ == CostModel::EXACT)
                {
                    // Step lengths [m]: E-W dx, N-S dy, diagonal hypot(dx, dy). On a square cell
                    // the diagonal is sqrt(2) x side, in the order of operations square maps
                    // always used.
                    const maps::CellSize &cell = map_->cell();
                    const bool square = cell.isSquare();
                    LineIntegralKernelT<W> k{};
                    k.neighbours = view->neighbours();
                    k.weight = weights;
                    fillByStepClass(k.halfStep, 0.5 * cell.dx, 0.5 * cell.dy,
                                    square ? 0.5 * std::sqrt(2.0) * cell.dx : 0.5 * std::hypot(cell.dx, cell.dy));
                    k.hx = wMin * cell.dx;
                    k.hy = wMin * cell.dy;
                    k.hDiag = square ? wMin * std::sqrt(2.0) * cell.dx : wMin * std::hypot(cell.dx, cell.dy);
                    view->setKernel(k);
                }
                else
                    view->setKernel(PaperStepKernelT<W>{view->neighbours(), weights, wMin, wMin, 1.4 * wMin});
            };
            if (map.weightClasses())
                setKernels(ClassWeights{map.weightClasses(), map.weightTable()});
            else
                setKernels(FloatWeights{map.floatWeights()});
            lattice_ = std::move(view);
        });
    return lattice_;
}
