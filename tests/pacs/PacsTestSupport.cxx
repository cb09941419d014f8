#include "PacsTestSupport.h"

#include <dcmtk/config/osconfig.h>

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace wvc::test {

namespace fs = std::filesystem;

namespace {
std::unique_ptr<PacsWorld>& world() {
    static std::unique_ptr<PacsWorld> w;
    return w;
}
} // namespace

std::vector<std::string> filesIn(const std::string& dir) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.is_regular_file(ec))
            files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

ProcessResult runProgram(const std::string& name, const std::vector<std::string>& args) {
    std::vector<std::string> argv{envOr("WVC_BIN_DIR", "bin") + "/" + name};
    argv.insert(argv.end(), args.begin(), args.end());
    return runProcess(argv, 60.0);
}

void writePhantomSeries(const std::string& dir, int seed, const std::string& sameStudyAs) {
    std::vector<std::string> args{"--dicom", dir,      "--size",
                                  "small",   "--seed", std::to_string(seed)};
    if (!sameStudyAs.empty()) {
        args.push_back("--same-study-as");
        args.push_back(sameStudyAs);
    }
    const ProcessResult r = runProgram("wvc-phantom", args);
    if (r.exitCode != 0)
        throw std::runtime_error("wvc-phantom failed: " + r.err);
}

PacsWorld& pacsWorld() {
    if (world())
        return *world();
    auto w = std::make_unique<PacsWorld>();
    w->dir = makeScratchDir("pacs");
    // The programs under test keep retrieved series here, never in the user's own cache.
    ::setenv("WVC_PACS_CACHE", (w->dir + "/cache").c_str(), 0);
    w->orthanc = std::make_unique<pacs::LocalOrthanc>(pacs::LocalOrthancOptions{});
    w->supine = w->dir + "/supine";
    w->second = w->dir + "/second";
    writePhantomSeries(w->supine, 1);
    writePhantomSeries(w->second, 2, w->supine);
    w->orthanc->upload(filesIn(w->supine));
    w->orthanc->upload(filesIn(w->second));
    const std::string first = filesIn(w->supine).front();
    w->supineUid = dicomTag(first, 0x0020, 0x000e);
    w->secondUid = dicomTag(filesIn(w->second).front(), 0x0020, 0x000e);
    w->studyUid = dicomTag(first, 0x0020, 0x000d);
    world() = std::move(w);
    return *world();
}

void endPacsWorld() {
    world().reset();
}

std::string dicomTag(const std::string& file, unsigned group, unsigned element) {
    DcmFileFormat ff;
    if (ff.loadFile(file.c_str()).bad())
        return {};
    OFString value;
    if (ff.getDataset()
            ->findAndGetOFStringArray(DcmTagKey(Uint16(group), Uint16(element)), value)
            .bad())
        return {};
    return value.c_str();
}

std::string pixelData(const std::string& file) {
    DcmFileFormat ff;
    if (ff.loadFile(file.c_str()).bad())
        return {};
    DcmElement* e = nullptr;
    if (ff.getDataset()->findAndGetElement(DCM_PixelData, e).bad() || !e)
        return {};
    Uint8* bytes = nullptr;
    if (e->getUint8Array(bytes).good() && bytes)
        return std::string(reinterpret_cast<const char*>(bytes), e->getLength());
    Uint16* words = nullptr;
    if (e->getUint16Array(words).good() && words)
        return std::string(reinterpret_cast<const char*>(words), e->getLength());
    return {};
}

} // namespace wvc::test
