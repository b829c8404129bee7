// The INI reader of bench configs (apps/IniFile.h): sections in order, empty ones kept, comments,
// CRLF, and errors naming the line.

#include "apps/IniFile.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace
{
    using terraplan::apps::IniSection;
    using terraplan::apps::parseIni;

    std::string errorOf(const std::string &text, const std::set<std::string> &repeatable = {})
    {
        try
        {
            parseIni(text, "x.cfg", repeatable);
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "(no error)";
    }
}  // namespace

TEST(IniFile, SectionsAndKeysInFileOrderWithLineNumbers)
{
    const auto s = parseIni("[problem]\nmap = a.png\n\n  legend=paper  \n[query.a]\nstart = 1,2\n", "x.cfg");
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[0].name, "problem");
    ASSERT_EQ(s[0].keys.size(), 2u);
    EXPECT_EQ(s[0].keys[0].name, "map");
    EXPECT_EQ(s[0].keys[0].value, "a.png");
    EXPECT_EQ(s[0].keys[0].line, 2);
    EXPECT_EQ(s[0].keys[1].name, "legend");
    EXPECT_EQ(s[0].keys[1].value, "paper");
    EXPECT_EQ(s[0].keys[1].line, 4);
    EXPECT_EQ(s[1].name, "query.a");
    ASSERT_EQ(s[1].keys.size(), 1u);
    EXPECT_EQ(s[1].keys[0].value, "1,2");
    EXPECT_EQ(s[1].keys[0].line, 6);
}

TEST(IniFile, EmptySectionsAreKept)
{
    // Boost.PropertyTree drops these; a [planner.NAME] with default parameters is one.
    const auto s = parseIni("[planner.GridAStar]\n[planner.GridDijkstra]\n[ spaced ]\n", "x.cfg");
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0].name, "planner.GridAStar");
    EXPECT_TRUE(s[0].keys.empty());
    EXPECT_EQ(s[1].name, "planner.GridDijkstra");
    EXPECT_EQ(s[2].name, "spaced");
}

TEST(IniFile, CommentsBlankLinesAndEmptyValues)
{
    const auto s = parseIni(
        "# a comment\n; another\n[planner]  # trailing\nrrtconnect=\n"
        "rrtconnect.range = 10 ; why\n\t\n",
        "x.cfg");
    ASSERT_EQ(s.size(), 1u);
    ASSERT_EQ(s[0].keys.size(), 2u);
    EXPECT_EQ(s[0].keys[0].name, "rrtconnect");
    EXPECT_EQ(s[0].keys[0].value, "");
    EXPECT_EQ(s[0].keys[1].value, "10");
    EXPECT_EQ(s[0].keys[1].line, 5);
    EXPECT_TRUE(parseIni("", "x.cfg").empty());
    EXPECT_TRUE(parseIni("# only a comment\n", "x.cfg").empty());
}

TEST(IniFile, CrlfLineEndsReadAsLf)
{
    const auto s = parseIni("[problem]\r\nmap = a.png\r\ncost = paper\r\n", "x.cfg");
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].name, "problem");
    ASSERT_EQ(s[0].keys.size(), 2u);
    EXPECT_EQ(s[0].keys[0].value, "a.png");
    EXPECT_EQ(s[0].keys[1].value, "paper");
    EXPECT_EQ(s[0].keys[1].line, 3);
}

TEST(IniFile, ALeadingByteOrderMarkIsSkipped)
{
    const auto s = parseIni("\xEF\xBB\xBF[problem]\nmap = a.png\n", "x.cfg");
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].name, "problem");
    ASSERT_EQ(s[0].keys.size(), 1u);
    EXPECT_EQ(s[0].keys[0].line, 2);
    // Only at the start of the text: elsewhere it is part of a line.
    EXPECT_EQ(parseIni("[problem]\n\xEF\xBB\xBFmap = a.png\n", "x.cfg").at(0).keys.at(0).name, "\xEF\xBB\xBFmap");
    EXPECT_EQ(errorOf("\xEF\xBB\xBFmap = a.png\n").rfind("x.cfg:1: ", 0), 0u);
}

TEST(IniFile, AValueKeepsEverythingAfterTheFirstEquals)
{
    const auto s = parseIni("[planner.X]\na = b = c\n", "x.cfg");
    EXPECT_EQ(s[0].keys[0].name, "a");
    EXPECT_EQ(s[0].keys[0].value, "b = c");
}

TEST(IniFile, ErrorsNameTheFileAndLine)
{
    EXPECT_EQ(errorOf("[problem]\n\nnot a key\n"), "x.cfg:3: 'not a key' is not key = value");
    EXPECT_EQ(errorOf("map = a\n"), "x.cfg:1: 'map = a' is outside any [section]");
    EXPECT_EQ(errorOf("[problem\n"), "x.cfg:1: '[problem' is not a [section]");
    EXPECT_EQ(errorOf("[]\n"), "x.cfg:1: '[]' is not a [section]");
    EXPECT_EQ(errorOf("[a]\n = 1\n"), "x.cfg:2: empty key");
    EXPECT_EQ(errorOf("[a]\n[b]\n[a]\n"), "x.cfg:3: section [a] appears twice");
}

TEST(IniFile, ControlBytesAreRefusedEscaped)
{
    const std::string err = errorOf(std::string("[a]\nk = v\x1b[0m\n"));
    EXPECT_EQ(err.rfind("x.cfg:2: control byte ", 0), 0u) << err;
    EXPECT_EQ(err.find('\x1b'), std::string::npos) << err;
    EXPECT_NE(err.find("(a config is text)"), std::string::npos) << err;
    EXPECT_EQ(errorOf(std::string("[a]\nk = v\0w\n", 11)).rfind("x.cfg:2: control byte ", 0), 0u);
    EXPECT_EQ(errorOf("[a]\nk = \x7f\n").rfind("x.cfg:2: control byte ", 0), 0u);
    // Tabs and CR are text.
    EXPECT_EQ(errorOf("[a]\n\tk\t=\tv\r\n"), "(no error)");
}

TEST(IniFile, DuplicateKeysAreRefusedExceptInRepeatableSections)
{
    EXPECT_EQ(errorOf("[problem]\nmap = a\nmap = b\n"), "x.cfg:3: key 'map' appears twice in [problem]");
    // OMPL.app's [planner]: rrtconnect= twice is two instances.
    EXPECT_EQ(errorOf("[planner]\nrrtconnect=\nrrtconnect=\n", {"planner"}), "(no error)");
    const auto s = parseIni("[planner]\nrrtconnect=\nrrtconnect=\n", "x.cfg", {"planner"});
    ASSERT_EQ(s[0].keys.size(), 2u);
    EXPECT_EQ(s[0].keys[1].line, 3);
    // The same key in two sections is two keys.
    EXPECT_EQ(errorOf("[a]\nk = 1\n[b]\nk = 1\n"), "(no error)");
}

TEST(IniFile, APlaceNamesFileLineSectionAndKey)
{
    const terraplan::apps::IniPlace section{"x.cfg", "problem"};
    try
    {
        section.at(7).fail("cell_size", "'a' is not a number");
        FAIL() << "no throw";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "x.cfg:7: [problem] cell_size: 'a' is not a number");
    }
    try
    {
        section.fail("map", "missing");
        FAIL() << "no throw";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "x.cfg: [problem] map: missing");
    }
}
