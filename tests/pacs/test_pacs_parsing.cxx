/// @file test_pacs_parsing.cxx
/// @brief What wvc reads from its users and from a PACS before any network: AET@HOST:PORT,
/// dicom:// URLs, UIDs and AE titles, the supine/prone label, the cache's bookkeeping.

#include "PrepareTestSupport.h"

#include "wvc/core/Error.h"
#include "wvc/pacs/DicomUrl.h"
#include "wvc/pacs/PacsErrors.h"
#include "wvc/pacs/PacsNode.h"
#include "wvc/pacs/PacsRecords.h"
#include "wvc/pacs/SeriesCache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace wvc;
using namespace wvc::pacs;
namespace fs = std::filesystem;

namespace {

std::string inputError(const std::string& text) {
    try {
        parsePacsNode(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

SeriesRecord series(const std::string& description, const std::string& position) {
    SeriesRecord s;
    s.description = description;
    s.patientPosition = position;
    return s;
}

} // namespace

TEST(PacsNode, ParsesAetHostPort) {
    const PacsNode n = parsePacsNode("ORTHANC@pacs.example.org:4242");
    EXPECT_EQ(n.aeTitle, "ORTHANC");
    EXPECT_EQ(n.host, "pacs.example.org");
    EXPECT_EQ(n.port, 4242);
    EXPECT_EQ(n.text(), "ORTHANC@pacs.example.org:4242");
    const PacsNode v6 = parsePacsNode("PACS@[::1]:104");
    EXPECT_EQ(v6.host, "::1");
    EXPECT_EQ(v6.text(), "PACS@[::1]:104");
}

TEST(PacsNode, RefusesWhatIsNotAetHostPort) {
    EXPECT_NE(inputError("pacs.example.org:4242").find("names no AE title"), std::string::npos);
    EXPECT_NE(inputError("ORTHANC@pacs").find("names no port"), std::string::npos);
    EXPECT_NE(inputError("ORTHANC@:4242").find("names no host"), std::string::npos);
    EXPECT_NE(inputError("ORTHANC@h:0").find("from 1 to 65535"), std::string::npos);
    EXPECT_NE(inputError("ORTHANC@h:99999").find("from 1 to 65535"), std::string::npos);
    EXPECT_NE(inputError("ORTHANC@h:12x").find("from 1 to 65535"), std::string::npos);
    EXPECT_NE(inputError("A-TITLE-LONGER-THAN-16@h:1").find("is not an AE title"),
              std::string::npos);
    EXPECT_NE(inputError("BACK\\SLASH@h:1").find("is not an AE title"), std::string::npos);
    EXPECT_NE(inputError("    @h:1").find("is not an AE title"), std::string::npos);
}

TEST(PacsNode, UidsAreDigitsAndDots) {
    EXPECT_NO_THROW(checkUid("1.2.840.10008.1.1", "uid"));
    EXPECT_THROW(checkUid("", "uid"), InputError);
    EXPECT_THROW(checkUid("../../etc/passwd", "uid"), InputError);
    EXPECT_THROW(checkUid("1.2.3.", "uid"), InputError);
    EXPECT_THROW(checkUid(std::string(65, '1'), "uid"), InputError);
}

TEST(DicomUrl, ParsesASeriesOnAPacs) {
    EXPECT_TRUE(isDicomUrl("dicom://ORTHANC@127.0.0.1:4242/1.2.3"));
    EXPECT_FALSE(isDicomUrl("/data/dicom"));
    const DicomUrl u = parseDicomUrl("dicom://ORTHANC@127.0.0.1:4242/1.2.3.4/");
    EXPECT_EQ(u.pacs.aeTitle, "ORTHANC");
    EXPECT_EQ(u.pacs.port, 4242);
    EXPECT_EQ(u.seriesUid, "1.2.3.4");
    EXPECT_EQ(u.text(), "dicom://ORTHANC@127.0.0.1:4242/1.2.3.4");
    EXPECT_THROW(parseDicomUrl("dicom://ORTHANC@127.0.0.1:4242"), InputError);
    EXPECT_THROW(parseDicomUrl("dicom://ORTHANC@127.0.0.1:4242/"), InputError);
    EXPECT_THROW(parseDicomUrl("dicom://127.0.0.1:4242/1.2.3"), InputError);
    EXPECT_THROW(parseDicomUrl("dicom://ORTHANC@127.0.0.1:4242/1.2.x"), InputError);
}

TEST(DicomUrl, AFileOrFolderIsItsOwnInput) {
    const ScanInput in = resolveScanInput("/data/ct.nii.gz");
    EXPECT_EQ(in.path, "/data/ct.nii.gz");
    EXPECT_EQ(in.source, "/data/ct.nii.gz");
    EXPECT_FALSE(in.fromPacs);
}

TEST(PatientPositionLabel, DescriptionFirstThenPatientPosition) {
    EXPECT_EQ(patientPositionLabel(series("CTC Supine 1.0", "")), "supine");
    EXPECT_EQ(patientPositionLabel(series("Colon PRONE", "HFS")), "prone")
        << "the technologist's words win over a position left at its default";
    EXPECT_EQ(patientPositionLabel(series("abdomen", "FFP")), "prone");
    EXPECT_EQ(patientPositionLabel(series("abdomen", "HFS ")), "supine");
    EXPECT_EQ(patientPositionLabel(series("", "HFDL")), "decubitus left");
    EXPECT_EQ(patientPositionLabel(series("decubitus right", "")), "decubitus right");
    EXPECT_EQ(patientPositionLabel(series("scout", "")), "");
    EXPECT_EQ(patientPositionLabel(series("pronestatus", "")), "") << "words, not parts";
    EXPECT_EQ(patientPositionLabel(series("supine and prone", "")), "") << "says both";
}

TEST(SeriesCache, ASeriesIsCachedOnlyWithAManifestThatListsFilesThatAreThere) {
    const std::string root = test::makeScratchDir("pacs-cache");
    SeriesCache cache(root);
    const std::string uid = "1.2.3.4";
    EXPECT_EQ(cache.folderFor(uid), root + "/1.2.3.4");
    EXPECT_THROW(cache.folderFor("../x"), InputError);
    EXPECT_FALSE(cache.contains(uid));
    fs::create_directories(root + "/1.2.3.4");
    { std::ofstream(root + "/1.2.3.4/a.dcm") << "x"; }
    EXPECT_FALSE(cache.contains(uid)) << "no manifest: a folder left by something else";
    {
        std::ofstream(root + "/1.2.3.4/wvc-series.json")
            << R"({"seriesInstanceUid":"1.2.3.4","images":2,"files":["a.dcm","b.dcm"]})";
    }
    EXPECT_FALSE(cache.contains(uid)) << "a listed file is missing";
    { std::ofstream(root + "/1.2.3.4/b.dcm") << "y"; }
    EXPECT_TRUE(cache.contains(uid));
    { std::ofstream(root + "/1.2.3.4/wvc-series.json") << "{ broken"; }
    EXPECT_FALSE(cache.contains(uid));
}

TEST(SeriesCache, ATemporaryFolderOfADeadProcessIsNotACachedSeries) {
    const std::string root = test::makeScratchDir("pacs-cache-stale");
    fs::create_directories(root + "/1.2.3.tmp-999999-0"); // pid_max is below 999999 here
    { std::ofstream(root + "/1.2.3.tmp-999999-0/x.dcm") << "x"; }
    SeriesCache cache(root);
    EXPECT_FALSE(cache.contains("1.2.3"));
    PacsClient nobody({"NOBODY", "127.0.0.1", 1}, {"WVC", 2});
    EXPECT_THROW(cache.fetch(nobody, "1.2.3"), PacsUnreachableError);
    EXPECT_FALSE(fs::exists(root + "/1.2.3.tmp-999999-0")) << "the dead process's folder went";
    EXPECT_TRUE(fs::is_empty(root)) << "and the failed fetch left nothing";
}

TEST(SeriesCache, TheDefaultRootFollowsTheEnvironment) {
    ::setenv("WVC_PACS_CACHE", "/somewhere/cache", 1);
    EXPECT_EQ(SeriesCache::defaultRoot(), "/somewhere/cache");
    ::unsetenv("WVC_PACS_CACHE");
    ::setenv("XDG_CACHE_HOME", "/xdg", 1);
    EXPECT_EQ(SeriesCache::defaultRoot(), "/xdg/wvc/pacs");
    ::unsetenv("XDG_CACHE_HOME");
    ::setenv("HOME", "/home/reader", 1);
    EXPECT_EQ(SeriesCache::defaultRoot(), "/home/reader/.cache/wvc/pacs");
}
