#include "apps/Version.h"

#include <gdal.h>
#include <ompl/config.h>
#include <opencv2/core/version.hpp>
#include <opencv2/core/utility.hpp>

#include <sstream>

namespace terraplan
{
    namespace apps
    {
        namespace
        {
            // "3.6.2", or "3.6.2 (built with 3.6.1)" when the loaded library is not the one
            // the program was compiled against.
            std::string loadedVersion(const std::string &loaded, const std::string &built)
            {
                return loaded == built ? loaded : loaded + " (built with " + built + ")";
            }
        }  // namespace

        std::string versionText()
        {
            std::ostringstream out;
            out << "terraplan " << TERRAPLAN_VERSION << "\n";
            // Debian's ompl/config.h leaves OMPL_VERSION empty: build it from the numbers.
            // OMPL is header-heavy, so the compiled-against version is the one that counts.
            out << "OMPL " << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "." << OMPL_PATCH_VERSION << "\n";
            out << "GDAL " << loadedVersion(GDALVersionInfo("RELEASE_NAME"), GDAL_RELEASE_NAME) << "\n";
            out << "OpenCV " << loadedVersion(cv::getVersionString(), CV_VERSION) << "\n";
            return out.str();
        }
    }  // namespace apps
}  // namespace terraplan
