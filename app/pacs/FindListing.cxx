#include "FindListing.h"

#include <nlohmann/json.hpp>

#include <sstream>

namespace wvc::pacs::app {

namespace {

/// "2024-03-01" for "20240301"; other text as it is.
std::string dateText(const std::string& date) {
    if (date.size() == 8 && date.find_first_not_of("0123456789") == std::string::npos)
        return date.substr(0, 4) + "-" + date.substr(4, 2) + "-" + date.substr(6, 2);
    return date.empty() ? "(no date)" : date;
}

std::string imagesText(int count) {
    if (count < 0)
        return "? images";
    return std::to_string(count) + (count == 1 ? " image" : " images");
}

nlohmann::json seriesJson(const SeriesRecord& s) {
    return {{"seriesInstanceUid", s.seriesUid},
            {"seriesNumber", s.number},
            {"modality", s.modality},
            {"seriesDescription", s.description},
            {"patientPosition", s.patientPosition},
            {"position", patientPositionLabel(s)},
            {"bodyPartExamined", s.bodyPart},
            {"images", s.imageCount < 0 ? nlohmann::json() : nlohmann::json(s.imageCount)}};
}

} // namespace

std::string listingText(const std::vector<StudyRecord>& studies) {
    std::ostringstream out;
    std::size_t seriesCount = 0;
    for (const StudyRecord& st : studies) {
        out << "study " << st.studyUid << "  " << st.patientName << " (" << st.patientId << ")  "
            << dateText(st.date) << "  \"" << st.description << "\"\n";
        for (const SeriesRecord& s : st.series) {
            const std::string position = patientPositionLabel(s);
            out << "  series #" << (s.number.empty() ? "?" : s.number) << "  "
                << (s.modality.empty() ? "?" : s.modality) << "  " << imagesText(s.imageCount)
                << (position.empty() ? "" : "  " + position) << "  \"" << s.description << "\"  "
                << s.seriesUid << "\n";
        }
        seriesCount += st.series.size();
    }
    out << seriesCount << (seriesCount == 1 ? " series in " : " series in ") << studies.size()
        << (studies.size() == 1 ? " study" : " studies") << "\n";
    return out.str();
}

std::string listingJson(const std::vector<StudyRecord>& studies) {
    nlohmann::json all = nlohmann::json::array();
    for (const StudyRecord& st : studies) {
        nlohmann::json series = nlohmann::json::array();
        for (const SeriesRecord& s : st.series)
            series.push_back(seriesJson(s));
        all.push_back({{"studyInstanceUid", st.studyUid},
                       {"patientName", st.patientName},
                       {"patientId", st.patientId},
                       {"studyDate", st.date},
                       {"studyTime", st.time},
                       {"studyDescription", st.description},
                       {"accessionNumber", st.accession},
                       {"series", series}});
    }
    return all.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

} // namespace wvc::pacs::app
