#ifndef TERRAPLAN_MAPS_CELL_GEOMETRY_H
#define TERRAPLAN_MAPS_CELL_GEOMETRY_H

#include <terraplan/maps/Types.h>

#include <string>

namespace terraplan
{
    namespace maps
    {
        /** \brief The relative error of a geographic raster's cell size (taken at its centre) at
            its top or bottom row above which terraplan warns and offers `--warp utm` [1]. */
        constexpr double CELL_SIZE_TOLERANCE = 0.005;

        /** \brief The meridional radius of curvature M(phi) of an ellipsoid [m]: semi-major axis
            \e a [m], flattening \e f [1] (0 for a sphere), geodetic latitude \e phi [rad]. One
            unit of latitude is M dphi metres north-south. */
        double meridionalRadius(double a, double f, double phi);

        /** \brief The prime-vertical radius of curvature N(phi) of an ellipsoid [m] (arguments as
            meridionalRadius). One unit of longitude is N cos(phi) dlambda metres east-west. */
        double primeVerticalRadius(double a, double f, double phi);

        /** \brief The size of a cell of \e dLon x \e dLat [rad] at latitude \e phi [rad] on the
            ellipsoid (a [m], f [1]): (dLon N cos(phi), dLat M) [m]. */
        CellSize geographicCellSize(double a, double f, double phi, double dLon, double dLat);

        /** \brief The metric geometry of a georeferenced grid of \e width x \e height cells. */
        struct CellGeometry
        {
            CellSize cell;               ///< [m]: at the raster's centre for a geographic CRS
            bool geographic{false};      ///< whether the CRS is geographic (cells in angles)
            double latitudeTop{0.0};     ///< geographic: latitude of the top row's centres [deg]
            double latitudeBottom{0.0};  ///< geographic: latitude of the bottom row's centres [deg]
            /** \brief geographic: the largest relative error of \e cell at the top or bottom row
                (max |N cos(phi) / N cos(phi_c) - 1|, |M(phi) / M(phi_c) - 1|) [1]; 0 if projected. */
            double worstError{0.0};
            std::string crsName;  ///< the CRS's name ("" when the georeference has none)
        };

        /** \brief The cell size [m] of a grid georeferenced by \e geo: projected CRS (or none):
            |geotransform pixel sizes| x the CRS's linear unit [m]; geographic CRS: from the
            ellipsoid at the raster's centre (see geographicCellSize). Throws MapError naming
            \e source for a rotated geotransform, a CRS GDAL cannot read, zero pixel sizes or
            latitudes beyond the poles. */
        CellGeometry cellGeometry(const GeoReference &geo, int width, int height, const std::string &source);

        /** \brief One line for people when \e g's cell size errs by more than CELL_SIZE_TOLERANCE
            somewhere (naming \e source, the latitudes and the error, and offering --warp utm);
            "" otherwise. */
        std::string cellSizeWarning(const CellGeometry &g, const std::string &source);
    }  // namespace maps
}  // namespace terraplan

#endif
