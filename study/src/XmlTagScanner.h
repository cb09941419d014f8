#pragma once
/// @file XmlTagScanner.h
/// @brief Private: the start tags of a large XML file found in one streamed pass, in bounded
/// memory, so that a check can look at every array of a file of any size.

#include <cstdint>
#include <string>
#include <vector>

namespace wvc {

/// @brief One start tag found by scanXmlStartTags.
struct ScannedXmlTag {
    std::string name;  ///< the element name ("DataArray")
    std::string text;  ///< the whole tag, '<' to '>'
    std::uint64_t end; ///< the file offset just past its '>'
};

/// The start tags named in `names` in the file at `path`, in file order, up to and including
/// the first one named `last` (the scan stops there: what follows is not XML). Comments,
/// CDATA sections and '>' inside quoted values are skipped as an XML parser skips them.
/// Throws InputError ("NAME has ...") on a tag longer than 64 KiB, a document type
/// declaration (<!DOCTYPE ...>: its entities could give attribute values this scan does not
/// see), or a file that cannot be read.
std::vector<ScannedXmlTag> scanXmlStartTags(const std::string& path, const std::string& name,
                                            const std::vector<std::string>& names,
                                            const std::string& last);

} // namespace wvc
