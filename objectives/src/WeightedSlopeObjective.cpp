#include <terraplan/objectives/WeightedSlopeObjective.h>

#include <terraplan/maps/TerrainPieces.h>
#include <terraplan/objectives/RoadCost.h>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace
{
    const double *xy(const ompl::base::State *s)
    {
        return s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    }
}  // namespace

double terraplan::objectives::weightedSlopeSegmentCost(const maps::RoadMap &roads, const maps::ElevationMap &dem,
                                                       const SlopeParams &params, double x0, double y0, double x1,
                                                       double y1)
{
    double sum = 0.0;
    const bool whole = maps::forEachTerrainPiece(dem, x0, y0, x1, y1,
                                                 [&](double xa, double ya, double xb, double yb, double g)
                                                 {
                                                     if (!(std::abs(g) <= params.maxGrade))
                                                         return false;  // too steep, or no data
                                                     sum += exactSegmentCost(roads, xa, ya, xb, yb) *
                                                            slopeFactor(g, params.kUp, params.kDown);
                                                     return true;
                                                 });
    return whole ? sum : std::numeric_limits<double>::infinity();
}

terraplan::objectives::WeightedSlopeObjective::WeightedSlopeObjective(const ompl::base::SpaceInformationPtr &si,
                                                                      maps::RoadMapPtr roads, maps::ElevationMapPtr dem,
                                                                      SlopeParams params)
    : ompl::base::OptimizationObjective(si), roads_(std::move(roads)), dem_(std::move(dem)), params_(params)
{
    params_.check();
    if (!roads_ || !dem_ || roads_->width() != dem_->width() || roads_->height() != dem_->height())
        throw std::invalid_argument("WeightedSlopeObjective: road map and DEM must exist and have the same size");
    // Pieces measure grades on the DEM's cells and the line integral on the road map's: one size
    // for both, or lattice and continuous costs would disagree (maps::roadsWithElevation gives it).
    if (roads_->cell() != dem_->cell())
        throw std::invalid_argument("WeightedSlopeObjective: road map and DEM must have the same cell size");
    description_ = "Weighted slope (road line integral x slope factor)";
    setCostToGoHeuristic(
        [this](const ompl::base::State *s, const ompl::base::Goal *goal)
        {
            const auto *region = dynamic_cast<const ompl::base::GoalRegion *>(goal);
            if (!region)
                return identityCost();
            // distanceGoal is in the space's units: the lifted distance / min(dx, dy) on a
            // TerrainStateSpace, pixels on a plain raster space; either way a path that far is at
            // least distanceGoal x min(dx, dy) metres long over the terrain, and every piece costs at
            // least w_min x its length over the terrain (the slope factor is >= sqrt(1 + g^2)).
            const maps::CellSize &cell = roads_->cell();
            return ompl::base::Cost(roads_->minWeight() * std::max(0.0, region->distanceGoal(s)) *
                                    std::min(cell.dx, cell.dy));
        });
}

ompl::base::Cost terraplan::objectives::WeightedSlopeObjective::stateCost(const ompl::base::State *) const
{
    return identityCost();
}

ompl::base::Cost terraplan::objectives::WeightedSlopeObjective::motionCost(const ompl::base::State *s1,
                                                                           const ompl::base::State *s2) const
{
    const double *a = xy(s1);
    const double *b = xy(s2);
    return ompl::base::Cost(weightedSlopeSegmentCost(*roads_, *dem_, params_, a[0], a[1], b[0], b[1]));
}

ompl::base::Cost terraplan::objectives::WeightedSlopeObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                                                    const ompl::base::State *s2) const
{
    // Planar distance: TerrainStateSpace's distance includes dz, which the road integral does not.
    const double *a = xy(s1);
    const double *b = xy(s2);
    return ompl::base::Cost(roads_->cell().scaledLength(roads_->minWeight(), b[0] - a[0], b[1] - a[1]));
}

terraplan::objectives::LatticeViewPtr terraplan::objectives::WeightedSlopeObjective::latticeView() const
{
    std::call_once(
        latticeOnce_,
        [this]
        {
            const int w = roads_->width();
            const int h = roads_->height();
            // Runs [m]: E-W dx, N-S dy, diagonal hypot(dx, dy) (sqrt(2) x side on a
            // square cell, in the order of operations square maps always used).
            const maps::CellSize &cell = roads_->cell();
            const double diagonal = cell.isSquare() ? std::sqrt(2.0) * cell.dx : std::hypot(cell.dx, cell.dy);
            double run[8];
            fillByStepClass(run, cell.dx, cell.dy, diagonal);
            const auto &z = dem_->values();
            const maps::RoadMap &roads = *roads_;
            CellBits free;
            auto edges = latticeEdgesByRows(
                w, h,
                [&roads, &z, w](int y, std::uint8_t *row)
                {
                    const CellIndex base = roads.index(0, y);
                    for (int x = 0; x < w; ++x)
                    {
                        const CellIndex i = base + static_cast<CellIndex>(x);
                        row[x] = roads.isFreeAt(i) && !std::isnan(z[i]) ? 1 : 0;
                    }
                },
                free);
            // Drop edges steeper than max_grade: the motion validator rejects them too. Each
            // cell's mask depends on nothing but its own, so the rows are split over threads as
            // the masks were built.
            const std::vector<int> splits =
                detail::latticeRowSplits(w, h, latticeEdgeThreads(static_cast<std::size_t>(w) * h));
            detail::runParts(static_cast<int>(splits.size()) - 1,
                             [&](int k)
                             {
                                 for (int y = splits[k]; y < splits[k + 1]; ++y)
                                     for (int x = 0; x < w; ++x)
                                     {
                                         const std::size_t c = static_cast<std::size_t>(y) * w + x;
                                         for (int d = 0; d < 8; ++d)
                                         {
                                             if (!(edges[c] & (1u << d)))
                                                 continue;
                                             const std::size_t n =
                                                 static_cast<std::size_t>(y + LATTICE_DY[d]) * w + (x + LATTICE_DX[d]);
                                             const double g = (double(z[n]) - double(z[c])) / run[d];
                                             if (!(std::abs(g) <= params_.maxGrade))
                                                 edges[c] &= static_cast<std::uint8_t>(~(1u << d));
                                         }
                                     }
                             });
            auto view = std::make_shared<LatticeView>(
                w, h, std::move(edges), std::move(free),
                std::make_shared<std::pair<maps::RoadMapPtr, maps::ElevationMapPtr>>(roads_, dem_));
            const double wMin = roads_->minWeight();
            // The kernel reads the weights as the map keeps them: classes + table, or floats.
            auto setKernel = [&](auto weights)
            {
                WeightedSlopeKernelT<decltype(weights)> k{};
                k.neighbours = view->neighbours();
                k.weight = weights;
                k.z = z.data();
                k.kUp = params_.kUp;
                k.kDown = params_.kDown;
                for (int d = 0; d < 8; ++d)
                {
                    k.halfStep[d] = 0.5 * run[d];
                    k.inverseRun[d] = 1.0 / run[d];
                }
                k.hx = wMin * cell.dx;
                k.hy = wMin * cell.dy;
                k.hDiag = wMin * diagonal;
                view->setKernel(k);
            };
            if (roads.weightClasses())
                setKernel(ClassWeights{roads.weightClasses(), roads.weightTable()});
            else
                setKernel(FloatWeights{roads.floatWeights()});
            lattice_ = std::move(view);
        });
    return lattice_;
}
