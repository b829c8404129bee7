#ifndef TERRAPLAN_IMAGERY_IMAGE_BANDS_H
#define TERRAPLAN_IMAGERY_IMAGE_BANDS_H

#include <terraplan/maps/RasterLimits.h>
#include <terraplan/maps/RasterWarp.h>

#include <string>
#include <vector>

namespace terraplan
{
    namespace imagery
    {
        /** \brief Which bands of the image are red, green, blue and near-infrared (1-based band
            numbers; 0 = the default: red, green, blue are the first three bands that are not alpha,
            and there is no near-infrared band). */
        struct BandChoice
        {
            int red{0};    ///< band number, 0 = default
            int green{0};  ///< band number, 0 = default
            int blue{0};   ///< band number, 0 = default
            int nir{0};    ///< band number, 0 = none (then the vegetation index is a visible-band one)
        };

        /** \brief The bands of an image read for surface features, as reflectance-like values:
            8-bit bands / 255, 16-bit / 65535 (signed 16-bit / 32767), 32-bit integers / their
            maximum, floating-point bands as they are (taken as reflectance in [0, 1]). A band's
            nodata value and non-finite values are NaN. */
        struct ImageBands
        {
            int width{0};              ///< [cells]
            int height{0};             ///< [cells]
            std::vector<float> red;    ///< row by row [1]
            std::vector<float> green;  ///< row by row [1]
            std::vector<float> blue;   ///< row by row [1]
            std::vector<float> nir;    ///< row by row [1]; empty without a near-infrared band
            BandChoice bands;          ///< the band numbers read (defaults resolved)
            std::string source;        ///< the file
            /** \brief Whether a near-infrared band was read. */
            bool hasNir() const { return !nir.empty(); }
        };

        /** \brief Throws MapError naming \e imagePath when the image's grid \e image is not the
            mask's grid \e mask (read from \e maskPath): another size, or, when both are
            georeferenced, another CRS, extent or pixel size (maps::sameGrid); the message gives
            both sizes and extents. Either without a georeference: only the sizes must agree. */
        void checkSameGrid(const std::string &imagePath, const maps::RasterFrame &image, const std::string &maskPath,
                           const maps::RasterFrame &mask);

        /** \brief Read the red, green, blue (and near-infrared if chosen) bands of \e path through
            GDAL, after checking its grid against the mask's (checkSameGrid) and its size against
            \e limits. Throws MapError naming the file for a band number out of range (naming the
            band count), an image with fewer than three colour bands and no bands chosen, or
            values GDAL cannot read. */
        ImageBands readImageBands(const std::string &path, const BandChoice &choice, const maps::RasterFrame &maskGrid,
                                  const std::string &maskPath, const maps::RasterLimits &limits = {});
    }  // namespace imagery
}  // namespace terraplan

#endif
