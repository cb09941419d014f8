/// wvc-report on studies whose findings were added by wvc-findings: the PDF's pages, images
/// and text; the Secondary Capture files valid for dciodvfy and carrying the source's
/// Patient ID and Study Instance UID in a new series; a NIfTI study's generated identifiers.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkDICOMMetaData.h>
#include <vtkDICOMParser.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct Output {
    int code = -1;
    std::string text;
};

Output shell(const std::string& command) {
    Output r;
    FILE* p = ::popen((command + " 2>&1").c_str(), "r");
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, p))
        r.text.append(buffer, n);
    const int status = ::pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string bin(const std::string& program) {
    return std::string(std::getenv("WVC_BIN_DIR")) + "/" + program;
}

fs::path testData() {
    return fs::path(std::getenv("WVC_BIN_DIR")).parent_path() / "test-data";
}

fs::path scratch(const std::string& name) {
    const char* tmp = std::getenv("WVC_TEST_TMP");
    const fs::path dir = fs::path(tmp ? tmp : "/tmp") / ("report-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

/// A copy of a fixture study without findings.
fs::path copyStudy(const std::string& fixture, const fs::path& into) {
    const fs::path study = into / "study";
    fs::copy(testData() / fixture, study, fs::copy_options::recursive);
    fs::remove(study / "findings.json");
    fs::remove(study / "reading.json");
    return study;
}

/// Adds the phantom's polyps (truth JSON of `truthFolder`) with wvc-findings.
int addPolyps(const fs::path& study, const std::string& truthFolder, std::size_t count) {
    std::ifstream in(testData() / truthFolder / "ct.truth.json");
    const nlohmann::json truth = nlohmann::json::parse(in);
    int added = 0;
    for (const auto& p : truth["polyps"]) {
        if (std::size_t(added) == count)
            break;
        char point[128];
        std::snprintf(point, sizeof point, "%.3f,%.3f,%.3f", p["center_mm"][0].get<double>(),
                      p["center_mm"][1].get<double>(), p["center_mm"][2].get<double>());
        const Output r = shell(bin("wvc-findings") + " " + study.string() + " add --point " +
                               point + " --size " + std::to_string(p["diameter_mm"].get<double>()));
        EXPECT_EQ(r.code, 0) << r.text;
        ++added;
    }
    return added;
}

Output report(const fs::path& study, const fs::path& out, const std::string& flags = {}) {
    return shell(bin("wvc-report") + " " + study.string() + " -o " + out.string() + " " + flags);
}

/// The PDF's text (pdftotext), its ligatures spelt out ("fi" for U+FB01, "fl" for U+FB02).
std::string pdfText(const fs::path& pdf) {
    std::string text = shell("pdftotext " + pdf.string() + " -").text;
    for (const auto& [ligature, letters] :
         {std::pair<std::string, std::string>{"\xef\xac\x81", "fi"}, {"\xef\xac\x82", "fl"}})
        for (std::size_t at; (at = text.find(ligature)) != std::string::npos;)
            text.replace(at, ligature.size(), letters);
    return text;
}

int pdfPages(const fs::path& pdf) {
    const Output info = shell("pdfinfo " + pdf.string());
    std::smatch m;
    const std::regex pages("Pages:\\s+(\\d+)");
    return std::regex_search(info.text, m, pages) ? std::stoi(m[1]) : -1;
}

/// Image sizes (width x height) listed by pdfimages, in page order.
std::vector<std::string> pdfImageSizes(const fs::path& pdf) {
    const Output list = shell("pdfimages -list " + pdf.string());
    std::vector<std::string> sizes;
    const std::regex row("^\\s*\\d+\\s+\\d+\\s+image\\s+(\\d+)\\s+(\\d+)");
    std::istringstream lines(list.text);
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (std::regex_search(line, m, row))
            sizes.push_back(m[1].str() + "x" + m[2].str());
    }
    return sizes;
}

vtkSmartPointer<vtkDICOMMetaData> readHeader(const fs::path& file) {
    auto meta = vtkSmartPointer<vtkDICOMMetaData>::New();
    vtkNew<vtkDICOMParser> parser;
    parser->SetFileName(file.string().c_str());
    parser->SetMetaData(meta);
    parser->Update();
    return meta;
}

std::vector<fs::path> dicomFiles(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

/// dciodvfy's complaints of severity "Error" (its warnings are allowed).
std::string dciodvfyErrors(const fs::path& file) {
    const Output r = shell("dciodvfy " + file.string());
    std::string errors;
    std::istringstream lines(r.text);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("Error", 0) == 0)
            errors += line + "\n";
    return errors;
}

} // namespace

TEST(WvcReport, FromADicomStudyWithFindingsAndAReading) {
    const fs::path dir = scratch("dicom");
    const fs::path study = copyStudy("dicom-study", dir);
    ASSERT_EQ(addPolyps(study, "small", 2), 2);
    std::ofstream(study / "reading.json") // as the reading of issue 13 writes it
        << R"({"format":"wvc-reading","version":1,"seen":0.9,"seen_forward":0.8,)"
        << R"("seen_backward":0.7,"seen_both":0.6,"surface_area_mm2":80000,)"
        << R"("updated":"2026-12-16T12:00:00Z"})";
    const fs::path out = dir / "out";
    const Output r = report(study, out);
    ASSERT_EQ(r.code, 0) << r.text;
    EXPECT_NE(r.text.find("3 pages, 2 findings"), std::string::npos) << r.text;

    const fs::path pdf = out / "report.pdf";
    EXPECT_EQ(pdfPages(pdf), 3); // the summary, then one page per finding
    const std::vector<std::string> sizes = pdfImageSizes(pdf);
    ASSERT_EQ(sizes.size(), 8u); // per finding: endoscopic and three slices
    for (int f = 0; f < 2; ++f) {
        EXPECT_EQ(sizes[4 * f], "480x480");
        for (int s = 1; s < 4; ++s)
            EXPECT_EQ(sizes[4 * f + s], "320x320");
    }
    const std::string text = pdfText(pdf);
    EXPECT_NE(text.find("WVC-PHANTOM-1"), std::string::npos);
    EXPECT_NE(text.find("C-RADS category of the study: C2"), std::string::npos) << text;
    EXPECT_NE(text.find("sigmoid"), std::string::npos);
    EXPECT_NE(text.find("Colon wall seen: 90.0 %"), std::string::npos) << text;
    EXPECT_EQ(text.find("not from DICOM"), std::string::npos);

    // The source series' own identifiers, straight from its first file.
    const auto source = readHeader(testData() / "dicom" / "dicom" / "CT0001.dcm");
    const std::string patientId = source->Get(DC::PatientID).AsString();
    const std::string studyUid = source->Get(DC::StudyInstanceUID).AsString();
    ASSERT_FALSE(studyUid.empty());
    const std::vector<fs::path> files = dicomFiles(out / "dicom");
    ASSERT_EQ(files.size(), 8u);
    std::set<std::string> series, instances;
    for (std::size_t i = 0; i < files.size(); ++i) {
        EXPECT_EQ(dciodvfyErrors(files[i]), "") << files[i];
        const auto meta = readHeader(files[i]);
        EXPECT_EQ(meta->Get(DC::SOPClassUID).AsString(), "1.2.840.10008.5.1.4.1.1.7");
        EXPECT_EQ(meta->Get(DC::PatientID).AsString(), patientId);
        EXPECT_EQ(meta->Get(DC::StudyInstanceUID).AsString(), studyUid);
        EXPECT_NE(meta->Get(DC::SeriesInstanceUID).AsString(),
                  source->Get(DC::SeriesInstanceUID).AsString());
        EXPECT_EQ(meta->Get(DC::InstanceNumber).AsInt(), int(i + 1));
        EXPECT_EQ(meta->Get(DC::PhotometricInterpretation).AsString(), "RGB");
        series.insert(meta->Get(DC::SeriesInstanceUID).AsString());
        instances.insert(meta->Get(DC::SOPInstanceUID).AsString());
    }
    EXPECT_EQ(series.size(), 1u);    // one new series
    EXPECT_EQ(instances.size(), 8u); // each image its own instance
}

TEST(WvcReport, FromANiftiStudyWithGeneratedIdentifiers) {
    const fs::path dir = scratch("nifti");
    const fs::path study = copyStudy("small-study", dir);
    ASSERT_EQ(addPolyps(study, "small", 1), 1);
    const Output pdfOnly = report(study, dir / "pdf", "--pdf");
    ASSERT_EQ(pdfOnly.code, 0) << pdfOnly.text;
    EXPECT_TRUE(fs::exists(dir / "pdf" / "report.pdf"));
    EXPECT_FALSE(fs::exists(dir / "pdf" / "dicom"));
    EXPECT_EQ(pdfPages(dir / "pdf" / "report.pdf"), 2);
    const std::string text = pdfText(dir / "pdf" / "report.pdf");
    EXPECT_NE(text.find("not from DICOM"), std::string::npos) << text;
    EXPECT_NE(text.find("No reading recorded"), std::string::npos);

    std::string studyUid;
    for (const char* run : {"a", "b"}) {
        const Output r = report(study, dir / run, "--dicom");
        ASSERT_EQ(r.code, 0) << r.text;
        EXPECT_FALSE(fs::exists(dir / run / "report.pdf"));
        const std::vector<fs::path> files = dicomFiles(dir / run / "dicom");
        ASSERT_EQ(files.size(), 4u);
        for (const fs::path& f : files) {
            EXPECT_EQ(dciodvfyErrors(f), "") << f;
            const auto meta = readHeader(f);
            EXPECT_EQ(meta->Get(DC::PatientID).AsString().rfind("WVC-", 0), 0u);
            const std::string uid = meta->Get(DC::StudyInstanceUID).AsString();
            EXPECT_EQ(uid.rfind("2.25.", 0), 0u) << uid;
            EXPECT_LE(uid.size(), 64u);
            if (studyUid.empty())
                studyUid = uid;
            EXPECT_EQ(uid, studyUid); // every export of the study joins the same study
        }
    }
}

TEST(WvcReport, NoFindingsIsOnePageAndBadInputIsOneLine) {
    const fs::path dir = scratch("empty");
    const fs::path study = copyStudy("small-study", dir);
    const Output r = report(study, dir / "out");
    ASSERT_EQ(r.code, 0) << r.text;
    EXPECT_EQ(pdfPages(dir / "out" / "report.pdf"), 1);
    EXPECT_TRUE(pdfImageSizes(dir / "out" / "report.pdf").empty());
    EXPECT_NE(pdfText(dir / "out" / "report.pdf").find("No findings."), std::string::npos);
    const Output missing = report(dir / "nowhere", dir / "out2");
    EXPECT_EQ(missing.code, 2) << missing.text;
    EXPECT_EQ(missing.text.rfind("wvc-report: ", 0), 0u) << missing.text;
    std::ofstream(study / "findings.json") << "{ broken";
    const Output broken = report(study, dir / "out3");
    EXPECT_EQ(broken.code, 2) << broken.text;
    EXPECT_NE(broken.text.find("findings.json is not valid JSON"), std::string::npos);
    const Output noOut = shell(bin("wvc-report") + " " + study.string());
    EXPECT_EQ(noOut.code, 2);
}
