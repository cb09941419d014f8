#pragma once
/// @file FindListing.h
/// @brief What `wvc-pacs find` prints: a plain listing or JSON.

#include "wvc/pacs/PacsRecords.h"

#include <string>
#include <vector>

namespace wvc::pacs::app {

/// One line per study (UID, patient, ID, date, description) and one per series (number,
/// modality, image count, supine/prone, description, UID), then a count line.
std::string listingText(const std::vector<StudyRecord>& studies);
/// The same as a JSON array of studies, each with its "series".
std::string listingJson(const std::vector<StudyRecord>& studies);

} // namespace wvc::pacs::app
