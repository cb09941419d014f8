// libFuzzer target for the study folder reader (study/src/StudyFolder.cxx): a small valid
// study is written once; each input replaces one of its files (the first byte picks which)
// and the folder is read. Reading must give a study or a wvc::Error, never a crash, a hang
// or unbounded memory. The template's study.json has no "files" checksums (as studies
// written before them), so that every file's own parser is reached; study.json inputs may
// bring checksums of their own. WVC_FUZZ_WRITE_SEEDS=DIR writes the seed corpus and exits.
#include "FuzzScratch.h"

#include "wvc/core/Error.h"
#include "wvc/study/StudyFolder.h"

#include <nlohmann/json.hpp>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace {

const char* const kFiles[] = {"study.json",   "centerline.csv", "ct.vti",        "lumen.vti",
                              "distance.vti", "colon.vtp",      "centerline.vtp"};
constexpr int kFileCount = 7;

vtkSmartPointer<vtkImageData> volume(int type, int value) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(6, 5, 4);
    image->SetSpacing(1.0, 1.0, 2.0);
    image->AllocateScalars(type, 1);
    for (vtkIdType i = 0; i < 6 * 5 * 4; ++i)
        image->GetPointData()->GetScalars()->SetTuple1(i, (i % 2) ? value : 0);
    return image;
}

wvc::Study smallStudy() {
    wvc::Study s;
    s.ct = volume(VTK_SHORT, -1000);
    s.lumen = volume(VTK_UNSIGNED_CHAR, 1);
    s.distance = volume(VTK_UNSIGNED_CHAR, 2);
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto radius = vtkSmartPointer<vtkDoubleArray>::New();
    radius->SetName("radius_mm");
    auto line = vtkSmartPointer<vtkCellArray>::New();
    line->InsertNextCell(4);
    for (int i = 0; i < 4; ++i) {
        wvc::CenterlinePoint p;
        p.ijk = {2.0, 2.0, double(i)};
        p.xyzMm = {2.0, 2.0, 2.0 * i};
        p.radiusMm = 1.0;
        s.path.push_back(p);
        points->InsertNextPoint(p.xyzMm.data());
        radius->InsertNextValue(p.radiusMm);
        line->InsertCellPoint(i);
    }
    s.centerline = vtkSmartPointer<vtkPolyData>::New();
    s.centerline->SetPoints(points);
    s.centerline->SetLines(line);
    s.centerline->GetPointData()->AddArray(radius);
    s.surface = vtkSmartPointer<vtkPolyData>::New();
    auto tri = vtkSmartPointer<vtkCellArray>::New();
    tri->InsertNextCell({0, 1, 2});
    s.surface->SetPoints(points);
    s.surface->SetPolys(tri);
    s.info.dims = {6, 5, 4};
    s.info.spacingMm = {1.0, 1.0, 2.0};
    s.info.centerlineLengthMm = 6.0;
    s.info.cameraCount = 4;
    s.info.lumenVoxels = 60;
    s.info.segments = 1;
    s.info.source = "fuzz";
    return s;
}

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The template folder and the original bytes of each of its files.
struct Template {
    std::string dir;
    std::map<std::string, std::string> original;
};

Template makeTemplate() {
    Template t;
    t.dir = wvc::fuzz::scratchFolder("fuzz-study") + "/study";
    wvc::StudyFolder::write(t.dir, smallStudy());
    const std::string withChecks = readAll(t.dir + "/study.json");
    nlohmann::json j = nlohmann::json::parse(withChecks);
    j.erase("files");
    std::ofstream(t.dir + "/study.json", std::ios::trunc) << j.dump(2) << "\n";
    for (const char* name : kFiles)
        t.original[name] = readAll(t.dir + "/" + name);
    t.original["study.json with checksums"] = withChecks;
    return t;
}

const Template& folder() {
    static const Template t = makeTemplate();
    return t;
}

void writeSeeds(const std::string& out) {
    std::filesystem::create_directories(out);
    const Template& t = folder();
    for (int i = 0; i < kFileCount; ++i)
        wvc::fuzz::writeSeed(out, std::string("seed-") + kFiles[i], std::uint8_t(i),
                             t.dir + "/" + kFiles[i]);
    std::ofstream seed(out + "/seed-study.json-checked", std::ios::binary | std::ios::trunc);
    seed.put(0);
    seed << t.original.at("study.json with checksums");
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    if (const char* out = std::getenv("WVC_FUZZ_WRITE_SEEDS")) {
        writeSeeds(out);
        std::exit(0);
    }
    wvc::fuzz::quietReadersLoudReports();
    folder();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1)
        return 0;
    const Template& t = folder();
    const std::string name = kFiles[data[0] % kFileCount];
    const std::string path = t.dir + "/" + name;
    wvc::fuzz::writeBytes(path, data + 1, size - 1);
    try {
        const wvc::Study s = wvc::StudyFolder::read(t.dir);
        if (!s.ct || !s.lumen || !s.distance || !s.surface || !s.centerline ||
            s.path.size() != std::size_t(s.centerline->GetNumberOfPoints()))
            std::abort(); // a study handed on must be complete
    } catch (const wvc::Error&) {
    }
    const std::string& original = t.original.at(name);
    wvc::fuzz::writeBytes(path, reinterpret_cast<const std::uint8_t*>(original.data()),
                          original.size());
    return 0;
}
