#ifndef TERRAPLAN_APPS_INI_FILE_H
#define TERRAPLAN_APPS_INI_FILE_H

#include <set>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief One "key = value" line of an INI file. */
        struct IniKey
        {
            std::string name;   ///< trimmed, never empty
            std::string value;  ///< trimmed, may be empty ("rrtconnect=")
            int line{0};        ///< 1-based line number, for messages
        };

        /** \brief One [section] of an INI file: its keys in file order. A section may be empty,
            which is meaningful (a [planner.NAME] with default parameters). */
        struct IniSection
        {
            std::string name;  ///< trimmed text between the brackets
            std::vector<IniKey> keys;
        };

        /** \brief Parse INI text as OMPL.app's benchmark configs write it: "[section]" lines,
            "key = value" lines, '#' or ';' starting a comment anywhere on a line, blank lines,
            "\r\n" or "\n" line ends. \e path only names the text in messages.

            Refused with std::invalid_argument "PATH:LINE: ..." (text echoed quoted and escaped):
            a control byte (other than tab and CR), a line that is neither a section nor key =
            value, a key before any section, an empty key, a section that appears
            twice, a key that appears twice in one section unless that section's name is in
            \e repeatable (OMPL.app's [planner] names a planner once per instance).

            Hand-written rather than Boost.PropertyTree's reader, which drops empty sections. */
        std::vector<IniSection> parseIni(const std::string &text, const std::string &path,
                                         const std::set<std::string> &repeatable = {});

        /** \brief Text of a config as echoed in a message: quoted, control bytes escaped. */
        std::string echoedText(const std::string &text);

        /** \brief A place in an INI file, for messages about what is found there. */
        struct IniPlace
        {
            std::string file;
            std::string section;
            int line{0};  ///< of the key in hand, 0 if none

            /** \brief Throws std::invalid_argument "FILE:LINE: [SECTION] KEY: PROBLEM" (no LINE if
                0), the section and key escaped; \e problem escapes what it echoes itself. */
            [[noreturn]] void fail(const std::string &key, const std::string &problem) const;

            /** \brief The same section at \e line. */
            IniPlace at(int keyLine) const { return {file, section, keyLine}; }
            /** \brief The same section at \e key's line. */
            IniPlace at(const IniKey &key) const { return at(key.line); }
        };
    }  // namespace apps
}  // namespace terraplan

#endif
