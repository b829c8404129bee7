#ifndef TERRAPLAN_MAPS_ELEVATION_MAP_IO_H
#define TERRAPLAN_MAPS_ELEVATION_MAP_IO_H

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/RasterLimits.h>
#include <terraplan/maps/RoadMap.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace maps
    {
        /** \brief How to read a DEM. */
        struct DemOptions
        {
            double zScale{1.0};                ///< metres per raster unit (grey level for 8/16-bit images)
            double zOffset{0.0};               ///< metres added after scaling
            std::optional<double> noData;      ///< raster value meaning no data (default: the band's own)
            std::optional<CellSize> cellSize;  ///< [m]; default from the georeference
            RasterLimits limits;               ///< the largest DEM read (checked before any pixel is)
        };

        /** \brief Read a one-band DEM through GDAL (float GeoTIFF, 8/16-bit grey PNG/JPEG/TIFF;
            for RGB images the first band): z = zScale x value + zOffset [m]; nodata and NaN
            cells have no data. The cell size must come from a projected georeference or be
            given: a DEM without one is an error (grades would be meaningless). */
        ElevationMap loadElevationMap(const std::string &path, const DemOptions &options = {});

        /** \brief The DEM on the road map's grid. Both georeferenced: unchanged on the same grid
            (size, CRS, geotransform), else warped bilinearly with GDAL onto the road grid, \e note
            saying so and how many cells got no elevation (outside the DEM or on its nodata: they
            are blocked by roadsWithElevation); a MapError naming both extents (in the road map's
            CRS) when they do not overlap. Either not georeferenced: unchanged when the sizes match,
            else a MapError naming both files and sizes. */
        ElevationMap alignToRoads(const ElevationMap &dem, const RoadMap &roads, std::string *note = nullptr);

        /** \brief Grade (rise/run) per cell from GDAL's DEMProcessing "slope" (Horn); NaN where
            there is no data. */
        std::vector<float> slopeMap(const ElevationMap &dem);

        /** \brief Hillshade per cell (0-255) from GDAL's DEMProcessing "hillshade" (azimuth 315,
            altitude 45); 0 where there is no data. */
        std::vector<std::uint8_t> hillshadeMap(const ElevationMap &dem);
    }  // namespace maps
}  // namespace terraplan

#endif
