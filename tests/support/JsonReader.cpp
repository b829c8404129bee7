#include "tests/support/JsonReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>

namespace
{
    /** A cursor over the text with the few token readers the flat object needs. */
    struct Cursor
    {
        const std::string &text;
        std::size_t i = 0;

        bool more() const { return i < text.size(); }
        bool at(char c) const { return more() && text[i] == c; }
        void skipSpace()
        {
            while (more() && std::isspace(static_cast<unsigned char>(text[i])))
                ++i;
        }
        /** A quoted string (a backslash keeps the next character); false if none is here. */
        bool quoted(std::string &s)
        {
            if (!at('"'))
                return false;
            for (++i; more() && text[i] != '"'; ++i)
            {
                if (text[i] == '\\')
                    ++i;
                if (more())
                    s += text[i];
            }
            return i++ < text.size();
        }
        /** A number, true, false or null: everything up to ',', '}' or white space. */
        std::string bare()
        {
            std::string s;
            while (more() && text[i] != ',' && text[i] != '}' && !std::isspace(static_cast<unsigned char>(text[i])))
                s += text[i++];
            return s;
        }
    };
}  // namespace

std::map<std::string, std::string> terraplan::test::parseJsonObject(const std::string &text)
{
    std::map<std::string, std::string> fields;
    Cursor c{text};
    c.skipSpace();
    if (!c.at('{'))
    {
        ADD_FAILURE() << "not a JSON object: " << text;
        return {};
    }
    ++c.i;
    for (;;)
    {
        c.skipSpace();
        std::string key, value;
        if (!c.quoted(key))
        {
            ADD_FAILURE() << "expected a key at offset " << c.i << " of " << text;
            return {};
        }
        c.skipSpace();
        if (!c.at(':'))
        {
            ADD_FAILURE() << "expected ':' at offset " << c.i << " of " << text;
            return {};
        }
        ++c.i;
        c.skipSpace();
        if (c.at('"'))
            c.quoted(value);
        else
            value = c.bare();
        EXPECT_EQ(fields.count(key), 0u) << "duplicate key " << key;
        fields[key] = value;
        c.skipSpace();
        const bool comma = c.at(','), end = c.at('}');
        if (!comma && !end)
        {
            ADD_FAILURE() << "expected ',' or '}' at offset " << c.i << " of " << text;
            return {};
        }
        ++c.i;
        if (end)
            break;
    }
    c.skipSpace();
    EXPECT_EQ(c.i, text.size()) << "text after the JSON object: " << text.substr(std::min(c.i, text.size()));
    return fields;
}
