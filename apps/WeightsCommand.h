#ifndef TERRAPLAN_APPS_WEIGHTS_COMMAND_H
#define TERRAPLAN_APPS_WEIGHTS_COMMAND_H

#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief `terraplan weights --mask MASK --image IMAGE [--rules FILE | --classes K] --out
            WEIGHTS.tif [--preview PNG]`: a weighted road map (single-band Float32 GeoTIFF on the
            mask's grid) from imagery, by a rules file or K-means; prints the legend. Returns the
            exit code. */
        int weightsCommand(const std::vector<std::string> &args);
    }  // namespace apps
}  // namespace terraplan

#endif
