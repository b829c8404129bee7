#ifndef TERRAPLAN_APPS_PROGRESS_LINE_H
#define TERRAPLAN_APPS_PROGRESS_LINE_H

namespace terraplan
{
    namespace apps
    {
        /** \brief Shows the loading of large rasters (maps::PROGRESS_MIN_CELLS) on stderr: on a
            terminal one line "terraplan: loading M.tif: 37%" rewritten in place (\r) and ended
            at 100%; otherwise (a log file) one line at 25, 50, 75 and 100%. */
        void installLoadProgressLine();
    }  // namespace apps
}  // namespace terraplan

#endif
