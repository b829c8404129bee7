#ifndef TERRAPLAN_MAPS_GDAL_MESSAGES_H
#define TERRAPLAN_MAPS_GDAL_MESSAGES_H

#include <string>
#include <vector>

namespace terraplan
{
    namespace maps
    {
        /** \brief Route GDAL's messages (its drivers', libtiff's, libpng's and libjpeg's, which
            GDAL forwards) to terraplan instead of stderr: from now on GDAL prints nothing, and
            its warnings and errors are kept until takeGdalMessages(). Installs one process-wide
            handler (CPLSetErrorHandler); a program that embeds terraplan and has its own GDAL
            handler need not call it. Idempotent and thread-safe. A failing loader still adds
            GDAL's own reason to its MapError. */
        void routeGdalMessages();

        /** \brief The GDAL messages kept since the last call (each once, in order, as
            "GDAL: text", at most \e limit, then "GDAL: N more messages"), and forgets them. */
        std::vector<std::string> takeGdalMessages(std::size_t limit = 3);

        /** \brief GDAL's message \e msg shortened for one line: without a leading "\e path: "
            or "\e path, band N: " (our message names the file already), line breaks as spaces,
            at most 200 characters. */
        std::string gdalMessageText(const std::string &msg, const std::string &path = "");
    }  // namespace maps
}  // namespace terraplan

#endif
