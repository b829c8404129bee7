#include "apps/IniFile.h"

#include <terraplan/maps/TextEscape.h>

#include <sstream>
#include <stdexcept>

namespace
{
    using terraplan::apps::echoedText;
    using terraplan::maps::escapeText;

    std::string trim(const std::string &s)
    {
        const auto a = s.find_first_not_of(" \t\r");
        if (a == std::string::npos)
            return "";
        return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
    }

    /** A config is text: a control byte (a NUL, an ESC) is refused before it can reach a key, a
        value or a planner parameter, and shown escaped. */
    void refuseControlBytes(const std::string &line, const std::string &where)
    {
        for (char ch : line)
            if ((static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\r') || ch == 0x7f)
                throw std::invalid_argument(where + "control byte " + escapeText(std::string(1, ch)) + " in " +
                                            echoedText(line) + " (a config is text)");
    }

    /** "[NAME]" (\e line trimmed, starting with '['): a new section, unless NAME is taken. */
    void addSection(std::vector<terraplan::apps::IniSection> &sections, const std::string &line,
                    const std::string &where)
    {
        if (line.back() != ']' || line.size() < 3)
            throw std::invalid_argument(where + echoedText(line) + " is not a [section]");
        const std::string name = trim(line.substr(1, line.size() - 2));
        for (const auto &s : sections)
            if (s.name == name)
                throw std::invalid_argument(where + "section [" + escapeText(name) + "] appears twice");
        sections.push_back({name, {}});
    }

    /** "KEY = VALUE" (\e line trimmed) into the last section. */
    void addKey(std::vector<terraplan::apps::IniSection> &sections, const std::string &line, int lineNo,
                const std::string &where, const std::set<std::string> &repeatable)
    {
        const auto eq = line.find('=');
        if (eq == std::string::npos)
            throw std::invalid_argument(where + echoedText(line) + " is not key = value");
        if (sections.empty())
            throw std::invalid_argument(where + echoedText(line) + " is outside any [section]");
        const std::string key = trim(line.substr(0, eq));
        if (key.empty())
            throw std::invalid_argument(where + "empty key");
        auto &section = sections.back();
        if (!repeatable.count(section.name))
            for (const auto &kv : section.keys)
                if (kv.name == key)
                    throw std::invalid_argument(where + "key " + echoedText(key) + " appears twice in [" +
                                                escapeText(section.name) + "]");
        section.keys.push_back({key, trim(line.substr(eq + 1)), lineNo});
    }
}  // namespace

std::vector<terraplan::apps::IniSection> terraplan::apps::parseIni(const std::string &text, const std::string &path,
                                                                   const std::set<std::string> &repeatable)
{
    // A UTF-8 byte-order mark (an editor's, on Windows) is not part of the first line.
    static const std::string BOM = "\xEF\xBB\xBF";
    std::istringstream in(text.compare(0, BOM.size(), BOM) == 0 ? text.substr(BOM.size()) : text);
    std::vector<IniSection> sections;
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo)
    {
        const std::string where = path + ":" + std::to_string(lineNo) + ": ";
        refuseControlBytes(line, where);
        const auto comment = line.find_first_of("#;");
        line = trim(comment == std::string::npos ? line : line.substr(0, comment));
        if (line.empty())
            continue;
        if (line.front() == '[')
            addSection(sections, line, where);
        else
            addKey(sections, line, lineNo, where, repeatable);
    }
    return sections;
}

std::string terraplan::apps::echoedText(const std::string &text)
{
    return "'" + escapeText(text) + "'";
}

void terraplan::apps::IniPlace::fail(const std::string &key, const std::string &problem) const
{
    throw std::invalid_argument(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": [" +
                                escapeText(section) + "] " + escapeText(key) + ": " + problem);
}
