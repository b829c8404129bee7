#ifndef TERRAPLAN_MAPS_SRC_GDAL_RASTER_H
#define TERRAPLAN_MAPS_SRC_GDAL_RASTER_H

#include <terraplan/maps/Types.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class GDALDataset;

namespace terraplan
{
    namespace maps
    {
        namespace detail
        {
            /** \brief A raster file opened read-only through GDAL; every failure is a MapError
                naming the file. Private to maps/: nothing outside sees GDAL. */
            class GdalRaster
            {
            public:
                /** \brief Open \e path; throws MapError if it is missing or not a raster. */
                /** \brief The largest block (all interleaved bands) a raster may have [bytes]. */
                static constexpr double MAX_BLOCK_BYTES = 2.5e8;
                explicit GdalRaster(const std::string &path);
                ~GdalRaster();
                GdalRaster(const GdalRaster &) = delete;
                GdalRaster &operator=(const GdalRaster &) = delete;

                const std::string &path() const { return path_; }
                int width() const { return width_; }
                int height() const { return height_; }
                int bandCount() const { return bands_; }
                /** \brief Whether band \e b (1-based) holds 8-bit values. */
                bool isByte(int b) const;
                /** \brief Whether band \e b (1-based) is a palette index. */
                bool hasPalette(int b) const;
                /** \brief Whether band \e b is an alpha band. */
                bool isAlpha(int b) const;
                /** \brief The band's nodata value, if it has one. */
                std::optional<double> noData(int b) const;

                /** \brief Strip-wise reading: \e fn(y0, rows, values) for consecutive strips of
                    whole rows (a few MB each, whole blocks), values row by row. GDAL's block
                    cache is emptied after each strip, so no whole-raster buffer is ever held;
                    rasters above PROGRESS_MIN_CELLS report progress (LoadProgress.h). */
                using DoubleStrip = std::function<void(int y0, int rows, const double *values)>;
                /** \brief Band \e b strip by strip as doubles (see DoubleStrip). */
                void readBandStrips(int b, const DoubleStrip &fn) const;
                /** \brief Bands \e bands strip by strip as doubles, one plane per band. */
                void readBandsStrips(
                    const std::vector<int> &bands,
                    const std::function<void(int y0, int rows, const std::vector<const double *> &planes)> &fn) const;
                /** \brief Band \e b strip by strip as bytes (GDAL clamps wider types). */
                void readByteStrips(int b,
                                    const std::function<void(int y0, int rows, const std::uint8_t *v)> &fn) const;
                /** \brief The image strip by strip as 8-bit r, g, b planes (palette expanded, grey copied to
                    all three, alpha ignored); throws if the bands are not 8-bit. */
                void readRgbStrips(const std::function<void(int y0, int rows, const std::uint8_t *r,
                                                            const std::uint8_t *g, const std::uint8_t *b)> &fn) const;

                /** \brief Georeference, if the file has a geotransform. */
                std::optional<GeoReference> geoReference() const;
                /** \brief Cell size [m]: \e given if set, else from the georeference (see
                    maps::cellGeometry: projected or geographic CRS, north-up), else 1 m. Throws if
                    the georeference gives none (rotated). */
                CellSize cellSize(std::optional<CellSize> given) const;

            private:
                std::string path_;
                GDALDataset *ds_{nullptr};
                int width_{0};
                int height_{0};
                int bands_{0};
            };
        }  // namespace detail
    }      // namespace maps
}  // namespace terraplan

#endif
