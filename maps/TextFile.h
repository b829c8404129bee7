#ifndef TERRAPLAN_MAPS_TEXT_FILE_H
#define TERRAPLAN_MAPS_TEXT_FILE_H

#include <terraplan/maps/MapError.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace terraplan
{
    namespace maps
    {
        /** \brief The longest text file terraplan reads [bytes]: legends and configs are a few lines. */
        constexpr std::size_t MAX_TEXT_FILE_BYTES = std::size_t(16) << 20;

        /** \brief The whole of the text file \e path (a legend, a benchmark config: \e what);
            throws MapError naming the file and why not: missing, unreadable, a directory. The one
            text-file reader of terraplan's text formats. */
        inline std::string readTextFile(const std::string &path, const std::string &what)
        {
            std::error_code ec;
            if (std::filesystem::is_directory(path, ec))
                throw MapError(path, "is a directory, not a " + what);
            errno = 0;
            std::ifstream in(path, std::ios::binary);
            if (!in)
                throw MapError(path, "cannot open the " + what + " (" + std::strerror(errno) + ")");
            // Bounded: /dev/zero or a raster given by mistake is not read to the end of memory.
            std::string text;
            char chunk[1 << 16];
            while (in.read(chunk, sizeof chunk) || in.gcount() > 0)
            {
                text.append(chunk, static_cast<std::size_t>(in.gcount()));
                if (text.size() > MAX_TEXT_FILE_BYTES)
                    throw MapError(path,
                                   "is over " + std::to_string(MAX_TEXT_FILE_BYTES >> 20) + " MiB: not a " + what);
            }
            if (in.bad())
                throw MapError(path, "cannot read the " + what + " (" + std::strerror(errno) + ")");
            return text;
        }
    }  // namespace maps
}  // namespace terraplan

#endif
