#include "wvc/findings/Finding.h"

#include <cmath>
#include <ctime>

namespace wvc {

namespace {
const char* const kTypeNames[kFindingTypeCount] = {"polyp", "mass", "diverticulum", "other",
                                                   "bookmark"};
const char* const kSegmentNames[kColonSegmentCount] = {"rectum",     "sigmoid",   "descending",
                                                       "transverse", "ascending", "cecum"};
} // namespace

const char* findingTypeName(FindingType type) {
    return kTypeNames[static_cast<int>(type)];
}

std::optional<FindingType> parseFindingType(const std::string& name) {
    for (int i = 0; i < kFindingTypeCount; ++i)
        if (name == kTypeNames[i])
            return static_cast<FindingType>(i);
    return std::nullopt;
}

const char* colonSegmentName(ColonSegment segment) {
    return kSegmentNames[static_cast<int>(segment)];
}

std::optional<ColonSegment> parseColonSegment(const std::string& name) {
    for (int i = 0; i < kColonSegmentCount; ++i)
        if (name == kSegmentNames[i])
            return static_cast<ColonSegment>(i);
    return std::nullopt;
}

double Ruler::lengthMm() const {
    const double dx = aMm[0] - bMm[0], dy = aMm[1] - bMm[1], dz = aMm[2] - bMm[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

bool Finding::operator==(const Finding& o) const {
    return id == o.id && type == o.type && positionMm == o.positionMm && sizeMm == o.sizeMm &&
           segment == o.segment && segmentEdited == o.segmentEdited && note == o.note &&
           camera == o.camera && ruler == o.ruler && source == o.source && created == o.created;
}

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return text;
}

} // namespace wvc
