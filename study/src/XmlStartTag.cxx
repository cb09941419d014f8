#include "XmlStartTag.h"

#include <cctype>
#include <cstdlib>

namespace wvc {

namespace {

bool isSpace(char ch) {
    return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r';
}

bool isNameChar(char ch) {
    return !isSpace(ch) && ch != '=' && ch != '>' && ch != '/' && ch != '<' && ch != '"' &&
           ch != '\'';
}

/// Appends code point `c` to `out` in UTF-8.
void appendUtf8(std::string& out, unsigned long c) {
    if (c < 0x80) {
        out += char(c);
    } else if (c < 0x800) {
        out += char(0xc0 | (c >> 6));
        out += char(0x80 | (c & 0x3f));
    } else if (c < 0x10000) {
        out += char(0xe0 | (c >> 12));
        out += char(0x80 | ((c >> 6) & 0x3f));
        out += char(0x80 | (c & 0x3f));
    } else {
        out += char(0xf0 | ((c >> 18) & 0x07));
        out += char(0x80 | ((c >> 12) & 0x3f));
        out += char(0x80 | ((c >> 6) & 0x3f));
        out += char(0x80 | (c & 0x3f));
    }
}

/// The value text with its references decoded; an unknown reference stays as written.
std::string decoded(const std::string& raw) {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        const auto end = raw[i] == '&' ? raw.find(';', i) : std::string::npos;
        if (end == std::string::npos) {
            out += raw[i];
            continue;
        }
        const std::string ref = raw.substr(i + 1, end - i - 1);
        static const std::pair<const char*, char> kNamed[] = {
            {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
        bool known = false;
        for (const auto& [refName, ch] : kNamed)
            if (ref == refName) {
                out += ch;
                known = true;
            }
        if (!known && ref.size() > 1 && ref[0] == '#') {
            const bool hex = ref[1] == 'x';
            appendUtf8(out, std::strtoul(ref.c_str() + (hex ? 2 : 1), nullptr, hex ? 16 : 10));
            known = true;
        }
        if (!known)
            out += raw.substr(i, end - i + 1);
        i = end;
    }
    return out;
}

} // namespace

XmlStartTag::XmlStartTag(const std::string& text) {
    std::size_t i = text.empty() || text[0] != '<' ? 0 : 1;
    while (i < text.size() && isNameChar(text[i]))
        ++i; // the element name
    for (;;) {
        while (i < text.size() && isSpace(text[i]))
            ++i;
        const std::size_t nameAt = i;
        while (i < text.size() && isNameChar(text[i]))
            ++i;
        if (i == nameAt)
            return; // '>', '/>' or a fault
        const std::string name = text.substr(nameAt, i - nameAt);
        while (i < text.size() && isSpace(text[i]))
            ++i;
        if (i >= text.size() || text[i] != '=')
            return;
        ++i;
        while (i < text.size() && isSpace(text[i]))
            ++i;
        if (i >= text.size() || (text[i] != '"' && text[i] != '\''))
            return;
        const auto close = text.find(text[i], i + 1);
        if (close == std::string::npos)
            return;
        values_.emplace(name, decoded(text.substr(i + 1, close - i - 1)));
        i = close + 1;
    }
}

std::string XmlStartTag::operator[](const std::string& name) const {
    const auto it = values_.find(name);
    return it == values_.end() ? std::string() : it->second;
}

} // namespace wvc
