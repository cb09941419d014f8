#pragma once
/// @file XmlStartTag.h
/// @brief Private: the attributes of one XML start tag, read as an XML parser (expat, which
/// VTK uses) reads them, so that a file check sees the values VTK's reader will see.

#include <map>
#include <string>

namespace wvc {

/// @brief The attributes of one XML start tag ("<Name a=\"1\" b='2'>"): white space around
/// '=', either quote, and the character and entity references decoded (&#48;, &#x30;,
/// &amp;, &lt;, &gt;, &quot;, &apos;). A malformed tag has the attributes read before the
/// fault.
class XmlStartTag {
public:
    explicit XmlStartTag(const std::string& text);

    /// Whether the tag has attribute `name`.
    bool has(const std::string& name) const { return values_.count(name) > 0; }
    /// The decoded value of attribute `name` ("" when the tag has none).
    std::string operator[](const std::string& name) const;

private:
    std::map<std::string, std::string> values_;
};

} // namespace wvc
