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
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/stat.h>
#include <type_traits>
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

/// study.json "dicom": the source's identifiers, only for a study prepared from DICOM.
const std::pair<const char*, std::string DicomSource::*> kDicomKeys[] = {
    {"patient_name", &DicomSource::patientName},
    {"patient_id", &DicomSource::patientId},
    {"patient_birth_date", &DicomSource::patientBirthDate},
    {"patient_sex", &DicomSource::patientSex},
    {"study_instance_uid", &DicomSource::studyInstanceUid},
    {"study_id", &DicomSource::studyId},
    {"study_date", &DicomSource::studyDate},
    {"study_time", &DicomSource::studyTime},
    {"study_description", &DicomSource::studyDescription},
    {"accession_number", &DicomSource::accessionNumber},
    {"referring_physician", &DicomSource::referringPhysician},
    {"series_instance_uid", &DicomSource::seriesInstanceUid},
    {"series_number", &DicomSource::seriesNumber},
    {"frame_of_reference_uid", &DicomSource::frameOfReferenceUid},
    {"institution_name", &DicomSource::institutionName}};

json dicomToJson(const DicomSource& d) {
    json j = json::object();
    for (const auto& [key, field] : kDicomKeys)
        j[key] = d.*field;
    return j;
}

DicomSource dicomFromJson(const json& j) {
    DicomSource d;
    if (!j.is_object())
        return d;
    for (const auto& [key, field] : kDicomKeys)
        if (j.contains(key) && j[key].is_string())
            d.*field = j[key].get<std::string>();
    return d;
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
    j["path_lumen_coverage"] = info.pathLumenCoverage;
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
    json regions = json::array();
    for (const StudyRegion& r : info.regions)
        regions.push_back({{"id", r.id},
                           {"kind", r.kind},
                           {"kept", r.kept},
                           {"volume_ml", r.volumeMl},
                           {"centre_mm", r.centreMm}});
    j["regions"] = regions;
    json bridges = json::array();
    for (const StudyBridge& b : info.bridges)
        bridges.push_back({{"length_mm", b.lengthMm},
                           {"crossed", b.crossed},
                           {"from_mm", b.fromMm},
                           {"to_mm", b.toMm}});
    j["bridges"] = bridges;
    if (info.dicom.present())
        j["dicom"] = dicomToJson(info.dicom);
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

/// `v` as a T, or false: for an integral T only a whole number within T's range (a float
/// beyond it would not convert: undefined behaviour, fuzz_study_folder found it).
template <class T> bool asNumber(const json& v, T& out) {
    if constexpr (std::is_integral_v<T>) {
        if (v.is_number_unsigned()) {
            if (v.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<T>::max()))
                return false;
        } else if (!v.is_number_integer() ||
                   v.get<std::int64_t>() < std::int64_t(std::numeric_limits<T>::min()) ||
                   v.get<std::int64_t>() > std::int64_t(std::numeric_limits<T>::max()))
            return false;
    } else if (!v.is_number())
        return false;
    out = v.get<T>();
    return true;
}

template <class T, std::size_t N> std::array<T, N> numbers(const json& j, const char* key) {
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != N)
        throw InputError(std::string("study.json: \"") + key + "\" must be an array of " +
                         std::to_string(N) + " numbers");
    std::array<T, N> out{};
    for (std::size_t n = 0; n < N; ++n)
        if (!asNumber(j[key][n], out[n]))
            throw InputError(std::string("study.json: \"") + key + "\" must hold " +
                             (std::is_integral_v<T> ? "whole numbers in range" : "numbers"));
    return out;
}

template <class T> T number(const json& j, const char* key) {
    T out{};
    if (!j.contains(key) || !asNumber(j[key], out))
        throw InputError(std::string("study.json: \"") + key + "\" is missing or not a " +
                         (std::is_integral_v<T> ? "whole number in range" : "number"));
    return out;
}

/// The optional "regions" and "bridges" of study.json (studies before them have neither).
void regionsFromJson(const json& j, StudyInfo& info) {
    if (j.contains("regions") && j["regions"].is_array())
        for (const auto& r : j["regions"]) {
            if (!r.is_object())
                throw InputError("study.json: a \"regions\" entry is not an object");
            StudyRegion region;
            region.id = number<int>(r, "id");
            if (region.id < 1 || region.id > 65535)
                throw InputError("study.json: a region id is out of range");
            region.kind = r.value("kind", std::string());
            region.kept = r.value("kept", false);
            region.volumeMl = number<double>(r, "volume_ml");
            region.centreMm = numbers<double, 3>(r, "centre_mm");
            info.regions.push_back(region);
        }
    if (j.contains("bridges") && j["bridges"].is_array())
        for (const auto& b : j["bridges"]) {
            if (!b.is_object())
                throw InputError("study.json: a \"bridges\" entry is not an object");
            StudyBridge bridge;
            bridge.lengthMm = number<double>(b, "length_mm");
            bridge.crossed = b.value("crossed", std::string());
            bridge.fromMm = numbers<double, 3>(b, "from_mm");
            bridge.toMm = numbers<double, 3>(b, "to_mm");
            info.bridges.push_back(bridge);
        }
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
    if (j.contains("path_lumen_coverage") && j["path_lumen_coverage"].is_number())
        info.pathLumenCoverage = j["path_lumen_coverage"].get<double>();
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
    regionsFromJson(j, info);
    if (j.contains("dicom"))
        info.dicom = dicomFromJson(j["dicom"]);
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

/// Optional volumes: written when present, an old copy removed when absent.
const char* const kRegionsFile = "regions.vti";
const char* const kPreparedLumenFile = "lumen_prepared.vti";

void writeOptionalImage(const std::string& path, vtkImageData* image) {
    if (image)
        StudyVtkFiles::writeImage(path, image);
    else if (::unlink(path.c_str()) != 0 && errno != ENOENT)
        throw IoError("cannot remove " + path + ": " + std::strerror(errno));
}

vtkSmartPointer<vtkImageData> readOptionalImage(const std::string& path, int scalarType,
                                                const StudyInfo& info) {
    if (!isFile(path))
        return nullptr;
    vtkSmartPointer<vtkImageData> image = StudyVtkFiles::readImage(path);
    const std::string name = path.substr(path.find_last_of('/') + 1);
    checkVolume(image, name.c_str(), scalarType, info);
    return image;
}

/// Every study file, or (withCt false) those a correction changes: ct.vti and regions.vti
/// stay as they are on disk.
void writeFiles(const std::string& dir, const Study& study, bool withCt) {
    checkStudyComplete(study);
    std::vector<std::string> names(std::begin(kDataFiles), std::end(kDataFiles));
    names.push_back(kRegionsFile);
    names.push_back(kPreparedLumenFile);
    names.push_back("study.json");
    StudyFolderStaging staging(dir, names);
    const auto image = [&](const char* name, vtkImageData* data) {
        staging.write(name, [data](const std::string& p) { StudyVtkFiles::writeImage(p, data); });
    };
    const auto mesh = [&](const char* name, vtkPolyData* data) {
        staging.write(name,
                      [data](const std::string& p) { StudyVtkFiles::writePolyData(p, data); });
    };
    if (withCt)
        image("ct.vti", study.ct);
    image("lumen.vti", study.lumen);
    image("distance.vti", study.distance);
    mesh("colon.vtp", study.surface);
    mesh("centerline.vtp", study.centerline);
    staging.write("centerline.csv", [&](const std::string& p) {
        writeFileAtomically(p, StudyCenterlineCsv::format(study.path, study.info));
    });
    if (withCt && study.regions)
        image(kRegionsFile, study.regions);
    if (study.preparedLumen)
        image(kPreparedLumenFile, study.preparedLumen);
    json j = infoToJson(study.info);
    json files = staging.manifest(); // sizes and CRC-32s, checked when the study is opened
    if (!withCt)                     // the files a correction leaves as they are keep their entries
        for (const char* name : {"ct.vti", kRegionsFile})
            if (isFile(join(dir, name)))
                files[name] = StudyFileChecks::describe(join(dir, name));
    j["files"] = files;
    staging.commit(j.dump(2) + "\n");
    // Optional files the study no longer has go (not in the manifest, not read back).
    if (!study.preparedLumen)
        writeOptionalImage(join(dir, kPreparedLumenFile), nullptr);
    if (withCt && !study.regions)
        writeOptionalImage(join(dir, kRegionsFile), nullptr);
}

} // namespace

void StudyFolder::write(const std::string& dir, const Study& study) {
    writeFiles(dir, study, true);
}

void StudyFolder::writeCorrected(const std::string& dir, const Study& study) {
    writeFiles(dir, study, false);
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
    s.regions = readOptionalImage(join(dir, kRegionsFile), VTK_UNSIGNED_SHORT, s.info);
    s.preparedLumen = readOptionalImage(join(dir, kPreparedLumenFile), VTK_UNSIGNED_CHAR, s.info);
    if (s.centerline->GetNumberOfPoints() != vtkIdType(s.path.size()))
        throw InputError("study files centerline.vtp and centerline.csv disagree (" +
                         std::to_string(s.centerline->GetNumberOfPoints()) + " vs " +
                         std::to_string(s.path.size()) + " points)");
    return s;
}

Study StudyFolder::readSummary(const std::string& dir) {
    Study s;
    s.info = infoFromJson(readJson(join(dir, "study.json")));
    if (!isFile(join(dir, "centerline.csv")))
        throw InputError("study file centerline.csv is missing");
    s.path = StudyCenterlineCsv::read(join(dir, "centerline.csv"), s.info);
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
