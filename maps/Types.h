#ifndef TERRAPLAN_MAPS_TYPES_H
#define TERRAPLAN_MAPS_TYPES_H

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace terraplan
{
    namespace maps
    {
        /** \brief Linear cell index: y * width + x. */
        using CellIndex = std::uint32_t;

        /** \brief Integer cell coordinates: x = column, y = row. */
        struct Cell
        {
            int x{0};
            int y{0};
            bool operator==(const Cell &o) const { return x == o.x && y == o.y; }
            bool operator!=(const Cell &o) const { return !(*this == o); }
        };

        /** \brief The size of a cell [m]: dx along x (columns, east-west on a north-up map), dy
            along y (rows). Cells need not be square; every length in an objective, validator or
            heuristic is measured with these. A single number means a square cell. */
        struct CellSize
        {
            double dx{1.0};  ///< [m] along x (one column)
            double dy{1.0};  ///< [m] along y (one row)
            CellSize() = default;
            /** \brief A square cell of side \e side [m]. */
            CellSize(double side) : dx(side), dy(side) {}  // NOLINT: implicit on purpose
            CellSize(double x, double y) : dx(x), dy(y) {}
            /** \brief Whether dx == dy. */
            bool isSquare() const { return dx == dy; }
            /** \brief Whether both sides are finite and > 0. */
            bool isValid() const { return dx > 0.0 && dy > 0.0 && dx < HUGE_VAL && dy < HUGE_VAL; }
            /** \brief Length [m] of a displacement of (px, py) cells. */
            double length(double px, double py) const { return std::hypot(px * dx, py * dy); }
            /** \brief \e factor x the length [m] of a displacement of (px, py) cells. On a square
                cell it is factor x hypot(px, py) x dx, in that order, as square maps were always
                measured (so their costs keep every digit); else factor x hypot(px dx, py dy). */
            double scaledLength(double factor, double px, double py) const
            {
                return isSquare() ? factor * std::hypot(px, py) * dx : factor * std::hypot(px * dx, py * dy);
            }
            bool operator==(const CellSize &o) const { return dx == o.dx && dy == o.dy; }
            bool operator!=(const CellSize &o) const { return !(*this == o); }
        };

        /** \brief Weight of a blocked cell; every free weight is finite and > 0. */
        constexpr float BLOCKED = std::numeric_limits<float>::infinity();

        /** \brief A raster's georeference: GDAL geotransform and the CRS as WKT (may be empty). */
        struct GeoReference
        {
            /** \brief GDAL order: x0, dx/dcol, dx/drow, y0, dy/dcol, dy/drow [CRS units]. */
            std::array<double, 6> geoTransform{{0.0, 1.0, 0.0, 0.0, 0.0, 1.0}};
            /** \brief Coordinate reference system as WKT; empty when unknown. */
            std::string crsWkt;

            /** \brief Map coordinates of continuous pixel coordinates (x = column, y = row). */
            std::array<double, 2> toMap(double px, double py) const
            {
                const auto &g = geoTransform;
                return {{g[0] + px * g[1] + py * g[2], g[3] + px * g[4] + py * g[5]}};
            }
        };
    }  // namespace maps
}  // namespace terraplan

#endif
