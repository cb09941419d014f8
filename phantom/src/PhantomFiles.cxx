#include "wvc/phantom/Phantom.h"

#include "PhantomNifti.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace wvc {

namespace {

using nlohmann::json;

std::string baseName(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string dirName(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

json rangesToJson(const std::vector<PhantomPathRange>& ranges) {
    json list = json::array();
    for (const PhantomPathRange& r : ranges)
        list.push_back({{"first_index", r.firstIndex},
                        {"last_index", r.lastIndex},
                        {"length_mm", r.lengthMm}});
    return list;
}

std::vector<PhantomPathRange> rangesFromJson(const json& list) {
    std::vector<PhantomPathRange> ranges;
    for (const json& r : list)
        ranges.push_back({r.at("first_index").get<int>(), r.at("last_index").get<int>(),
                          r.at("length_mm").get<double>()});
    return ranges;
}

/// The hard cases asked for and what they made (PhantomTruth's hard-case fields).
void hardCasesToJson(const PhantomTruth& t, json& j) {
    const PhantomHardCases& h = t.hard;
    j["hard_cases"] = {{"submerged", h.submerged},    {"kissing", h.kissing},
                       {"stomach", h.stomach},        {"oral_contrast", h.oralContrast},
                       {"collapsed", h.collapsed},    {"tangled_sigmoid", h.tangledSigmoid},
                       {"rectal_tube", h.rectalTube}, {"table", h.table}};
    j["submerged_ranges"] = rangesToJson(t.submergedRanges);
    j["collapsed_ranges"] = rangesToJson(t.collapsedRanges);
    j["contact_ranges"] = rangesToJson(t.contactRanges);
    j["stomach_gas_ml"] = t.stomachGasMl;
    j["distractor_labels"] = {{"1", "stomach"},
                              {"2", "small-bowel gas"},
                              {"3", "small-bowel contrast"},
                              {"4", "rectal tube"},
                              {"5", "table"}};
}

void hardCasesFromJson(const json& j, PhantomTruth& t) {
    if (!j.contains("hard_cases"))
        return;
    const json& h = j.at("hard_cases");
    t.hard = {h.value("submerged", false),   h.value("kissing", false),
              h.value("stomach", false),     h.value("oral_contrast", false),
              h.value("collapsed", false),   h.value("tangled_sigmoid", false),
              h.value("rectal_tube", false), h.value("table", false)};
    t.submergedRanges = rangesFromJson(j.value("submerged_ranges", json::array()));
    t.collapsedRanges = rangesFromJson(j.value("collapsed_ranges", json::array()));
    t.contactRanges = rangesFromJson(j.value("contact_ranges", json::array()));
    t.stomachGasMl = j.value("stomach_gas_ml", 0.0);
}

json truthToJson(const PhantomTruth& t, const std::string& ctFile, const std::string& lumenFile) {
    json j;
    j["format"] = "wvc-phantom-truth";
    j["version"] = 1;
    j["size"] = t.size;
    j["seed"] = t.seed;
    j["ct_file"] = ctFile;
    j["lumen_file"] = lumenFile;
    j["dims"] = t.dims;
    j["spacing_mm"] = t.spacingMm;
    j["origin_mm"] = t.originMm;
    j["axes"] = "LPS identity: i -> left (+x), j -> posterior (+y), k -> superior (+z)";
    j["lumen_voxels"] = t.lumenVoxels;
    j["centerline_mm"] = t.centerlineMm;
    j["centerline_ijk"] = t.centerlineIjk;
    j["radii_mm"] = t.radiiMm;
    j["polyps"] = json::array();
    for (const PhantomPolyp& p : t.polyps)
        j["polyps"].push_back({{"segment", p.segment},
                               {"center_mm", p.centerMm},
                               {"center_ijk", p.centerIjk},
                               {"diameter_mm", p.diameterMm}});
    j["segments"] = json::array();
    for (const PhantomSegment& s : t.segments)
        j["segments"].push_back(
            {{"name", s.name}, {"first_index", s.firstIndex}, {"last_index", s.lastIndex}});
    j["fluid_pools"] = json::array();
    for (const PhantomFluidPool& f : t.fluidPools)
        j["fluid_pools"].push_back({{"segment", f.segment},
                                    {"first_index", f.firstIndex},
                                    {"last_index", f.lastIndex},
                                    {"fill_fraction", f.fillFraction}});
    j["small_bowel_pockets"] = json::array();
    for (const PhantomGasPocket& g : t.smallBowelPockets)
        j["small_bowel_pockets"].push_back({{"center_mm", g.centerMm}, {"radius_mm", g.radiusMm}});
    if (t.hard.any())
        hardCasesToJson(t, j);
    if (t.artefacts.any() || t.artefacts.noiseless)
        j["scan_artefacts"] = {{"noise_hu", t.artefacts.noiseHu},
                               {"slice_mm", t.artefacts.sliceMm},
                               {"quantize_hu", t.artefacts.quantizeHu},
                               {"noiseless_base", t.artefacts.noiseless}};
    return j;
}

void readLists(const json& j, PhantomTruth& t) {
    j.at("centerline_mm").get_to(t.centerlineMm);
    j.at("centerline_ijk").get_to(t.centerlineIjk);
    j.at("radii_mm").get_to(t.radiiMm);
    for (const json& p : j.value("polyps", json::array()))
        t.polyps.push_back(
            {p.at("segment").get<std::string>(), p.at("center_mm").get<std::array<double, 3>>(),
             p.at("center_ijk").get<std::array<double, 3>>(), p.at("diameter_mm").get<double>()});
    for (const json& s : j.value("segments", json::array()))
        t.segments.push_back({s.at("name").get<std::string>(), s.at("first_index").get<int>(),
                              s.at("last_index").get<int>()});
    for (const json& f : j.value("fluid_pools", json::array()))
        t.fluidPools.push_back({f.at("segment").get<std::string>(), f.at("first_index").get<int>(),
                                f.at("last_index").get<int>(),
                                f.at("fill_fraction").get<double>()});
    for (const json& g : j.value("small_bowel_pockets", json::array()))
        t.smallBowelPockets.push_back(
            {g.at("center_mm").get<std::array<double, 3>>(), g.at("radius_mm").get<double>()});
}

PhantomTruth truthFromJson(const json& j) {
    if (j.value("format", std::string()) != "wvc-phantom-truth")
        throw InputError("not a wvc phantom truth file (format is not wvc-phantom-truth)");
    PhantomTruth t;
    j.at("dims").get_to(t.dims);
    j.at("spacing_mm").get_to(t.spacingMm);
    j.at("origin_mm").get_to(t.originMm);
    t.lumenVoxels = j.at("lumen_voxels").get<long long>();
    t.size = j.value("size", std::string());
    t.seed = j.value("seed", 0u);
    readLists(j, t);
    hardCasesFromJson(j, t);
    if (j.contains("scan_artefacts")) {
        const json& a = j.at("scan_artefacts");
        t.artefacts = {a.value("noise_hu", 0.0), a.value("slice_mm", 0.0),
                       a.value("quantize_hu", 0.0), a.value("noiseless_base", false)};
    }
    if (t.centerlineMm.size() != t.centerlineIjk.size() ||
        t.centerlineMm.size() != t.radiiMm.size())
        throw InputError("phantom truth: centerline arrays differ in length");
    return t;
}

void checkLumenGrid(const PhantomTruth& t, vtkImageData* lumen, const std::string& path) {
    int dims[3];
    lumen->GetDimensions(dims);
    if (dims[0] != t.dims[0] || dims[1] != t.dims[1] || dims[2] != t.dims[2] ||
        lumen->GetScalarType() != VTK_UNSIGNED_CHAR)
        throw InputError("lumen mask " + path + " does not match the truth's grid");
}

} // namespace

std::string phantomTruthPath(const std::string& ctPath) {
    return PhantomNifti::stem(ctPath) + ".truth.json";
}

void writePhantom(const Phantom& phantom, const std::string& ctPath) {
    if (!PhantomNifti::hasNiftiExtension(ctPath))
        throw InputError("phantom output must end in .nii.gz or .nii: " + ctPath);
    if (!phantom.ct || !phantom.truth.trueLumen)
        throw InputError("phantom has no CT or no lumen mask to write");
    const std::string stem = PhantomNifti::stem(ctPath);
    const std::string lumenPath = stem + ".lumen.nii.gz";
    PhantomNifti::write(phantom.ct, ctPath);
    PhantomNifti::write(phantom.truth.trueLumen, lumenPath);
    json j = truthToJson(phantom.truth, baseName(ctPath), baseName(lumenPath));
    if (phantom.truth.distractors) {
        const std::string distractorPath = stem + ".distractors.nii.gz";
        PhantomNifti::write(phantom.truth.distractors, distractorPath);
        j["distractor_file"] = baseName(distractorPath);
    }
    writeFileAtomically(stem + ".truth.json", j.dump(1) + "\n");
}

PhantomTruth readPhantomTruth(const std::string& truthJsonPath) {
    std::ifstream in(truthJsonPath);
    if (!in)
        throw IoError("cannot read " + truthJsonPath);
    json j;
    try {
        in >> j;
    } catch (const json::exception& e) {
        throw InputError("phantom truth " + truthJsonPath + " is not valid JSON: " + e.what());
    }
    PhantomTruth t;
    std::string lumenFile;
    try {
        t = truthFromJson(j);
        lumenFile = j.at("lumen_file").get<std::string>();
    } catch (const json::exception& e) {
        throw InputError("phantom truth " + truthJsonPath + " is malformed: " + e.what());
    }
    const std::string lumenPath = dirName(truthJsonPath) + lumenFile;
    t.trueLumen = PhantomNifti::read(lumenPath);
    checkLumenGrid(t, t.trueLumen, lumenPath);
    if (j.contains("distractor_file") && j["distractor_file"].is_string()) {
        const std::string distractorPath =
            dirName(truthJsonPath) + j["distractor_file"].get<std::string>();
        t.distractors = PhantomNifti::read(distractorPath);
        checkLumenGrid(t, t.distractors, distractorPath);
    }
    return t;
}

} // namespace wvc
