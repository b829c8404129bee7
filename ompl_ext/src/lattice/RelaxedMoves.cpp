#include <terraplan/ompl_ext/src/lattice/RelaxedMoves.h>

#include <algorithm>
#include <tuple>

std::vector<terraplan::ompl_ext::detail::lattice::RelaxedMove> terraplan::ompl_ext::detail::lattice::relaxedMoves(
    const state_spaces::MotionPrimitives &primitives, const objectives::PrimitiveCostTable &table, double reverseFactor)
{
    std::vector<RelaxedMove> moves;
    for (unsigned h = 0; h < primitives.headings(); ++h)
    {
        const auto &from = primitives.from(h);
        for (unsigned k = 0; k < from.size(); ++k)
        {
            RelaxedMove m;
            m.dx = from[k].end.dx;
            m.dy = from[k].end.dy;
            for (const auto &cl : table.cells(h, k))
            {
                m.weightedMetres += cl.metres * (cl.reverse ? reverseFactor : 1.0);
                m.cells.push_back({cl.cell.dx, cl.cell.dy});
            }
            std::sort(m.cells.begin(), m.cells.end());
            m.cells.erase(std::unique(m.cells.begin(), m.cells.end()), m.cells.end());
            moves.push_back(std::move(m));
        }
    }
    // Symmetric headings give the same move many times: keep one of each.
    const auto key = [](const RelaxedMove &m) { return std::tie(m.dx, m.dy, m.weightedMetres, m.cells); };
    std::sort(moves.begin(), moves.end(), [&](const RelaxedMove &a, const RelaxedMove &b) { return key(a) < key(b); });
    moves.erase(std::unique(moves.begin(), moves.end(),
                            [&](const RelaxedMove &a, const RelaxedMove &b) { return key(a) == key(b); }),
                moves.end());
    return moves;
}
