#include "wvc/pacs/PacsRecords.h"

#include <algorithm>
#include <cctype>

namespace wvc::pacs {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

/// Whether `word` stands in `text` as a word of its own ("prone", not "pronestatus").
bool hasWord(const std::string& text, const std::string& word) {
    for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
        const bool startOk = at == 0 || !std::isalpha(static_cast<unsigned char>(text[at - 1]));
        const auto after = at + word.size();
        const bool endOk =
            after >= text.size() || !std::isalpha(static_cast<unsigned char>(text[after]));
        if (startOk && endOk)
            return true;
    }
    return false;
}

std::string fromDescription(const std::string& description) {
    const std::string d = lower(description);
    const bool supine = hasWord(d, "supine") || hasWord(d, "sup");
    const bool prone = hasWord(d, "prone") || hasWord(d, "pron");
    if (supine != prone)
        return supine ? "supine" : "prone";
    if (hasWord(d, "decubitus") || hasWord(d, "decub")) {
        if (hasWord(d, "left") || hasWord(d, "lt") || hasWord(d, "l"))
            return "decubitus left";
        if (hasWord(d, "right") || hasWord(d, "rt") || hasWord(d, "r"))
            return "decubitus right";
        return "decubitus";
    }
    return {};
}

std::string fromPosition(std::string position) {
    position.erase(std::remove(position.begin(), position.end(), ' '), position.end());
    if (position == "HFS" || position == "FFS")
        return "supine";
    if (position == "HFP" || position == "FFP")
        return "prone";
    if (position == "HFDL" || position == "FFDL")
        return "decubitus left";
    if (position == "HFDR" || position == "FFDR")
        return "decubitus right";
    return {};
}

} // namespace

std::string patientPositionLabel(const SeriesRecord& series) {
    const std::string said = fromDescription(series.description);
    return said.empty() ? fromPosition(series.patientPosition) : said;
}

} // namespace wvc::pacs
