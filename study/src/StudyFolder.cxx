/// @file StudyFolder.cxx
/// @brief study.json, centerline.csv and the VTK files of a study folder.

#include "wvc/study/StudyFolder.h"

#include "StudyCenterlineCsv.h"
#include "StudyFileChecks.h"
#include "StudyFolderStaging.h"
#include "StudyVtkFiles.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <nlohmann/json.hpp>
#include <vtkDataArray.h>
#include <vtkPointData.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace wvc {

namespace {

using nlohmann::json;

const char* const kDataFiles[] = {"ct.vti",    "lumen.vti",      "distance.vti",
                                  "colon.vtp", "centerline.vtp", "centerline.csv"};
const char* const kTimingKeys[] = {"load", "segment", "distance", "centerline", "surface"};

std::string join(const std::string& dir, const char* name) {
    return dir.empty() || dir.back() == '/' ? dir + name : dir + "/" + name;
}

bool isFile(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

json infoToJson(const StudyInfo& info) {
    json j;
    j["format"] = "wvc-study";
    j["version"] = StudyFolder::kVersion;
    j["dims"] = info.dims;
    j["spacing_mm"] = info.spacingMm;
    j["origin_mm"] = info.originMm;
    j["axes_lps"] = info.axesLps;
    j["centerline_length_mm"] = info.centerlineLengthMm;
    j["camera_count"] = info.cameraCount;
    j["lumen_voxels"] = info.lumenVoxels;
    j["segments"] = info.segments;
    json timings = json::object();
    for (const char* key : kTimingKeys) {
        const auto it = info.timingsS.find(key);
        timings[key] = it == info.timingsS.end() ? 0.0 : it->second;
    }
    for (const auto& [key, value] : info.timingsS)
        timings[key] = value;
    j["timings_s"] = timings;
    j["source"] = info.source;
    j["notes"] = info.notes;
    return j;
}

/// Reads study.json; throws InputError naming the problem.
json readJson(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError("not a study folder: study.json is missing");
    std::ostringstream text;
    text << in.rdbuf();
    json j = json::parse(text.str(), nullptr, false);
    if (j.is_discarded() || !j.is_object())
        throw InputError("study.json is not valid JSON");
    if (!j.contains("format") || j["format"] != "wvc-study")
        throw InputError("study.json is not a wvc study (format is not \"wvc-study\")");
    if (!j.contains("version") || !j["version"].is_number_integer() ||
        j["version"].get<int>() != StudyFolder::kVersion)
        throw InputError("study.json has an unsupported version (this wvc reads version " +
                         std::to_string(StudyFolder::kVersion) + ")");
    return j;
}

template <class T, std::size_t N> std::array<T, N> numbers(const json& j, const char* key) {
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != N)
        throw InputError(std::string("study.json: \"") + key + "\" must be an array of " +
                         std::to_string(N) + " numbers");
    std::array<T, N> out{};
    for (std::size_t n = 0; n < N; ++n) {
        if (!j[key][n].is_number())
            throw InputError(std::string("study.json: \"") + key + "\" must hold numbers");
        out[n] = j[key][n].get<T>();
    }
    return out;
}

template <class T> T number(const json& j, const char* key) {
    if (!j.contains(key) || !j[key].is_number())
        throw InputError(std::string("study.json: \"") + key + "\" is missing or not a number");
    return j[key].get<T>();
}

StudyInfo infoFromJson(const json& j) {
    StudyInfo info;
    info.dims = numbers<int, 3>(j, "dims");
    info.spacingMm = numbers<double, 3>(j, "spacing_mm");
    info.originMm = numbers<double, 3>(j, "origin_mm");
    for (int a = 0; a < 3; ++a)
        if (info.dims[a] < 1 || info.dims[a] > 4096 || !(info.spacingMm[a] > 0))
            throw InputError("study.json: dims or spacing_mm out of range");
    if (j.contains("axes_lps"))
        info.axesLps = numbers<double, 9>(j, "axes_lps");
    info.centerlineLengthMm = number<double>(j, "centerline_length_mm");
    info.cameraCount = number<int>(j, "camera_count");
    info.lumenVoxels = number<long long>(j, "lumen_voxels");
    info.segments = number<int>(j, "segments");
    if (!j.contains("timings_s") || !j["timings_s"].is_object())
        throw InputError("study.json: \"timings_s\" is missing");
    for (const char* key : kTimingKeys)
        info.timingsS[key] = number<double>(j["timings_s"], key);
    if (j.contains("source") && j["source"].is_string())
        info.source = j["source"].get<std::string>();
    if (j.contains("notes") && j["notes"].is_array())
        for (const auto& n : j["notes"])
            if (n.is_string())
                info.notes.push_back(n.get<std::string>());
    return info;
}

void checkVolume(vtkImageData* image, const char* name, int scalarType, const StudyInfo& info) {
    int dims[3];
    image->GetDimensions(dims);
    if (dims[0] != info.dims[0] || dims[1] != info.dims[1] || dims[2] != info.dims[2])
        throw InputError(std::string("study file ") + name + " has dimensions " +
                         std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                         std::to_string(dims[2]) + ", study.json says " +
                         std::to_string(info.dims[0]) + "x" + std::to_string(info.dims[1]) + "x" +
                         std::to_string(info.dims[2]));
    if (image->GetScalarType() != scalarType || image->GetNumberOfScalarComponents() != 1)
        throw InputError(std::string("study file ") + name + " has voxels of type " +
                         image->GetScalarTypeAsString() + ", expected " +
                         (scalarType == VTK_SHORT ? "short" : "unsigned char"));
}

void checkStudyComplete(const Study& s) {
    if (!s.ct || !s.lumen || !s.distance || !s.surface || !s.centerline)
        throw InputError("cannot write an incomplete study (a volume or mesh is missing)");
    int a[3], b[3], c[3];
    s.ct->GetDimensions(a);
    s.lumen->GetDimensions(b);
    s.distance->GetDimensions(c);
    for (int n = 0; n < 3; ++n)
        if (a[n] != b[n] || a[n] != c[n] || a[n] != s.info.dims[n])
            throw InputError("cannot write the study: its volumes are on different grids");
}

} // namespace

void StudyFolder::write(const std::string& dir, const Study& study) {
    checkStudyComplete(study);
    std::vector<std::string> names(std::begin(kDataFiles), std::end(kDataFiles));
    names.push_back("study.json");
    StudyFolderStaging staging(dir, names);
    const auto image = [&](const char* name, vtkImageData* data) {
        staging.write(name, [data](const std::string& p) { StudyVtkFiles::writeImage(p, data); });
    };
    const auto mesh = [&](const char* name, vtkPolyData* data) {
        staging.write(name,
                      [data](const std::string& p) { StudyVtkFiles::writePolyData(p, data); });
    };
    image("ct.vti", study.ct);
    image("lumen.vti", study.lumen);
    image("distance.vti", study.distance);
    mesh("colon.vtp", study.surface);
    mesh("centerline.vtp", study.centerline);
    staging.write("centerline.csv", [&](const std::string& p) {
        writeFileAtomically(p, StudyCenterlineCsv::format(study.path, study.info));
    });
    json j = infoToJson(study.info);
    j["files"] = staging.manifest(); // sizes and CRC-32s, checked when the study is opened
    staging.commit(j.dump(2) + "\n");
}

Study StudyFolder::read(const std::string& dir) {
    Study s;
    const json j = readJson(join(dir, "study.json"));
    s.info = infoFromJson(j);
    for (const char* name : kDataFiles)
        if (!isFile(join(dir, name)))
            throw InputError(std::string("study file ") + name + " is missing");
    StudyFileChecks::verifyAll(dir, j); // before any file is parsed
    s.path = StudyCenterlineCsv::read(join(dir, "centerline.csv"), s.info);
    s.ct = StudyVtkFiles::readImage(join(dir, "ct.vti"));
    checkVolume(s.ct, "ct.vti", VTK_SHORT, s.info);
    s.lumen = StudyVtkFiles::readImage(join(dir, "lumen.vti"));
    checkVolume(s.lumen, "lumen.vti", VTK_UNSIGNED_CHAR, s.info);
    s.distance = StudyVtkFiles::readImage(join(dir, "distance.vti"));
    checkVolume(s.distance, "distance.vti", VTK_UNSIGNED_CHAR, s.info);
    s.surface = StudyVtkFiles::readPolyData(join(dir, "colon.vtp"));
    s.centerline = StudyVtkFiles::readPolyData(join(dir, "centerline.vtp"));
    if (s.centerline->GetNumberOfPoints() != vtkIdType(s.path.size()))
        throw InputError("study files centerline.vtp and centerline.csv disagree (" +
                         std::to_string(s.centerline->GetNumberOfPoints()) + " vs " +
                         std::to_string(s.path.size()) + " points)");
    return s;
}

bool StudyFolder::exists(const std::string& dir) {
    try {
        readJson(join(dir, "study.json"));
    } catch (const Error&) {
        return false;
    }
    for (const char* name : kDataFiles)
        if (!isFile(join(dir, name)))
            return false;
    return true;
}

} // namespace wvc
