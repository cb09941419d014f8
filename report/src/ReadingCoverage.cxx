#include "wvc/report/ReadingCoverage.h"

#include "wvc/core/Error.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace wvc {

std::optional<ReadingCoverage> ReadingCoverage::read(const std::string& studyDir) {
    const std::string path =
        studyDir + (studyDir.empty() || studyDir.back() == '/' ? "" : "/") + "reading.json";
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.value("format", "") != "wvc-reading")
        throw InputError(path + " is not a wvc reading (format \"wvc-reading\")");
    const auto fraction = [&](const char* key) {
        if (!j.contains(key))
            return 0.0;
        if (!j[key].is_number() || j[key].get<double>() < 0.0 || j[key].get<double>() > 1.0)
            throw InputError(path + ": \"" + key + "\" must be a fraction from 0 to 1");
        return j[key].get<double>();
    };
    if (!j.contains("seen"))
        throw InputError(path + ": \"seen\" is missing");
    ReadingCoverage c;
    c.seen = fraction("seen");
    c.forward = fraction("seen_forward");
    c.backward = fraction("seen_backward");
    c.both = fraction("seen_both");
    if (j.contains("surface_area_mm2") && j["surface_area_mm2"].is_number())
        c.wallAreaMm2 = j["surface_area_mm2"].get<double>();
    if (j.contains("updated") && j["updated"].is_string())
        c.updated = j["updated"].get<std::string>();
    return c;
}

} // namespace wvc
