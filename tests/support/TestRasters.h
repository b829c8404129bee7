#ifndef TERRAPLAN_TESTS_SUPPORT_TEST_RASTERS_H
#define TERRAPLAN_TESTS_SUPPORT_TEST_RASTERS_H

// Small rasters written with GDAL for tests, in a fresh temporary folder per test binary.

#include <terraplan/maps/RoadMap.h>

#include <array>
#include <functional>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace terraplan
{
    namespace test
    {
        /** \brief A temporary folder removed at exit. */
        const std::string &tempDir();

        /** \brief Write an 8-bit image (bands interleaved per pixel: 1 = grey, 3 = RGB, 4 = RGBA)
            with GDAL's driver for the extension (.png, .tif, .jpg). Returns the path. */
        std::string writeImage(const std::string &name, int width, int height, int bands,
                               const std::vector<std::uint8_t> &pixels);

        /** \brief The bench tests' map, written once per process: 30 x 20, paper colours, white
            (100) ground, green (1) road on row 4 and column 25, black wall on column 12 below row
            8. Returns its path. */
        const std::string &benchRoadsImage();

        /** \brief Write a one-band Float32 GeoTIFF, optionally with nodata and a geotransform
            (and EPSG code; 0 = none). */
        std::string writeFloatTiff(const std::string &name, int width, int height, const std::vector<float> &values,
                                   std::optional<double> noData = std::nullopt,
                                   std::optional<std::array<double, 6>> geoTransform = std::nullopt, int epsg = 0);

        /** \brief Write a tiled GeoTIFF (\e block x \e block tiles, pixel-interleaved) of \e bands
            bands of GDAL type \e type ("Byte", "UInt16", "Float32"), \e values band after band,
            row by row; optionally with a nodata value. */
        std::string writeTiledTiff(const std::string &name, int width, int height, int bands, const std::string &type,
                                   const std::vector<double> &values, int block,
                                   std::optional<double> noData = std::nullopt);

        /** \brief Write a text file. */
        std::string writeTextFile(const std::string &name, const std::string &text);

        /** \brief A map from ASCII art: '#' blocked, '.' weight 1, digits 1-9 that weight, one
            string per row. */
        maps::RoadMapPtr mapFromArt(const std::vector<std::string> &rows, maps::CellSize cellSize = 1.0);

        /** \brief 40 x 12 art for mapFromArt: two walls with gaps and a dear patch (weight 5). */
        const std::vector<std::string> &twoWallsArt();

        /** \brief A random map: each cell blocked with probability \e pBlocked, else a weight
            drawn from {1, 2, 5, 10, 100} (or continuous in [0.5, 20] if \e continuous); cells of
            \e cell [m]. */
        maps::RoadMapPtr randomMap(std::mt19937 &rng, int width, int height, double pBlocked, bool continuous,
                                   maps::CellSize cell = 1.0);

        /** \brief The message of the maps::MapError \e f throws, or "(no error)". */
        std::string mapErrorOf(const std::function<void()> &f);

        /** \brief Directory of the paper's data (TERRAPLAN_PAPER_DIR, else ../shared/paper next
            to the source tree); empty when absent. */
        std::string paperDir();
    }  // namespace test
}  // namespace terraplan

#endif
