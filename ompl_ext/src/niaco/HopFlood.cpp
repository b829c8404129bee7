#include <terraplan/ompl_ext/src/niaco/HopFlood.h>

#include <terraplan/ompl_ext/src/LatticeGeometry.h>

bool terraplan::ompl_ext::detail::niaco::floodHops(const std::uint8_t *masks, int width, int height, Workspace &ws,
                                                   const ompl::base::PlannerTerminationCondition &ptc)
{
    const std::size_t n = static_cast<std::size_t>(width) * height;
    ws.hop.assign(n, NO_HOP);
    ws.queue.clear();
    ws.queue.reserve(n);
    for (const CellIndex g : ws.goals)
        if (ws.hop[g] == NO_HOP)
        {
            ws.hop[g] = 0;
            ws.queue.push_back(g);
        }
    for (std::size_t head = 0; head < ws.queue.size(); ++head)
    {
        const CellIndex c = ws.queue[head];
        if (head % 65536 == 0 && ptc())
            return false;
        ws.flags[c] |= REACHABLE;
        const int cx = cellX(c, width), cy = cellY(c, width);
        const std::uint32_t next = ws.hop[c] + 1;
        for (int d = 0; d < 8; ++d)
        {
            const int px = cx - objectives::LATTICE_DX[d], py = cy - objectives::LATTICE_DY[d];
            if (px < 0 || py < 0 || px >= width || py >= height)
                continue;
            const CellIndex p = static_cast<CellIndex>(py) * width + static_cast<CellIndex>(px);
            if ((masks[p] & (1u << d)) && ws.hop[p] == NO_HOP)
            {
                ws.hop[p] = next;
                ws.queue.push_back(p);
            }
        }
    }
    return true;
}
