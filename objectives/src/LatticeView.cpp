#include <terraplan/objectives/LatticeView.h>

std::vector<std::uint8_t> terraplan::objectives::latticeEdges(int width, int height,
                                                              const std::vector<std::uint8_t> &free)
{
    std::vector<std::uint8_t> edges(free.size(), 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
        {
            const std::size_t c = static_cast<std::size_t>(y) * width + x;
            if (!free[c])
                continue;
            std::uint8_t m = 0;
            for (int d = 0; d < 8; ++d)
            {
                const int nx = x + LATTICE_DX[d];
                const int ny = y + LATTICE_DY[d];
                if (nx >= 0 && ny >= 0 && nx < width && ny < height && free[static_cast<std::size_t>(ny) * width + nx])
                    m |= static_cast<std::uint8_t>(1u << d);
            }
            edges[c] = m;
        }
    return edges;
}
