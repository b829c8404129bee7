#ifndef TERRAPLAN_MAPS_TEXT_NUMBER_H
#define TERRAPLAN_MAPS_TEXT_NUMBER_H

#include <cmath>
#include <exception>
#include <optional>
#include <string>

namespace terraplan
{
    namespace maps
    {
        /** \brief The number \e text spells, or nothing unless all of it is one finite number
            (as std::stod reads it: leading white space is allowed). The one number reader of
            the text formats terraplan reads: legends, benchmark configs, command-line points. */
        inline std::optional<double> parseFiniteNumber(const std::string &text)
        {
            std::size_t used = 0;
            double v = 0.0;
            try
            {
                v = std::stod(text, &used);
            }
            catch (const std::exception &)
            {
                return std::nullopt;
            }
            if (used != text.size() || !std::isfinite(v))
                return std::nullopt;
            return v;
        }
    }  // namespace maps
}  // namespace terraplan

#endif
