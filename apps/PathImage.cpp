#include "apps/PathImage.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace
{
    /** Top-left of the legend box (\e box, 4 px from the edges) at the corner or edge middle of
        \e image where it hides the least: no start or goal marker (radius \e r) if any place
        allows, then the fewest path samples (every few pixels along each polyline, widened by
        \e thick), then a corner before an edge middle, then the place farthest from start and
        goal. */
    cv::Point legendOrigin(const cv::Size &image, const cv::Size &box, const std::vector<std::vector<cv::Point>> &paths,
                           const cv::Point &start, const cv::Point &goal, int r, int thick)
    {
        const int left = 4, right = image.width - box.width - 4, top = 4, bottom = image.height - box.height - 4;
        const int midX = (left + right) / 2, midY = (top + bottom) / 2;
        const cv::Point places[8] = {{left, top}, {right, top},   {left, bottom}, {right, bottom},
                                     {midX, top}, {midX, bottom}, {left, midY},   {right, midY}};
        cv::Point best(left, top);
        double bestScore = std::numeric_limits<double>::infinity();
        double bestClearance = -1.0;
        for (int place = 0; place < 8; ++place)
        {
            const cv::Point corner = places[place];
            const cv::Rect area(corner, box);
            auto hides = [&](const cv::Point &p, int margin)
            {
                return p.x >= area.x - margin && p.x < area.x + area.width + margin && p.y >= area.y - margin &&
                       p.y < area.y + area.height + margin;
            };
            // Whole numbers, so that ties are exact: markers, then path samples, then corners first.
            double score = 1e12 * (hides(start, r) + hides(goal, r)) + (place < 4 ? 0 : 1);
            for (const auto &pts : paths)
                for (std::size_t i = 0; i + 1 < pts.size(); ++i)
                {
                    const cv::Point d = pts[i + 1] - pts[i];
                    const int n = std::max(1, static_cast<int>(std::ceil(cv::norm(d) / 4.0)));
                    for (int k = 0; k < n; ++k)
                        score += 2 * hides(pts[i] + d * (static_cast<double>(k) / n), thick);
                }
            const cv::Point centre = corner + cv::Point(box.width / 2, box.height / 2);
            const double clearance = std::min(cv::norm(centre - start), cv::norm(centre - goal));
            if (score < bestScore || (score == bestScore && clearance > bestClearance))
            {
                best = corner;
                bestScore = score;
                bestClearance = clearance;
            }
        }
        return best;
    }

    /** The map's colours, one pixel per cell: blocked black (with \e shade, the terrain dimmed);
        road from green (0, 190, 0) for the cheapest to light grey (230, 230, 230) for the
        dearest, log scale, modulated by the hillshade on terrain. */
    cv::Mat mapColours(const terraplan::maps::RoadMap &map, const std::vector<std::uint8_t> *shade)
    {
        const int w = map.width();
        const int h = map.height();
        cv::Mat base(h, w, CV_8UC3);
        const double lo = std::log(double(map.minWeight()));
        const double hi = std::log(double(map.maxWeight()));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
            {
                auto &px = base.at<cv::Vec3b>(y, x);
                const double s = shade ? (*shade)[map.index(x, y)] / 255.0 : 1.0;
                if (!map.isFree(x, y))
                {
                    const auto v = static_cast<uchar>(shade ? 40 + 110 * s : 0);  // terrain shows, dimmed
                    px = cv::Vec3b(v, v, v);
                    continue;
                }
                const double t = hi > lo ? (std::log(double(map.weight(x, y))) - lo) / (hi - lo) : 0.0;
                const double k = shade ? 0.45 + 0.55 * s : 1.0;
                px = cv::Vec3b(static_cast<uchar>(k * 230 * t), static_cast<uchar>(k * (190 + 40 * t)),
                               static_cast<uchar>(k * 230 * t));
            }
        return base;
    }

    /** The picture: the map scaled up (to about 800 px on the longer side) and the sizes [px] of
        what is drawn on it. */
    struct Canvas
    {
        cv::Mat img;
        int scale;  ///< picture pixels per map cell
        int thick;  ///< line width
        int r;      ///< start and goal marker radius

        explicit Canvas(const cv::Mat &base)
            : scale(std::max(1, static_cast<int>(std::ceil(800.0 / std::max(base.cols, base.rows)))))
        {
            cv::resize(base, img, cv::Size(base.cols * scale, base.rows * scale), 0, 0, cv::INTER_NEAREST);
            thick = std::max(2, std::max(img.cols, img.rows) / 400);
            r = std::max(4, thick * 3);
        }

        /** The picture pixel of a continuous map point (x = column, y = row). */
        cv::Point toPx(const std::array<double, 2> &p) const
        {
            return cv::Point(static_cast<int>(std::lround(p[0] * scale)), static_cast<int>(std::lround(p[1] * scale)));
        }
    };

    cv::Scalar colour(const std::array<int, 3> &bgr)
    {
        return cv::Scalar(bgr[0], bgr[1], bgr[2]);
    }

    const cv::Scalar START_COLOUR(255, 128, 0), GOAL_COLOUR(255, 0, 255);

    /** A segment drawn in dashes about 3 line widths long (reversing). */
    void dashedLine(cv::Mat &img, const cv::Point2d &a, const cv::Point2d &b, const cv::Scalar &col, int thick,
                    double &phase)
    {
        const double dash = 3.0 * thick, len = cv::norm(b - a);
        double s = 0.0;
        while (s < len)
        {
            const double inDash = std::fmod(phase, 2.0 * dash);
            const double left = (inDash < dash ? dash : 2.0 * dash) - inDash;
            const double e = std::min(len, s + left);
            if (inDash < dash)
                cv::line(img, a + (b - a) * (s / len), a + (b - a) * (e / len), col, thick, cv::LINE_AA);
            phase += e - s;
            s = e;
        }
    }

    /** Draws the paths as polylines (footprint outlines first, reversing segments dashed in a
        lighter shade); returns them in picture pixels. */
    std::vector<std::vector<cv::Point>> drawPaths(Canvas &c, const std::vector<terraplan::apps::DrawnPath> &paths)
    {
        std::vector<std::vector<cv::Point>> drawn;
        for (const auto &p : paths)
        {
            for (const auto &outline : p.outlines)
            {
                std::vector<cv::Point> pts;
                for (const auto &q : outline)
                    pts.push_back(c.toPx(q));
                cv::polylines(c.img, pts, true, cv::Scalar(40, 40, 40), std::max(1, c.thick / 2), cv::LINE_AA);
            }
            std::vector<cv::Point> pts;
            for (const auto &q : p.points)
                pts.push_back(c.toPx(q));
            if (p.reverse.size() != p.points.size())
                cv::polylines(c.img, pts, false, colour(p.bgr), c.thick, cv::LINE_AA);
            else
            {
                const cv::Scalar light((p.bgr[0] + 255) / 2, (p.bgr[1] + 255) / 2, (p.bgr[2] + 255) / 2);
                double phase = 0.0;
                for (std::size_t i = 1; i < pts.size(); ++i)
                {
                    if (p.reverse[i])
                        dashedLine(c.img, pts[i - 1], pts[i], light, c.thick, phase);
                    else
                        cv::line(c.img, pts[i - 1], pts[i], colour(p.bgr), c.thick, cv::LINE_AA);
                }
            }
            drawn.push_back(std::move(pts));
        }
        return drawn;
    }

    /** The start or goal marker: a dot, with an arrow along \e yaw [rad] when there is one. */
    void drawMarker(Canvas &c, const cv::Point &at, const std::optional<double> &yaw, const cv::Scalar &col)
    {
        cv::circle(c.img, at, c.r, col, cv::FILLED, cv::LINE_AA);
        if (!yaw)
            return;
        const double len = 4.0 * c.r;  // y grows downwards in the picture: north is -y
        const cv::Point tip(at.x + static_cast<int>(std::lround(len * std::cos(*yaw))),
                            at.y - static_cast<int>(std::lround(len * std::sin(*yaw))));
        cv::arrowedLine(c.img, at, tip, col, c.thick, cv::LINE_AA, 0, 0.35);
    }

    /** Legend: one line per path, then start and goal, on a white box in the corner where it
        hides the least of the paths (\e drawn) and never the start or the goal if it can help it. */
    void drawLegend(Canvas &c, const std::vector<terraplan::apps::DrawnPath> &paths,
                    const std::vector<std::vector<cv::Point>> &drawn, const cv::Point &start, const cv::Point &goal)
    {
        const double fs = std::max(0.4, c.img.cols / 1600.0);
        const int lineH = static_cast<int>(24 * fs / 0.5);
        const int rows = static_cast<int>(paths.size()) + 2;
        const cv::Size box(static_cast<int>(220 * fs / 0.5), lineH * rows + 8);
        const cv::Point origin = legendOrigin(c.img.size(), box, drawn, start, goal, c.r, c.thick);
        cv::rectangle(c.img, cv::Rect(origin, box), cv::Scalar(255, 255, 255), cv::FILLED);
        int y = origin.y + lineH;
        const int x0 = origin.x;
        auto entry = [&](const cv::Scalar &col, const std::string &label, bool dot)
        {
            if (dot)
                cv::circle(c.img, cv::Point(x0 + 16, y - lineH / 3), c.r, col, cv::FILLED, cv::LINE_AA);
            else
                cv::line(c.img, cv::Point(x0 + 6, y - lineH / 3), cv::Point(x0 + 30, y - lineH / 3), col, c.thick,
                         cv::LINE_AA);
            cv::putText(c.img, label, cv::Point(x0 + 38, y), cv::FONT_HERSHEY_SIMPLEX, fs, cv::Scalar(0, 0, 0), 1,
                        cv::LINE_AA);
            y += lineH;
        };
        for (const auto &p : paths)
            entry(colour(p.bgr), p.label, false);
        entry(START_COLOUR, "start", true);
        entry(GOAL_COLOUR, "goal", true);
    }

    /** The image encoded in the format \e path's extension names. */
    std::string encode(const std::string &path, const cv::Mat &img)
    {
        const auto dot = path.find_last_of('.');
        const std::string ext = dot == std::string::npos ? std::string() : path.substr(dot);
        std::vector<uchar> bytes;
        bool ok = false;
        try
        {
            ok = !ext.empty() && cv::imencode(ext, img, bytes);
        }
        catch (const cv::Exception &e)
        {
            throw std::runtime_error(path + ": cannot encode the image: " + e.what());
        }
        if (!ok)
            throw std::runtime_error(path + ": no image writer for this file extension (use .png)");
        return std::string(bytes.begin(), bytes.end());
    }
}  // namespace

std::string terraplan::apps::encodePathImage(const std::string &path, const maps::RoadMap &map,
                                             const std::vector<DrawnPath> &paths, const std::array<double, 2> &start,
                                             const std::array<double, 2> &goal, const std::vector<std::uint8_t> *shade,
                                             const QueryHeadings &headings)
{
    Canvas c(mapColours(map, shade));
    const auto drawn = drawPaths(c, paths);
    drawMarker(c, c.toPx(start), headings.start, START_COLOUR);
    drawMarker(c, c.toPx(goal), headings.goal, GOAL_COLOUR);
    drawLegend(c, paths, drawn, c.toPx(start), c.toPx(goal));
    return encode(path, c.img);
}
