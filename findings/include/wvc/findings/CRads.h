#pragma once
/// @file CRads.h
/// @brief C-RADS colonic categories from finding sizes (Zalis et al., Radiology 2005):
/// polyps of 6 to 9 mm are C2, 10 mm and over C3, a mass of 30 mm or more C4.

#include "wvc/findings/Finding.h"

#include <optional>
#include <vector>

namespace wvc {

/// @brief The colonic C-RADS categories a reading can reach (C0, an inadequate study, is the
/// reader's call and not suggested here).
enum class CRadsCategory { C1 = 1, C2 = 2, C3 = 3, C4 = 4 };
/// "C1" ... "C4".
const char* cradsName(CRadsCategory category);
/// What the category means, in a few words ("normal colon or benign lesion", ...).
const char* cradsMeaning(CRadsCategory category);

/// The category a finding suggests: for a polyp or a mass, from its size rounded to whole
/// millimetres (as reports give sizes): under 6 mm C1, 6 to 9 mm C2, 10 to 29 mm C3, 30 mm
/// or more C4; an unmeasured polyp or mass suggests nothing yet. Diverticula, other
/// findings and bookmarks suggest nothing.
std::optional<CRadsCategory> suggestedCRads(const Finding& finding);

/// The study's category: the highest of its findings, C3 also for three or more polyps of 6
/// to 9 mm, C1 when none suggests one.
CRadsCategory studyCRads(const std::vector<Finding>& findings);

} // namespace wvc
