#ifndef TERRAPLAN_MAPS_TERRAIN_PIECES_H
#define TERRAPLAN_MAPS_TERRAIN_PIECES_H

#include <terraplan/maps/ElevationMap.h>

#include <algorithm>
#include <cmath>

namespace terraplan
{
    namespace maps
    {
        /** \brief Cuts the straight motion (x0, y0) -> (x1, y1) (continuous pixel coordinates)
            into n = max(1, ceil(max(|dx|, |dy|))) equal pieces, each spanning at most one cell
            along either axis (so every lattice edge, orthogonal or diagonal, is exactly one
            piece), and calls visit(xa, ya, xb, yb, grade) for each, in order. z is the DEM's
            bilinear elevation at the piece ends (exact at cell centres); grade = dz / horizontal
            length [rise/run, both m], the length measured on the DEM's cells (dx, dy); NaN when
            an end has no data, 0 for a zero-length motion. The visitor returns false to stop;
            the function returns false if it was stopped. */
        template <class Visitor>
        bool forEachTerrainPiece(const ElevationMap &dem, double x0, double y0, double x1, double y1, Visitor &&visit)
        {
            const double dx = x1 - x0;
            const double dy = y1 - y0;
            const double span = std::max(std::abs(dx), std::abs(dy));
            if (!std::isfinite(span))
                return false;
            const int n = std::max(1, static_cast<int>(std::ceil(span)));
            // Horizontal length of a piece [m]: hypot(dx (x1 - x0), dy (y1 - y0)) / n (on a square
            // cell hypot(x1 - x0, y1 - y0) / n x side, the order square maps always used).
            const CellSize &cell = dem.cell();
            const double runPerPiece =
                cell.isSquare() ? std::hypot(dx, dy) / n * cell.dx : std::hypot(dx * cell.dx, dy * cell.dy) / n;
            double xa = x0, ya = y0;
            double za = dem.at(x0, y0);
            for (int i = 1; i <= n; ++i)
            {
                const double xb = i == n ? x1 : x0 + dx * i / n;
                const double yb = i == n ? y1 : y0 + dy * i / n;
                const double zb = dem.at(xb, yb);
                const double grade =
                    runPerPiece > 0.0 ? (zb - za) / runPerPiece : (std::isnan(zb - za) ? zb - za : 0.0);
                if (!visit(xa, ya, xb, yb, grade))
                    return false;
                xa = xb;
                ya = yb;
                za = zb;
            }
            return true;
        }
    }  // namespace maps
}  // namespace terraplan

#endif
