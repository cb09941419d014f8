#include "wvc/findings/CRads.h"

#include <algorithm>
#include <cmath>

namespace wvc {

const char* cradsName(CRadsCategory category) {
    switch (category) {
    case CRadsCategory::C1:
        return "C1";
    case CRadsCategory::C2:
        return "C2";
    case CRadsCategory::C3:
        return "C3";
    case CRadsCategory::C4:
        return "C4";
    }
    return "C1";
}

const char* cradsMeaning(CRadsCategory category) {
    switch (category) {
    case CRadsCategory::C1:
        return "normal colon or benign lesion";
    case CRadsCategory::C2:
        return "intermediate polyp or indeterminate finding";
    case CRadsCategory::C3:
        return "polyp, possibly advanced adenoma";
    case CRadsCategory::C4:
        return "colonic mass, likely malignant";
    }
    return "";
}

std::optional<CRadsCategory> suggestedCRads(const Finding& finding) {
    if (finding.type != FindingType::Polyp && finding.type != FindingType::Mass)
        return std::nullopt;
    if (!(finding.sizeMm > 0.0))
        return std::nullopt;
    const double mm = std::round(finding.sizeMm);
    if (mm >= 30.0)
        return CRadsCategory::C4;
    if (mm >= 10.0)
        return CRadsCategory::C3;
    if (mm >= 6.0)
        return CRadsCategory::C2;
    return CRadsCategory::C1;
}

CRadsCategory studyCRads(const std::vector<Finding>& findings) {
    CRadsCategory worst = CRadsCategory::C1;
    int intermediate = 0;
    for (const Finding& f : findings) {
        const std::optional<CRadsCategory> c = suggestedCRads(f);
        if (!c)
            continue;
        if (*c == CRadsCategory::C2)
            ++intermediate;
        worst = std::max(worst, *c);
    }
    if (intermediate >= 3)
        worst = std::max(worst, CRadsCategory::C3);
    return worst;
}

} // namespace wvc
