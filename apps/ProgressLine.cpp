#include "apps/ProgressLine.h"

#include <terraplan/maps/LoadProgress.h>

#include <cstdio>
#include <string>
#include <unistd.h>

void terraplan::apps::installLoadProgressLine()
{
    const bool terminal = isatty(STDERR_FILENO) != 0;
    maps::setLoadProgressHook(
        [terminal, shown = -1, file = std::string()](const std::string &path, double fraction) mutable
        {
            if (path != file)
            {
                file = path;
                shown = -1;
            }
            const int percent = static_cast<int>(fraction * 100.0);
            const int step = terminal ? percent : percent / 25 * 25;
            if (step == shown || (!terminal && step == 0))
                return;
            shown = step;
            std::fprintf(stderr, terminal ? "\rterraplan: loading %s: %d%%%s" : "terraplan: loading %s: %d%%%s\n",
                         path.c_str(), step, terminal && fraction >= 1.0 ? "\n" : "");
            std::fflush(stderr);
        });
}
