#ifndef TERRAPLAN_TESTS_SUPPORT_LOG_CAPTURE_H
#define TERRAPLAN_TESTS_SUPPORT_LOG_CAPTURE_H

// OMPL's log messages, kept for a test to read.

#include <ompl/util/Console.h>

#include <string>

namespace terraplan
{
    namespace test
    {
        /** \brief An OMPL output handler that keeps every message, one per line; install it with
            ompl::msg::useOutputHandler(&capture) and restore the previous one after. */
        class LogCapture : public ompl::msg::OutputHandler
        {
        public:
            /** \brief Keeps \e text. */
            void log(const std::string &text, ompl::msg::LogLevel, const char *, int) override { text_ += text + "\n"; }
            /** \brief Everything logged so far. */
            const std::string &text() const { return text_; }

        private:
            std::string text_;
        };
    }  // namespace test
}  // namespace terraplan

#endif
