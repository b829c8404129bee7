#include "apps/Interrupt.h"

#include <atomic>
#include <csignal>
#include <cstring>
#include <unistd.h>

namespace
{
    std::atomic<int> stopSignal{0};
    std::string stopMessage;  // written from the handler: prepared before it is installed
    std::atomic<bool> quiet{false};

    extern "C" void onSignal(int signal)
    {
        stopSignal.store(signal);
        if (!stopMessage.empty() && !quiet.load())
        {
            const ssize_t n = ::write(2, stopMessage.data(), stopMessage.size());
            (void)n;
        }
    }
}  // namespace

void terraplan::apps::catchInterrupts(const std::string &message)
{
    stopMessage = message.empty() ? std::string() : "\n" + message + "\n";
    struct sigaction action;
    std::memset(&action, 0, sizeof(action));
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;  // a second signal: the default action, at once
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

void terraplan::apps::quietInterrupts()
{
    quiet.store(true);
}

int terraplan::apps::interruptSignal()
{
    return stopSignal.load();
}

ompl::base::PlannerTerminationCondition terraplan::apps::interruptCondition()
{
    return ompl::base::PlannerTerminationCondition([] { return stopSignal.load() != 0; });
}

std::string terraplan::apps::signalName(int signal)
{
    switch (signal)
    {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        default:
            return "signal " + std::to_string(signal);
    }
}

void terraplan::apps::throwIfInterrupted()
{
    if (stopSignal.load() != 0)
        throw Interrupted();
}
