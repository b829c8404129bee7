#ifndef TERRAPLAN_APPS_VERSION_H
#define TERRAPLAN_APPS_VERSION_H

#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief `terraplan --version`: our version and those of OMPL (built against), GDAL and
            OpenCV (the libraries loaded at run time, with the built-against version where it
            differs), one per line. */
        std::string versionText();
    }  // namespace apps
}  // namespace terraplan

#endif
