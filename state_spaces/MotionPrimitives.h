#ifndef TERRAPLAN_STATE_SPACES_MOTION_PRIMITIVES_H
#define TERRAPLAN_STATE_SPACES_MOTION_PRIMITIVES_H

#include <terraplan/maps/Types.h>
#include <terraplan/state_spaces/VehicleCurve.h>
#include <terraplan/state_spaces/VehicleModel.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief An offset in cells: dx columns (east), dy rows (south, down). */
        struct CellOffset
        {
            int dx{0};  ///< columns, + east
            int dy{0};  ///< rows, + south (down)
            bool operator==(const CellOffset &o) const { return dx == o.dx && dy == o.dy; }
            bool operator!=(const CellOffset &o) const { return !(*this == o); }
        };

        /** \brief How the K lattice headings are placed. */
        enum class HeadingScheme
        {
            /** \brief K = 16: the directions of the cell vectors (1,0), (2,1), (1,1), (1,2), (0,1),
                ... (east, north) taken in the metric frame (dx, dy may differ), so that straight
                primitives are exact straight lines between cell centres (SBPL, Nav2 Smac do this);
                uniform 2 pi k / K for any other K. The default. */
            CELL_VECTORS,
            /** \brief Always uniform: yaw_k = 2 pi k / K. */
            UNIFORM
        };

        /** \brief Options of makeMotionPrimitives. */
        struct PrimitiveOptions
        {
            unsigned headings{16};  ///< K, in [4, 3600]
            double maxLength{0.0};  ///< longest primitive [m]; 0 = automatic: 2.5 x turning radius
            HeadingScheme scheme{HeadingScheme::CELL_VECTORS};  ///< where the headings are
            /** \brief End headings k - maxTurn .. k + maxTurn (heading steps); 0 = automatic:
                max(1, round(K / 16)), i.e. turns of up to about 22.5 degrees (K = 16: k +- 1; K =
                72: k +- 5), so that a fine lattice still turns as tightly as the vehicle can. At
                most K / 4. */
            unsigned maxTurn{0};
            /** \brief The swept cells' sampling step along the curve [m]; 0 = automatic:
                min(0.01 m, min(dx, dy) / 50). Smaller is tighter (fewer cells the oracle would
                accept), slower to generate. */
            double sweepStep{0.0};
            /** \brief Also a gentle turn to every end heading but k: the shortest curve ending at
                least twice as far as the tightest turn (a wider radius, for smoother paths at the
                price of more primitives). Off by default. */
            bool gentleTurns{false};
        };

        /** \brief One motion primitive: the space's own curve (VehicleSpace::curve) from the
            lattice state (cell (0,0) centre, heading fromHeading) to (end cell centre, heading
            toHeading). */
        struct MotionPrimitive
        {
            unsigned fromHeading{0};  ///< heading index at the start
            unsigned toHeading{0};    ///< heading index at the end
            CellOffset end;           ///< end cell, relative to the start cell
            VehicleCurve curve;       ///< metric, starting at the centre of cell (0,0)
            double length{0.0};       ///< [m]
            bool reverse{false};      ///< any piece driven backwards
            /** \brief Every cell the footprint may overlap with positive area along the curve (a
                superset: if all are free and inside the map, VehicleMotionValidator accepts the
                motion), sorted by (dy, dx). */
            std::vector<CellOffset> swept;
        };

        /** \brief The motion primitives of one vehicle on one cell size: for every lattice
            heading, the primitives that start there. Cheap to copy (shared, immutable data). */
        class MotionPrimitives
        {
        public:
            /** \brief Number of headings K. */
            unsigned headings() const;
            /** \brief The yaw of heading \e k [rad], normalised into [-pi, pi) exactly as
                VehicleSpace::setPose stores it (OMPL's yaw convention: 0 = east,
                counter-clockwise). */
            double headingYaw(unsigned k) const;
            /** \brief The lattice heading whose yaw equals \e yaw [rad] to 1e-9 rad (modulo 2 pi),
                or nothing. */
            std::optional<unsigned> headingOf(double yaw) const;
            /** \brief The primitives starting with heading \e k (k < headings()). */
            const std::vector<MotionPrimitive> &from(unsigned k) const;
            /** \brief Number of primitives over all headings. */
            std::size_t size() const;
            /** \brief The largest |dx| or |dy| of any swept cell or end cell [cells]. */
            int reach() const;
            /** \brief Memory held by the primitives (curves, swept cells) [bytes]. */
            std::size_t bytes() const;
            /** \brief The cell size the primitives were made for [m]. */
            maps::CellSize cell() const;
            /** \brief The vehicle they were made for. */
            const VehicleModel &vehicle() const;
            /** \brief The heading scheme. */
            HeadingScheme scheme() const;
            /** \brief Wall-clock time the generation (or the reading) took [s], also when the
                primitives come from the cache. */
            double seconds() const;

            /** \brief Shared, immutable data (defined in the source). */
            struct Data;
            /** \brief No primitives, no headings (a placeholder to assign to later). */
            MotionPrimitives();
            /** \brief From generated or read data. */
            explicit MotionPrimitives(std::shared_ptr<const Data> data);

        private:
            std::shared_ptr<const Data> data_;
        };

        /** \brief The primitives of \e space's vehicle on its cell size: for every heading k,
            forward curves to headings k, k +- 1, .., k +- maxTurn ending on cell centres within
            maxLength, those that are what they claim (no backward piece, no loop: length <= 1.3 x
            chord + turning radius x heading change), the short straight, a long straight and the
            shortest turn of each kind (and a gentle one with PrimitiveOptions::gentleTurns); reverse copies when the
           vehicle may reverse. Generated once per (vehicle, space kind, cell size, options) and cached process-wide
           (thread safe). Throws ompl::Exception for bad options (K outside [4, 3600], maxTurn over K / 4, a negative or
           non-finite length or step). */
        MotionPrimitives makeMotionPrimitives(const VehicleSpace &space, const PrimitiveOptions &options = {});

        /** \brief The yaws [rad] of the K headings of \e scheme on \e cell, each normalised as
            VehicleSpace::setPose stores it. */
        std::vector<double> latticeHeadings(unsigned headings, HeadingScheme scheme, maps::CellSize cell);

        /** \brief The swept cells of \e curve (metric, starting at the centre of cell (0,0)) of
            \e vehicle on \e cell: the footprint sampled every \e step [m] along each piece (ends
            included), inflated by half the largest body movement between two samples ((1 + |k|
            R) x step / 2 + 1e-6 m, k the piece's yaw rate, R the body radius), and every cell
            the inflated polygon overlaps with positive area (exact: the polygon against each cell
            grown by that much on every side, row by row: a convex polygon meets a grown cell with
            positive area iff it meets the cell's open row strip and its open x-range there meets
            the cell's grown columns). Sorted by (dy, dx). */
        std::vector<CellOffset> sweptCells(const VehicleModel &vehicle, maps::CellSize cell, const VehicleCurve &curve,
                                           double step);

        /** \brief Write \e primitives as a text file (format in docs/lattice.md, "The primitives file"):

            \code
            terraplan-primitives 1
            headings 16 cell_vectors
            cell 0.5 0.5
            radius 5
            reverse 1
            primitives 120
            # from to dx dy reverse
            0 0 1 0 0
            ...
            \endcode
            Numbers are written with 17 significant digits. */
        void writeMotionPrimitives(std::ostream &out, const MotionPrimitives &primitives);

        /** \brief Write \e primitives to the file \e path through a temporary name renamed at the
            end (nothing half-written); throws maps::MapError naming the file when it cannot. */
        void writeMotionPrimitivesFile(const std::string &path, const MotionPrimitives &primitives);

        /** \brief Read a primitives file for \e space: the header must match the space (cell size
            and turning radius to 1e-9 relative; reverse lines only for a vehicle that may
            reverse), every line's curve is recomputed with \e space and must end on the line's
            cell and heading and drive the direction the line says; swept cells are recomputed
            (\e sweepStep as PrimitiveOptions::sweepStep). Throws maps::MapError "FILE:LINE:
            problem" on the first bad line. Not cached. */
        MotionPrimitives readMotionPrimitivesFile(const std::string &path, const VehicleSpace &space,
                                                  double sweepStep = 0.0);
    }  // namespace state_spaces
}  // namespace terraplan

#endif
