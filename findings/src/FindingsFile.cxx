#include "wvc/findings/FindingsFile.h"

#include "wvc/core/Error.h"
#include "wvc/findings/CRads.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace wvc {

namespace {

using nlohmann::json;

/// True for a whole number of at most nine digits (ids, indices, counts, with room for one
/// more): anything beyond would not fit an int, or overflow the next id.
bool isInt(const json& v) {
    constexpr long long kLargest = 999'999'999;
    if (v.is_number_unsigned())
        return v.get<unsigned long long>() <= static_cast<unsigned long long>(kLargest);
    return v.is_number_integer() && v.get<long long>() >= -kLargest &&
           v.get<long long>() <= kLargest;
}

json cameraToJson(const FindingCamera& c) {
    const NavigationState& s = c.state;
    return {{"camera_index", s.cameraIndex},
            {"direction", int(s.direction)},
            {"flipped", s.flipped},
            {"yaw_deg", s.yawDeg},
            {"pitch_deg", s.pitchDeg},
            {"view_angle_deg", s.viewAngleDeg},
            {"eye_mm", c.eyeMm},
            {"focal_mm", c.focalMm},
            {"up", c.up}};
}

json findingToJson(const Finding& f) {
    json j;
    j["id"] = f.id;
    j["type"] = findingTypeName(f.type);
    j["position_mm"] = f.positionMm;
    j["size_mm"] = f.sizeMm;
    j["segment"] = colonSegmentName(f.segment);
    j["segment_edited"] = f.segmentEdited;
    const auto crads = suggestedCRads(f);
    j["c_rads"] = crads ? json(cradsName(*crads)) : json(nullptr);
    j["note"] = f.note;
    j["camera"] = f.camera ? cameraToJson(*f.camera) : json(nullptr);
    j["ruler_mm"] = f.ruler ? json::array({f.ruler->aMm, f.ruler->bMm}) : json(nullptr);
    j["source"] = f.source;
    j["created"] = f.created;
    return j;
}

/// @brief Reads fields of one JSON object, throwing InputError that names the file, the
/// finding and the field.
class FieldReader {
public:
    FieldReader(const json& object, std::string where) : j_(object), where_(std::move(where)) {}

    [[noreturn]] void fail(const std::string& what) const { throw InputError(where_ + what); }
    bool has(const char* key) const { return j_.contains(key) && !j_[key].is_null(); }
    double number(const char* key) const {
        if (!j_.contains(key) || !j_[key].is_number() || !std::isfinite(j_[key].get<double>()))
            fail(std::string(": \"") + key + "\" must be a number");
        return j_[key].get<double>();
    }
    int integer(const char* key) const {
        if (!j_.contains(key) || !isInt(j_[key]))
            fail(std::string(": \"") + key + "\" must be a whole number");
        return j_[key].get<int>();
    }
    bool boolean(const char* key, bool fallback) const {
        if (!has(key))
            return fallback;
        if (!j_[key].is_boolean())
            fail(std::string(": \"") + key + "\" must be true or false");
        return j_[key].get<bool>();
    }
    std::string text(const char* key, std::size_t maxBytes = 1024) const {
        if (!has(key))
            return {};
        if (!j_[key].is_string() || j_[key].get<std::string>().size() > maxBytes)
            fail(std::string(": \"") + key + "\" must be a string of at most " +
                 std::to_string(maxBytes) + " bytes");
        return j_[key].get<std::string>();
    }
    std::array<double, 3> point(const json& v, const char* key) const {
        if (!v.is_array() || v.size() != 3)
            fail(std::string(": \"") + key + "\" must be three numbers");
        std::array<double, 3> p{};
        for (int a = 0; a < 3; ++a) {
            if (!v[a].is_number() || !std::isfinite(v[a].get<double>()))
                fail(std::string(": \"") + key + "\" must be three numbers");
            p[a] = v[a].get<double>();
        }
        return p;
    }
    std::array<double, 3> point(const char* key) const {
        if (!j_.contains(key))
            fail(std::string(": \"") + key + "\" is missing");
        return point(j_[key], key);
    }
    const json& at(const char* key) const { return j_[key]; }

private:
    const json& j_;
    std::string where_;
};

FindingCamera cameraFromJson(const json& j, const std::string& where) {
    if (!j.is_object())
        throw InputError(where + ": \"camera\" must be an object or null");
    const FieldReader r(j, where + " camera");
    FindingCamera c;
    c.state.cameraIndex = r.integer("camera_index");
    const int direction = r.integer("direction");
    if (direction != 1 && direction != -1)
        r.fail(": \"direction\" must be 1 or -1");
    c.state.direction = static_cast<std::int8_t>(direction);
    c.state.flipped = r.boolean("flipped", false);
    c.state.yawDeg = static_cast<float>(r.number("yaw_deg"));
    c.state.pitchDeg = static_cast<float>(r.number("pitch_deg"));
    c.state.viewAngleDeg = static_cast<float>(r.number("view_angle_deg"));
    c.eyeMm = r.point("eye_mm");
    c.focalMm = r.point("focal_mm");
    c.up = r.point("up");
    return c;
}

Finding findingFromJson(const json& j, const std::string& name, std::size_t index) {
    const std::string where = name + ": finding " + std::to_string(index + 1);
    if (!j.is_object())
        throw InputError(where + " is not an object");
    const FieldReader r(j, where);
    Finding f;
    f.id = r.integer("id");
    if (f.id < 1)
        r.fail(": \"id\" must be 1 or more");
    const auto type = parseFindingType(r.text("type"));
    if (!type)
        r.fail(": \"type\" must be polyp, mass, diverticulum, other or bookmark");
    f.type = *type;
    f.positionMm = r.point("position_mm");
    f.sizeMm = r.has("size_mm") ? r.number("size_mm") : 0.0;
    if (f.sizeMm < 0.0 || f.sizeMm > 1000.0)
        r.fail(": \"size_mm\" must be from 0 to 1000");
    const auto segment = parseColonSegment(r.text("segment"));
    if (!segment)
        r.fail(": \"segment\" must be rectum, sigmoid, descending, transverse, ascending or "
               "cecum");
    f.segment = *segment;
    f.segmentEdited = r.boolean("segment_edited", false);
    f.note = r.text("note", FindingsFile::kMaxNoteBytes);
    if (r.has("camera"))
        f.camera = cameraFromJson(r.at("camera"), where);
    if (r.has("ruler_mm")) {
        const json& ends = r.at("ruler_mm");
        if (!ends.is_array() || ends.size() != 2)
            r.fail(": \"ruler_mm\" must be two points or null");
        f.ruler = Ruler{r.point(ends[0], "ruler_mm"), r.point(ends[1], "ruler_mm")};
    }
    f.source = r.text("source");
    f.created = r.text("created");
    return f;
}

} // namespace

std::string FindingsFile::format(const FindingsDocument& document) {
    json j;
    j["format"] = "wvc-findings";
    j["version"] = kVersion;
    j["next_id"] = document.nextId;
    j["study_c_rads"] = cradsName(studyCRads(document.findings));
    json list = json::array();
    for (const Finding& f : document.findings)
        list.push_back(findingToJson(f));
    j["findings"] = list;
    return j.dump(2) + "\n";
}

FindingsDocument FindingsFile::parse(const std::string& text, const std::string& name) {
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object())
        throw InputError(name + " is not valid JSON");
    if (!j.contains("format") || j["format"] != "wvc-findings")
        throw InputError(name + " is not a wvc findings file (format is not \"wvc-findings\")");
    if (!j.contains("version") || j["version"] != kVersion)
        throw InputError(name + " has an unsupported version (this wvc reads version " +
                         std::to_string(kVersion) + ")");
    if (!j.contains("findings") || !j["findings"].is_array())
        throw InputError(name + ": \"findings\" must be a list");
    if (j["findings"].size() > kMaxFindings)
        throw InputError(name + " holds more than " + std::to_string(kMaxFindings) + " findings");
    FindingsDocument doc;
    std::set<int> ids;
    int maxId = 0;
    for (std::size_t i = 0; i < j["findings"].size(); ++i) {
        Finding f = findingFromJson(j["findings"][i], name, i);
        if (!ids.insert(f.id).second)
            throw InputError(name + ": id " + std::to_string(f.id) + " is used twice");
        maxId = std::max(maxId, f.id);
        doc.findings.push_back(std::move(f));
    }
    int next = 1;
    if (j.contains("next_id")) {
        if (!isInt(j["next_id"]))
            throw InputError(name + ": \"next_id\" must be a whole number");
        next = j["next_id"].get<int>();
    }
    doc.nextId = std::max(next, maxId + 1);
    return doc;
}

} // namespace wvc
