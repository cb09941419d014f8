/// @file Corrections.cxx
/// @brief corrections.json: {"format": "wvc-corrections", "version": 1, "include": [ids],
/// "exclude": [ids], "waypoints_mm": [[x, y, z], ...]}.

#include "wvc/corrections/Corrections.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace wvc {

namespace {

using json = nlohmann::json;

std::vector<int> ids(const json& j, const char* key, const std::string& path) {
    std::vector<int> out;
    if (!j.contains(key))
        return out;
    if (!j[key].is_array())
        throw InputError(path + ": \"" + key + "\" must be an array of region ids");
    for (const auto& id : j[key]) {
        if (!id.is_number_integer() || id.get<long long>() < 1 || id.get<long long>() > 65535)
            throw InputError(path + ": \"" + key + "\" holds something that is not a region id");
        out.push_back(id.get<int>());
    }
    return out;
}

} // namespace

std::string CorrectionsFile::pathIn(const std::string& studyDir) {
    return studyDir + "/corrections.json";
}

Corrections CorrectionsFile::read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError("cannot read the corrections file " + path);
    std::ostringstream text;
    text << in.rdbuf();
    const json j = json::parse(text.str(), nullptr, false);
    if (j.is_discarded() || !j.is_object())
        throw InputError(path + " is not valid JSON");
    if (j.value("format", std::string()) != "wvc-corrections")
        throw InputError(path + " is not a wvc corrections file (format is not "
                                "\"wvc-corrections\")");
    if (!j.contains("version") || !j["version"].is_number_integer() ||
        j["version"].get<int>() != kVersion)
        throw InputError(path + " has an unsupported version (this wvc reads version " +
                         std::to_string(kVersion) + ")");
    Corrections c;
    c.include = ids(j, "include", path);
    c.exclude = ids(j, "exclude", path);
    if (j.contains("waypoints_mm")) {
        if (!j["waypoints_mm"].is_array())
            throw InputError(path + ": \"waypoints_mm\" must be an array of [x, y, z]");
        for (const auto& p : j["waypoints_mm"]) {
            if (!p.is_array() || p.size() != 3)
                throw InputError(path + ": a waypoint is not [x, y, z]");
            std::array<double, 3> mm{};
            for (int a = 0; a < 3; ++a) {
                if (!p[size_t(a)].is_number() || !std::isfinite(p[size_t(a)].get<double>()))
                    throw InputError(path + ": a waypoint coordinate is not a number");
                mm[size_t(a)] = p[size_t(a)].get<double>();
            }
            c.waypointsMm.push_back(mm);
        }
    }
    return c;
}

std::string CorrectionsFile::format(const Corrections& c) {
    json j;
    j["format"] = "wvc-corrections";
    j["version"] = kVersion;
    j["include"] = c.include;
    j["exclude"] = c.exclude;
    j["waypoints_mm"] = c.waypointsMm;
    return j.dump(2) + "\n";
}

void CorrectionsFile::write(const std::string& path, const Corrections& c) {
    writeFileAtomically(path, format(c));
}

} // namespace wvc
