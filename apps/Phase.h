#ifndef TERRAPLAN_APPS_PHASE_H
#define TERRAPLAN_APPS_PHASE_H

#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief Names what the command is doing while it lives (nested phases restore the outer
            one), so that main can say where memory ran out: "out of memory while loading X".
            A phase left by an exception stays current, so that main, catching it, still knows
            where it happened. The commands are single-threaded where phases are set. */
        class Phase
        {
        public:
            /** \brief Enter phase \e what (e.g. "loading the road map m.png"). */
            explicit Phase(std::string what);
            /** \brief Back to the enclosing phase. */
            ~Phase();
            Phase(const Phase &) = delete;
            Phase &operator=(const Phase &) = delete;

            /** \brief The innermost phase; empty outside any. */
            static const std::string &current();

        private:
            std::string outer_;
            int exceptions_;  ///< std::uncaught_exceptions() on entry
        };
    }  // namespace apps
}  // namespace terraplan

#endif
