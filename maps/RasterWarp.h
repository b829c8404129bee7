#ifndef TERRAPLAN_MAPS_RASTER_WARP_H
#define TERRAPLAN_MAPS_RASTER_WARP_H

#include <terraplan/maps/Types.h>

#include <array>
#include <optional>
#include <string>

namespace terraplan
{
    namespace maps
    {
        /** \brief A raster's grid without its pixels: size and georeference. */
        struct RasterFrame
        {
            int width{0};                     ///< [cells]
            int height{0};                    ///< [cells]
            std::optional<GeoReference> geo;  ///< none when the file has no geotransform
        };

        /** \brief The frame of the raster file \e path (its pixels are not read); MapError if
            GDAL cannot open it. */
        RasterFrame readRasterFrame(const std::string &path);

        /** \brief An axis-aligned extent in some CRS [CRS units]. */
        struct Extent
        {
            double xMin{0.0};
            double yMin{0.0};
            double xMax{0.0};
            double yMax{0.0};
            /** \brief Whether the two extents share an area (touching edges do not). */
            bool overlaps(const Extent &o) const
            {
                return xMin < o.xMax && o.xMin < xMax && yMin < o.yMax && o.yMin < yMax;
            }
        };

        /** \brief The extent of a georeferenced grid of \e width x \e height cells, in its own CRS. */
        Extent gridExtent(const GeoReference &geo, int width, int height);

        /** \brief That extent transformed into the CRS \e toWkt (GDAL's TransformBounds, edges
            densified); unchanged when either CRS is empty or they are the same. Throws MapError
            naming \e source if the transformation fails. */
        Extent gridExtentIn(const GeoReference &geo, int width, int height, const std::string &toWkt,
                            const std::string &source);

        /** \brief "[xmin, xmax] x [ymin, ymax] (crs)" for messages. */
        std::string extentText(const Extent &e, const std::string &crsWkt);

        /** \brief A short name of a CRS: "EPSG:32734" when GDAL identifies one, else its name,
            else "no CRS". */
        std::string crsText(const std::string &crsWkt);

        /** \brief The WKT of the CRS EPSG:\e epsg; MapError if GDAL does not know it. */
        std::string epsgWkt(int epsg);

        /** \brief Whether two CRSs are the same (GDAL's IsSame); an empty CRS matches any. */
        bool sameCrs(const std::string &aWkt, const std::string &bWkt);

        /** \brief Whether two grids coincide: same size, same CRS and geotransforms equal to
            1e-6 of a cell. */
        bool sameGrid(const RasterFrame &a, const RasterFrame &b);

        /** \brief The EPSG code of the WGS 84 UTM zone of the centre of a georeferenced grid
            (326zz north, 327zz south; the regular 6-degree zones). Throws MapError naming
            \e source if the grid has no CRS. */
        int utmEpsgOfCentre(const GeoReference &geo, int width, int height, const std::string &source);

        /** \brief How warped pixels are computed. */
        enum class Resampling
        {
            NEAREST,  ///< road maps, masks, colour maps, weights: every value is one of the source's
            BILINEAR  ///< DEMs
        };

        /** \brief Where a raster is warped to: a CRS (GDAL chooses the grid, square cells), or,
            when \e grid is set, exactly that grid (its CRS, extent and size). */
        struct WarpTarget
        {
            int epsg{0};                      ///< the CRS when \e grid is not set
            std::optional<RasterFrame> grid;  ///< a north-up georeferenced grid to warp onto
        };

        /** \brief What to fill cells outside the source (or on its nodata) with. */
        enum class WarpFill
        {
            ZERO,      ///< masks, colour maps: 0 (not road; black)
            NODATA,    ///< weight rasters: the source's nodata (0 if it has none: never a weight)
            FLOAT_NAN  ///< DEMs: written as Float32 with NaN as nodata
        };

        /** \brief Write to \e outPath (a GDAL VRT, e.g. under /vsimem/) the raster \e path warped
            to \e target; reading it warps on the fly, so it costs no copy of the raster. \e noData
            (if set) is the source value meaning no data. Throws MapError naming \e path if GDAL
            cannot. */
        void warpRaster(const std::string &path, const WarpTarget &target, Resampling resampling, WarpFill fill,
                        const std::string &outPath, std::optional<double> noData = std::nullopt);

        /** \brief Remove a file warpRaster wrote (VSIUnlink); quiet if it is gone. */
        void removeWarped(const std::string &outPath);
    }  // namespace maps
}  // namespace terraplan

#endif
