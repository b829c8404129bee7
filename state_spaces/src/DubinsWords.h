#ifndef TERRAPLAN_STATE_SPACES_SRC_DUBINS_WORDS_H
#define TERRAPLAN_STATE_SPACES_SRC_DUBINS_WORDS_H

#include <terraplan/state_spaces/VehicleCurve.h>

namespace terraplan
{
    namespace state_spaces
    {
        namespace detail
        {
            /** \brief A Dubins word: three pieces, each a turn (+1 left, -1 right, 0 straight) and
                a length [turning radii]. */
            struct DubinsWord
            {
                int turn[3]{0, 0, 0};
                double length[3]{0.0, 0.0, 0.0};
                /** \brief Total length [turning radii]. */
                double total() const { return length[0] + length[1] + length[2]; }
            };

            /** \brief The shortest forward Dubins word from \e a to \e b (metric poses) for turning
                radius \e radius [m].

                Why not OMPL's DubinsStateSpace::dubins(): Debian's OMPL 1.5.2 keeps its
                assert()s, and its RSR and LSL words assert on ordinary inputs (e.g. from (11.64,
                -11.46, 0.303) to (35.25, -7.75, pi/2) with radius 5: the process aborts). Here
                the six words (LSL, RSR, LSR, RSL, RLR, LRL; both solutions of the CCC words) are
                the textbook closed forms (Shkel and Lumelsky, 2001), and a word is taken only if
                driving it from \e a ends at \e b (within 1e-6 radii per radius of distance), the
                shortest such word first: no formula's sign slip can return a curve that misses
                its goal. */
            DubinsWord shortestDubinsWord(const Pose &a, const Pose &b, double radius);
        }  // namespace detail
    }      // namespace state_spaces
}  // namespace terraplan

#endif
