#include "apps/Phase.h"

#include <exception>
#include <utility>

namespace
{
    std::string &currentPhase()
    {
        static std::string phase;
        return phase;
    }
}  // namespace

terraplan::apps::Phase::Phase(std::string what)
    : outer_(std::exchange(currentPhase(), std::move(what))), exceptions_(std::uncaught_exceptions())
{
}

terraplan::apps::Phase::~Phase()
{
    if (std::uncaught_exceptions() == exceptions_)
        currentPhase() = std::move(outer_);
}

const std::string &terraplan::apps::Phase::current()
{
    return currentPhase();
}
