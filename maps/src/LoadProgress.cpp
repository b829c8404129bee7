#include <terraplan/maps/LoadProgress.h>

namespace
{
    terraplan::maps::LoadProgressHook &hook()
    {
        static terraplan::maps::LoadProgressHook h;
        return h;
    }
}  // namespace

void terraplan::maps::setLoadProgressHook(LoadProgressHook h)
{
    hook() = std::move(h);
}

void terraplan::maps::reportLoadProgress(const std::string &path, std::size_t cells, double fraction)
{
    if (cells > PROGRESS_MIN_CELLS && hook())
        hook()(path, fraction);
}
