#ifndef TERRAPLAN_OMPL_EXT_SRC_CHECKED_PARAM_H
#define TERRAPLAN_OMPL_EXT_SRC_CHECKED_PARAM_H

// Planner parameters that refuse out-of-range values. OMPL 1.5.2's SpecificParam calls the
// setter and returns true whatever it does with the value; ours throw ompl::Exception for a
// value outside their range, which this parameter turns into false and a logged reason (so
// setParam("heuristic_weight", "0.5") fails instead of silently becoming 1).

#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <exception>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** Why the last CheckedParam of this thread refused a value, and whether it should
                only record that (applySettings, which throws with the reason) instead of logging. */
            struct ParamRejection
            {
                std::string reason;
                bool quiet{false};
            };
            inline ParamRejection &paramRejection()
            {
                thread_local ParamRejection r;
                return r;
            }

            /** A SpecificParam whose setValue() returns false (logging why at warning level, or
                only recording it in paramRejection() when that is quiet) when the setter throws
                ompl::Exception or the value does not parse (OMPL 1.5.2 throws std::runtime_error
                "Failed converting string to real number" for "abc", "nan" or "inf"). */
            template <class T>
            class CheckedParam : public ompl::base::SpecificParam<T>
            {
            public:
                using ompl::base::SpecificParam<T>::SpecificParam;

                bool setValue(const std::string &value) override
                {
                    try
                    {
                        checkText(value);
                        return ompl::base::SpecificParam<T>::setValue(value);
                    }
                    catch (const std::exception &e)  // the setter's ompl::Exception, or OMPL's parse error
                    {
                        auto &r = paramRejection();
                        r.reason = e.what();
                        if (!r.quiet)
                            OMPL_WARN("Parameter '%s' rejects '%s': %s", this->getName().c_str(), value.c_str(),
                                      e.what());
                        return false;
                    }
                }

            private:
                /** What OMPL 1.5.2's conversions let through wrongly: "-1" for an unsigned becomes
                    4294967295 (std::stoul wraps), and a bool takes any number ("2" is true). */
                static void checkText(const std::string &value)
                {
                    if constexpr (std::is_same_v<T, bool>)
                    {
                        if (value != "0" && value != "1" && value != "true" && value != "false")
                            throw ompl::Exception("'" + value + "' is not 0, 1, true or false");
                    }
                    else if constexpr (std::is_unsigned_v<T>)
                    {
                        if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos)
                            throw ompl::Exception("'" + value + "' is not a whole number >= 0");
                    }
                }
            };

            /** Declare on \e params a parameter \e name of \e planner (member setter and getter), with
                OMPL's range hint \e range; values the setter refuses make setParam() return false. */
            template <class T, class P, class Setter, class Getter>
            void declareCheckedParam(ompl::base::ParamSet &params, const std::string &name, P *planner, Setter setter,
                                     Getter getter, const std::string &range)
            {
                auto p = std::make_shared<CheckedParam<T>>(
                    name, [planner, setter](T v) { (planner->*setter)(v); },
                    [planner, getter] { return (planner->*getter)(); });
                p->setRangeSuggestion(range);
                params.add(p);
            }

            /** Throw ompl::Exception naming \e what unless lo <= v <= hi (NaN refused; hi =
                the largest double: no upper bound but infinity). */
            inline void requireRange(const char *what, double v, double lo, double hi)
            {
                if (v >= lo && v <= hi)
                    return;
                std::ostringstream m;
                m << what << " must be ";
                if (hi == std::numeric_limits<double>::max())
                    m << "finite and at least " << lo;
                else
                    m << "in [" << lo << ", " << hi << "]";
                m << ", got " << v;
                throw ompl::Exception(m.str());
            }
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
