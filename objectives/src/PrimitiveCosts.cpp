#include <terraplan/objectives/PrimitiveCosts.h>

#include "PieceCells.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tss = terraplan::state_spaces;

namespace
{
    constexpr double INF = std::numeric_limits<double>::infinity();

    /** The bounding box (min dx, max dx, min dy, max dy) of some offsets; zeros when none. */
    template <class Offsets, class Get>
    void boxOf(const Offsets &offsets, Get get, int box[4])
    {
        box[0] = box[1] = box[2] = box[3] = 0;
        bool first = true;
        for (const auto &o : offsets)
        {
            const tss::CellOffset c = get(o);
            if (first)
            {
                box[0] = box[1] = c.dx;
                box[2] = box[3] = c.dy;
                first = false;
            }
            box[0] = std::min(box[0], c.dx);
            box[1] = std::max(box[1], c.dx);
            box[2] = std::min(box[2], c.dy);
            box[3] = std::max(box[3], c.dy);
        }
    }
}  // namespace

std::vector<terraplan::objectives::CellLength> terraplan::objectives::referenceCells(const tss::MetricFrame &frame,
                                                                                     const tss::VehicleCurve &curve)
{
    std::vector<CellLength> out;
    std::vector<std::pair<tss::CellOffset, double>> parts;  // one piece's cells and amounts
    for (const auto &piece : curve)
    {
        if (!(piece.length > 0.0))
            continue;
        parts.clear();
        detail::PieceScale scale;
        detail::forEachPieceCell(frame, piece, scale,
                                 [&](int cx, int cy, double amount)
                                 {
                                     parts.push_back({{cx, cy}, amount});
                                     return true;
                                 });
        for (const auto &[cell, amount] : parts)
        {
            const double metres = scale.metres(frame.cell, amount);
            if (!out.empty() && out.back().cell == cell && out.back().reverse == piece.reverse)
                out.back().metres += metres;
            else
                out.push_back({cell, metres, piece.reverse});
        }
    }
    return out;
}

terraplan::objectives::PrimitiveCostTable::PrimitiveCostTable(maps::RoadMapPtr roads,
                                                              const tss::MotionPrimitives &primitives,
                                                              double reverseFactor)
    : roads_(std::move(roads)), primitives_(primitives), reverseFactor_(reverseFactor)
{
    if (!roads_)
        throw ompl::Exception("PrimitiveCostTable", "no road map");
    if (!(reverseFactor_ >= 1.0 && std::isfinite(reverseFactor_)))
        throw ompl::Exception("PrimitiveCostTable", "the reverse factor must be finite and >= 1");
    const maps::CellSize pc = primitives_.cell();
    if (std::abs(pc.dx - roads_->cell().dx) > 1e-9 * pc.dx || std::abs(pc.dy - roads_->cell().dy) > 1e-9 * pc.dy)
        throw ompl::Exception("PrimitiveCostTable", "the primitives were made for another cell size than the map's");
    width_ = static_cast<unsigned>(roads_->width());
    height_ = static_cast<unsigned>(roads_->height());
    cell_ = roads_->cell();
    minWeight_ = roads_->freeCount() > 0 ? double(roads_->minWeight()) : INF;
    const tss::MetricFrame frame{cell_};
    const auto w = static_cast<std::int64_t>(width_);
    for (unsigned h = 0; h < primitives_.headings(); ++h)
    {
        first_.push_back(entries_.size());
        for (const auto &p : primitives_.from(h))
        {
            Entry e;
            e.cells = referenceCells(frame, p.curve);
            for (const auto &c : e.cells)
            {
                e.refDelta.push_back(c.cell.dy * w + c.cell.dx);
                e.factor.push_back(c.metres * (c.reverse ? reverseFactor_ : 1.0));
            }
            for (const auto &c : p.swept)
                e.sweptDelta.push_back(c.dy * w + c.dx);
            e.refDelta.shrink_to_fit();
            e.factor.shrink_to_fit();
            e.sweptDelta.shrink_to_fit();
            boxOf(
                e.cells, [](const CellLength &c) { return c.cell; }, e.refBox);
            boxOf(
                p.swept, [](const tss::CellOffset &c) { return c; }, e.sweptBox);
            entries_.push_back(std::move(e));
        }
    }
    first_.push_back(entries_.size());
}

bool terraplan::objectives::PrimitiveCostTable::inside(int x, int y, const int box[4]) const
{
    return x + box[0] >= 0 && y + box[2] >= 0 && x + box[1] < int(width_) && y + box[3] < int(height_);
}

double terraplan::objectives::PrimitiveCostTable::cost(maps::CellIndex start, unsigned heading, unsigned k) const
{
    const Entry &e = entry(heading, k);
    const int x = static_cast<int>(start % width_), y = static_cast<int>(start / width_);
    double total = 0.0;
    const std::size_t n = e.cells.size();
    if (inside(x, y, e.refBox))
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            const float wgt = roads_->weightAt(static_cast<maps::CellIndex>(start + e.refDelta[i]));
            if (wgt == maps::BLOCKED)
                return INF;
            total += e.factor[i] * wgt;
        }
        return total;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const int cx = x + e.cells[i].cell.dx, cy = y + e.cells[i].cell.dy;
        if (!roads_->contains(cx, cy))
            return INF;
        const float wgt = roads_->weight(cx, cy);
        if (wgt == maps::BLOCKED)
            return INF;
        total += e.factor[i] * wgt;
    }
    return total;
}

bool terraplan::objectives::PrimitiveCostTable::sweptFree(maps::CellIndex start, unsigned heading, unsigned k) const
{
    const Entry &e = entry(heading, k);
    const int x = static_cast<int>(start % width_), y = static_cast<int>(start / width_);
    if (!inside(x, y, e.sweptBox))
        return false;  // some swept cell is off the map: the map's outside is blocked
    for (const auto d : e.sweptDelta)
        if (roads_->weightAt(static_cast<maps::CellIndex>(start + d)) == maps::BLOCKED)
            return false;
    return true;
}

const std::vector<terraplan::objectives::CellLength> &terraplan::objectives::PrimitiveCostTable::cells(unsigned heading,
                                                                                                       unsigned k) const
{
    return entry(heading, k).cells;
}

std::size_t terraplan::objectives::PrimitiveCostTable::bytes() const
{
    std::size_t b = sizeof(*this) + first_.capacity() * sizeof(std::size_t) + entries_.capacity() * sizeof(Entry);
    for (const auto &e : entries_)
        b += e.cells.capacity() * sizeof(CellLength) + e.refDelta.capacity() * sizeof(std::int64_t) +
             e.factor.capacity() * sizeof(double) + e.sweptDelta.capacity() * sizeof(std::int64_t);
    return b;
}
