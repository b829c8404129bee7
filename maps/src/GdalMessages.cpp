#include <terraplan/maps/GdalMessages.h>

#include <terraplan/maps/TextEscape.h>

#include <cpl_error.h>

#include <algorithm>
#include <mutex>

namespace
{
    struct Kept
    {
        std::mutex mutex;
        std::vector<std::string> messages;  // distinct, in order of arrival
        std::size_t dropped{0};             // repeats of a kept message are not counted
    };

    Kept &kept()
    {
        static Kept k;
        return k;
    }

    /** GDAL calls this instead of printing (CPLDefaultErrorHandler writes to stderr). */
    void CPL_STDCALL keepMessage(CPLErr level, CPLErrorNum, const char *msg)
    {
        if (level == CE_Debug || !msg || !*msg)
            return;
        auto &k = kept();
        const std::string text = terraplan::maps::gdalMessageText(msg);
        std::lock_guard<std::mutex> lock(k.mutex);
        if (std::find(k.messages.begin(), k.messages.end(), text) == k.messages.end())
        {
            // Bounded: a corrupt file can make GDAL complain once per block.
            if (k.messages.size() < 64)
                k.messages.push_back(text);
            else
                ++k.dropped;
        }
    }
}  // namespace

void terraplan::maps::routeGdalMessages()
{
    static std::once_flag once;
    std::call_once(once, [] { CPLSetErrorHandler(keepMessage); });
}

std::vector<std::string> terraplan::maps::takeGdalMessages(std::size_t limit)
{
    auto &k = kept();
    std::lock_guard<std::mutex> lock(k.mutex);
    std::vector<std::string> out;
    const std::size_t total = k.messages.size() + k.dropped;
    for (std::size_t i = 0; i < k.messages.size() && i < limit; ++i)
        out.push_back("GDAL: " + k.messages[i]);
    if (total > out.size() && !out.empty())
        out.push_back("GDAL: " + std::to_string(total - out.size()) + " more messages");
    k.messages.clear();
    k.dropped = 0;
    return out;
}

std::string terraplan::maps::gdalMessageText(const std::string &msg, const std::string &path)
{
    std::string text = msg;
    if (!path.empty() && text.rfind(path, 0) == 0)
    {
        // "path: why" or "path, band 1: why"
        const auto colon = text.find(": ", path.size());
        if (colon != std::string::npos && colon <= path.size() + 12)
            text = text.substr(colon + 2);
    }
    std::replace(text.begin(), text.end(), '\n', ' ');
    text = escapeText(text);
    if (text.size() > 200)
        text = text.substr(0, 197) + "...";
    return text;
}
