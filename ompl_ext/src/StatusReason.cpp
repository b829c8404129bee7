#include <terraplan/ompl_ext/StatusReason.h>

std::string terraplan::ompl_ext::statusText(const ompl::base::Planner &planner, ompl::base::PlannerStatus status)
{
    std::string text;
    switch (static_cast<ompl::base::PlannerStatus::StatusType>(status))
    {
        case ompl::base::PlannerStatus::ABORT:
            text = "Aborted";
            break;
        case ompl::base::PlannerStatus::CRASH:
            text = "Crashed";
            break;
        default:
            return status.asString();
    }
    const auto *explained = dynamic_cast<const StatusReason *>(&planner);
    const std::string reason = explained ? explained->statusReason() : std::string();
    return reason.empty() ? text : text + ": " + reason;
}
