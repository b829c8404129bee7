#ifndef TERRAPLAN_TESTS_SUPPORT_JSON_READER_H
#define TERRAPLAN_TESTS_SUPPORT_JSON_READER_H

// The one JSON reader of the tests: what `terraplan plan --json` prints is a flat object.

#include <map>
#include <string>

namespace terraplan
{
    namespace test
    {
        /** \brief A flat JSON object of strings, numbers and null: key -> raw value (strings
            unquoted, escapes dropped). Fails the current test (ADD_FAILURE) and returns an empty
            map on anything else: nesting, a missing ':' or ',', text after the object, or a
            duplicate key. */
        std::map<std::string, std::string> parseJsonObject(const std::string &text);
    }  // namespace test
}  // namespace terraplan

#endif
