#ifndef TERRAPLAN_MAPS_TEXT_ESCAPE_H
#define TERRAPLAN_MAPS_TEXT_ESCAPE_H

#include <cstdint>
#include <string>

namespace terraplan
{
    namespace maps
    {
        /** \brief \e text made safe to echo in a one-line message: control bytes (NUL, ESC, a
            line break, ...) and bytes that are not valid UTF-8 become \\xHH (\\t, \\r, \\n
            spelt so), a backslash stays a backslash; printable ASCII and valid UTF-8 (but
            not the C1 controls U+0080..U+009F) are kept. The one escaper of the text formats
            terraplan echoes: benchmark configs, legends, command-line points. A NUL would
            otherwise cut the message short (std::exception::what() is a C string). */
        inline std::string escapeText(const std::string &text)
        {
            static const char *HEX = "0123456789abcdef";
            std::string out;
            out.reserve(text.size());
            auto hex = [&](unsigned char c)
            {
                out += "\\x";
                out += HEX[c >> 4];
                out += HEX[c & 15];
            };
            for (std::size_t i = 0; i < text.size(); ++i)
            {
                const auto c = static_cast<unsigned char>(text[i]);
                if (c >= 0x20 && c < 0x7f)
                    out += static_cast<char>(c);
                else if (c == '\t')
                    out += "\\t";
                else if (c == '\r')
                    out += "\\r";
                else if (c == '\n')
                    out += "\\n";
                else if (c < 0x80)
                    hex(c);  // other C0 controls and DEL
                else
                {
                    // A UTF-8 sequence: lead byte, then 1-3 continuation bytes 10xxxxxx; shortest
                    // form only (no overlong encodings), no surrogates, at most U+10FFFF.
                    const std::size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                                          : c >= 0xe0 && c <= 0xef ? 3
                                          : c >= 0xf0 && c <= 0xf4 ? 4
                                                                   : 0;
                    std::uint32_t cp = n == 2 ? (c & 0x1fu) : n == 3 ? (c & 0x0fu) : (c & 0x07u);
                    bool valid = n != 0 && i + n <= text.size();
                    for (std::size_t k = 1; valid && k < n; ++k)
                    {
                        const auto cc = static_cast<unsigned char>(text[i + k]);
                        valid = (cc & 0xc0) == 0x80;
                        cp = (cp << 6) | (cc & 0x3fu);
                    }
                    valid = valid && !(n == 3 && cp < 0x800) && !(n == 4 && (cp < 0x10000 || cp > 0x10ffff)) &&
                            !(cp >= 0xd800 && cp <= 0xdfff) && !(cp >= 0x80 && cp <= 0x9f);
                    if (!valid)
                        hex(c);
                    else
                    {
                        out.append(text, i, n);
                        i += n - 1;
                    }
                }
            }
            return out;
        }
    }  // namespace maps
}  // namespace terraplan

#endif
