#ifndef TERRAPLAN_TESTS_IMAGERY_SYNTHETIC_SURFACES_H
#define TERRAPLAN_TESTS_IMAGERY_SYNTHETIC_SURFACES_H

// Synthetic georeferenced scenes of known road surfaces, written with GDAL, for the imagery
// tests and the `terraplan weights` CLI tests.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace terraplan
{
    namespace test
    {
        /** \brief The surfaces of a scene's road pixels. */
        enum Surface : int
        {
            OFF_ROAD = -1,
            PAVED = 0,     ///< smooth grey
            GRAVEL = 1,    ///< speckled brown
            VEGETATED = 2  ///< green (and bright in near-infrared)
        };

        /** \brief Where a scene is and how it is cut into cells. */
        struct SceneGrid
        {
            int width{150};                                                                  ///< [cells]
            int height{96};                                                                  ///< [cells]
            std::array<double, 6> geoTransform{{500000.0, 2.0, 0.0, 5000000.0, 0.0, -3.0}};  ///< GDAL order
            int epsg{32633};  ///< 0: no georeference at all
        };

        /** \brief UTM 33N, 2 m x 3 m cells. */
        SceneGrid utmGrid();
        /** \brief EPSG:4326, 2e-5 deg x 1e-5 deg cells (rectangular in degrees and in metres). */
        SceneGrid geographicGrid();

        /** \brief The files of a scene and the truth. */
        struct SurfaceScene
        {
            std::string mask;   ///< Byte GeoTIFF, 255 on the road
            std::string image;  ///< Byte GeoTIFF, R, G, B (and NIR as band 4)
            SceneGrid grid;
            std::vector<int> truth;  ///< per cell: a Surface
        };

        /** \brief Three horizontal roads 9 cells wide across the scene, paved (rows 8-16), gravel
            (rows 40-48), vegetated (rows 72-80), over a random green-brown ground; the image has
            a near-infrared band 4 when \e nir. Files \e name_mask.tif and \e name_image.tif in the
            test folder; fixed seed. */
        SurfaceScene writeSurfaceScene(const std::string &name, const SceneGrid &grid, bool nir);

        /** \brief A rules file for the scene: exg (or ndvi with \e nir) and texture ranges ->
            paved 1, gravel 5, vegetated 20. Returns its text. */
        std::string sceneRules(bool nir);
    }  // namespace test
}  // namespace terraplan

#endif
