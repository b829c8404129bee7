// The consumer's own maps/Types.h, on its include path before the installed package: terraplan's
// headers must not pick it up (they include <terraplan/maps/Types.h>). If they did, CellIndex,
// BLOCKED and the rest would be missing and the consumer would not build.
#ifndef CONSUMER_MAPS_TYPES_H
#define CONSUMER_MAPS_TYPES_H

namespace consumer
{
    struct MapTile
    {
        int row = 0;
        int column = 0;
    };
}  // namespace consumer

#endif
