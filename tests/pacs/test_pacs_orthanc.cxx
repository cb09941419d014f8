/// @file test_pacs_orthanc.cxx
/// @brief wvc-pacs against a real Orthanc on 127.0.0.1: echo, find, get (C-GET and C-MOVE),
/// store, and each way it fails (wrong AE titles, unknown UID, incomplete retrieve, a hung
/// PACS, a PACS that is down), with nothing partial left behind and no patient name logged.

#include "PacsTestSupport.h"

#include "wvc/core/Error.h"
#include "wvc/pacs/PacsClient.h"
#include "wvc/pacs/PacsErrors.h"
#include "wvc/pacs/SeriesCache.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>

using namespace wvc;
using namespace wvc::test;
namespace fs = std::filesystem;

namespace {

const char* const kPatientName = "PHANTOM"; ///< part of the phantom's Patient's Name

ProcessResult wvcPacs(const std::vector<std::string>& args) {
    return runProgram("wvc-pacs", args);
}

std::string node() {
    return pacsWorld().orthanc->node().text();
}

/// One line on stderr, nothing on stdout, the exit code of a PACS failure.
void expectOneLineFailure(const ProcessResult& r, const std::string& says) {
    EXPECT_EQ(r.exitCode, 5) << r.out << r.err;
    EXPECT_EQ(splitLines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_EQ(r.err.rfind("wvc-pacs: ", 0), 0u) << r.err;
}

void expectNoPatientName(const ProcessResult& r) {
    EXPECT_EQ(r.out.find(kPatientName), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find(kPatientName), std::string::npos) << r.err;
}

/// SOP Instance UID -> pixel data of each file of a folder.
std::map<std::string, std::string> pixelsBySop(const std::string& dir) {
    std::map<std::string, std::string> out;
    for (const std::string& f : filesIn(dir))
        if (f.size() > 4 && f.compare(f.size() - 4, 4, ".dcm") == 0)
            out[dicomTag(f, 0x0008, 0x0018)] = pixelData(f);
    return out;
}

void expectSameSeries(const std::string& retrieved, const std::string& uploaded) {
    const auto got = pixelsBySop(retrieved), want = pixelsBySop(uploaded);
    ASSERT_EQ(got.size(), want.size()) << "every slice arrives";
    ASSERT_EQ(want.size(), 90u);
    for (const auto& [sop, bytes] : want) {
        const auto it = got.find(sop);
        ASSERT_NE(it, got.end()) << "missing " << sop;
        ASSERT_EQ(bytes.size(), 128u * 128u * 2u) << sop;
        EXPECT_TRUE(it->second == bytes) << "pixel data differs for " << sop;
    }
}

/// No folder or file in `dir` whose name starts with `stem` (the target or its temporary).
void expectNothingLike(const std::string& dir, const std::string& stem) {
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_NE(e.path().filename().string().rfind(stem, 0), 0u) << "left behind: " << e.path();
}

} // namespace

TEST(PacsOrthanc, EchoAnswers) {
    const ProcessResult r = wvcPacs({"echo", "--pacs", node()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.rfind(node() + " answered the C-ECHO of WVC in ", 0), 0u) << r.out;
    expectNoPatientName(r);
}

TEST(PacsOrthanc, FindListsBothSeriesOfTheStudyWithTheirTags) {
    PacsWorld& w = pacsWorld();
    const ProcessResult r = wvcPacs({"find", "--pacs", node(), "--json", "--timeout", "20"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json studies = nlohmann::json::parse(r.out);
    ASSERT_EQ(studies.size(), 1u) << r.out;
    const nlohmann::json& st = studies[0];
    const std::string first = filesIn(w.supine).front();
    EXPECT_EQ(st["studyInstanceUid"], w.studyUid);
    EXPECT_EQ(st["patientName"], "WVC^PHANTOM");
    EXPECT_EQ(st["patientId"], "WVC-PHANTOM-1");
    EXPECT_EQ(st["studyDate"], dicomTag(first, 0x0008, 0x0020));
    EXPECT_EQ(st["studyDescription"], "CT colonography (synthetic phantom)");
    ASSERT_EQ(st["series"].size(), 2u);
    const nlohmann::json& a = st["series"][0];
    const nlohmann::json& b = st["series"][1];
    EXPECT_EQ(a["seriesInstanceUid"], w.supineUid);
    EXPECT_EQ(b["seriesInstanceUid"], w.secondUid);
    EXPECT_EQ(a["seriesNumber"], "1");
    EXPECT_EQ(b["seriesNumber"], "2");
    EXPECT_EQ(a["seriesDescription"], "wvc phantom small seed 1");
    EXPECT_EQ(b["seriesDescription"], "wvc phantom small seed 2");
    for (const auto* s : {&a, &b}) {
        EXPECT_EQ((*s)["modality"], "CT");
        EXPECT_EQ((*s)["images"], 90);
        EXPECT_EQ((*s)["patientPosition"], "HFS");
        EXPECT_EQ((*s)["position"], "supine");
        EXPECT_EQ((*s)["bodyPartExamined"], "COLON");
    }
    const ProcessResult text = wvcPacs({"find", "--pacs", node()});
    ASSERT_EQ(text.exitCode, 0) << text.err;
    EXPECT_NE(text.out.find("study " + w.studyUid + "  WVC^PHANTOM (WVC-PHANTOM-1)  "),
              std::string::npos)
        << text.out;
    EXPECT_NE(text.out.find("  series #2  CT  90 images  supine  \"wvc phantom small seed 2\"  " +
                            w.secondUid + "\n"),
              std::string::npos)
        << text.out;
    EXPECT_NE(text.out.find("2 series in 1 study\n"), std::string::npos) << text.out;
}

TEST(PacsOrthanc, FindFiltersByPatientNameDateAndModality) {
    const std::string date = dicomTag(filesIn(pacsWorld().supine).front(), 0x0008, 0x0020);
    auto count = [](const std::vector<std::string>& filter) {
        std::vector<std::string> args{"find", "--pacs", node(), "--json"};
        args.insert(args.end(), filter.begin(), filter.end());
        const ProcessResult r = wvcPacs(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        std::size_t series = 0;
        for (const auto& st : nlohmann::json::parse(r.out.empty() ? "[]" : r.out))
            series += st["series"].size();
        return series;
    };
    EXPECT_EQ(count({"--patient-id", "WVC-PHANTOM-1"}), 2u);
    EXPECT_EQ(count({"--patient-id", "SOMEONE-ELSE"}), 0u);
    EXPECT_EQ(count({"--name", "WVC^PHAN*"}), 2u);
    EXPECT_EQ(count({"--name", "NOBODY*"}), 0u);
    EXPECT_EQ(count({"--date", date + "-" + date}), 2u);
    EXPECT_EQ(count({"--date", "-19991231"}), 0u);
    EXPECT_EQ(count({"--modality", "CT"}), 2u);
    EXPECT_EQ(count({"--modality", "MR"}), 0u);
    const ProcessResult bad = wvcPacs({"find", "--pacs", node(), "--date", "2024"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--date wants YYYYMMDD or FROM-TO"), std::string::npos) << bad.err;
}

TEST(PacsOrthanc, GetRetrievesEverySliceWithIdenticalPixelData) {
    PacsWorld& w = pacsWorld();
    const std::string out = makeScratchDir("pacs-get") + "/series";
    const ProcessResult r = wvcPacs({"get", "--pacs", node(), "--series", w.secondUid, "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.rfind("retrieved 90 of 90 images of series " + w.secondUid + " from " + node() +
                              " into " + out + " (C-GET as WVC, ",
                          0),
              0u)
        << r.out;
    expectNoPatientName(r);
    expectSameSeries(out, w.second);
    const ProcessResult again =
        wvcPacs({"get", "--pacs", node(), "--series", w.secondUid, "-o", out});
    EXPECT_EQ(again.exitCode, 4) << "a folder that holds files is not replaced: " << again.err;
    EXPECT_EQ(filesIn(out).size(), 90u);
}

TEST(PacsOrthanc, GetWithMovePortUsesCMoveToWvcsOwnStorageScp) {
    PacsWorld& w = pacsWorld();
    const std::string out = makeScratchDir("pacs-move") + "/series";
    const ProcessResult r = wvcPacs({"get", "--pacs", node(), "--series", w.supineUid, "-o", out,
                                     "--move-port", std::to_string(w.orthanc->wvcMovePort())});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("(C-MOVE as WVC"), std::string::npos) << r.out;
    expectSameSeries(out, w.supine);
    // Orthanc sends a move for WVC to the port it knows; another port hears nothing.
    const std::string other = makeScratchDir("pacs-move-other") + "/series";
    const ProcessResult wrong =
        wvcPacs({"get", "--pacs", node(), "--series", w.supineUid, "-o", other, "--move-port",
                 std::to_string(pacs::LocalOrthanc::freePort()), "--timeout", "5"});
    EXPECT_EQ(wrong.exitCode, 5) << wrong.out;
    EXPECT_FALSE(fs::exists(other));
}

TEST(PacsOrthanc, StoreMakesTheFilesVisibleInOrthancsRestApi) {
    PacsWorld& w = pacsWorld();
    const std::string dir = makeScratchDir("pacs-store");
    writePhantomSeries(dir + "/third", 3);
    const std::string uid = dicomTag(filesIn(dir + "/third").front(), 0x0020, 0x000e);
    ASSERT_EQ(w.orthanc->seriesId(uid), "") << "not there before";
    const ProcessResult r = wvcPacs({"store", "--pacs", node(), dir + "/third"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.rfind("stored 90 of 90 files on " + node() + " as WVC (0 with a warning", 0),
              0u)
        << r.out;
    expectNoPatientName(r);
    const std::string id = w.orthanc->seriesId(uid);
    ASSERT_FALSE(id.empty()) << "Orthanc's REST API lists the series";
    EXPECT_EQ(w.orthanc->instancesOf(id).size(), 90u);
    const pacs::HttpAnswer series = w.orthanc->rest().get("/series/" + id);
    EXPECT_EQ(nlohmann::json::parse(series.body)["MainDicomTags"]["SeriesDescription"],
              "wvc phantom small seed 3");
    { std::ofstream(dir + "/notes.txt") << "not a DICOM file\n"; }
    const ProcessResult notDicom = wvcPacs({"store", "--pacs", node(), dir + "/notes.txt"});
    EXPECT_EQ(notDicom.exitCode, 2) << notDicom.err;
    EXPECT_NE(notDicom.err.find("notes.txt is not a DICOM file"), std::string::npos)
        << notDicom.err;
    EXPECT_EQ(splitLines(notDicom.err).size(), 1u) << "DCMTK's own log stays quiet";
    EXPECT_EQ(w.orthanc->rest().remove("/series/" + id).status, 200); // leave the world as found
}

TEST(PacsOrthanc, PrepareFromADicomUrlGivesTheStudyOfTheFolder) {
    PacsWorld& w = pacsWorld();
    const std::string dir = makeScratchDir("pacs-prepare");
    const std::string cache = std::getenv("WVC_PACS_CACHE"); // set by pacsWorld()
    const std::string url = "dicom://" + node() + "/" + w.supineUid;
    const ProcessResult fromPacs = runProgram("wvc-prepare", {url, "-o", dir + "/from-pacs"});
    ASSERT_EQ(fromPacs.exitCode, 0) << fromPacs.err;
    EXPECT_NE(fromPacs.out.find("retrieving series " + w.supineUid + " from " + node() +
                                " (C-GET as WVC) into the cache " + cache + "\n"),
              std::string::npos)
        << fromPacs.out;
    EXPECT_NE(fromPacs.out.find("retrieved 90 images of series " + w.supineUid), std::string::npos)
        << fromPacs.out;
    expectNoPatientName(fromPacs);
    const ProcessResult fromFolder =
        runProgram("wvc-prepare", {w.supine, "-o", dir + "/from-folder"});
    ASSERT_EQ(fromFolder.exitCode, 0) << fromFolder.err;
    std::vector<std::string> a, b;
    for (const std::string& f : filesIn(dir + "/from-pacs"))
        a.push_back(fs::path(f).filename().string());
    for (const std::string& f : filesIn(dir + "/from-folder"))
        b.push_back(fs::path(f).filename().string());
    ASSERT_EQ(a, b);
    for (const std::string& name : a) {
        if (name == "study.json")
            continue;
        EXPECT_TRUE(readText(dir + "/from-pacs/" + name) == readText(dir + "/from-folder/" + name))
            << name << " differs";
    }
    nlohmann::json ja = nlohmann::json::parse(readText(dir + "/from-pacs/study.json"));
    nlohmann::json jb = nlohmann::json::parse(readText(dir + "/from-folder/study.json"));
    EXPECT_EQ(ja["source"], url) << "the study says where it came from";
    EXPECT_EQ(jb["source"], w.supine);
    for (auto* j : {&ja, &jb}) {
        j->erase("source");
        j->erase("timings_s");
    }
    EXPECT_EQ(ja, jb) << "the same study, but for its source and its timings";
}

TEST(PacsOrthanc, ASeriesPreparedFromThePacsIsKeptAndUsedAgainWithoutIt) {
    PacsWorld& w = pacsWorld();
    const std::string dir = makeScratchDir("pacs-kept");
    const std::string url = "dicom://" + node() + "/" + w.supineUid;
    const ProcessResult first = runProgram("wvc-prepare", {url, "-o", dir + "/from-pacs"});
    ASSERT_EQ(first.exitCode, 0) << first.err;
    // With the PACS hung, the cache still serves the series and the study is reused.
    w.orthanc->pause();
    const ProcessResult cached =
        runProgram("wvc-prepare", {url, "-o", dir + "/again", "--timeout", "1"});
    const ProcessResult reused = runProgram("wvc-prepare", {url, "-o", dir + "/from-pacs"});
    w.orthanc->resume();
    EXPECT_EQ(cached.exitCode, 0) << cached.err;
    EXPECT_NE(cached.out.find("series " + w.supineUid + " is in the cache"), std::string::npos)
        << cached.out;
    EXPECT_EQ(reused.exitCode, 0) << reused.err;
    EXPECT_NE(reused.out.find("reusing the study in " + dir + "/from-pacs"), std::string::npos)
        << reused.out;
}

TEST(PacsOrthanc, PreparingAnUnknownOrRefusedSeriesLeavesNoStudyAndNoCacheEntry) {
    const std::string dir = makeScratchDir("pacs-prepare-refused");
    const std::string cache = std::getenv("WVC_PACS_CACHE");
    const std::string unknown = "dicom://" + node() + "/1.2.826.0.1.3680043.2.99999.2";
    const ProcessResult none = runProgram("wvc-prepare", {unknown, "-o", dir + "/none"});
    EXPECT_EQ(none.exitCode, 5) << none.err;
    EXPECT_NE(none.err.find("holds no series 1.2.826.0.1.3680043.2.99999.2"), std::string::npos)
        << none.err;
    EXPECT_FALSE(fs::exists(dir + "/none"));
    EXPECT_FALSE(fs::exists(cache + "/1.2.826.0.1.3680043.2.99999.2"));
    const ProcessResult wrongAet =
        runProgram("wvc-prepare", {unknown, "-o", dir + "/none", "--aet", "STRANGER"});
    EXPECT_EQ(wrongAet.exitCode, 5);
    EXPECT_NE(wrongAet.err.find("calling AE title not recognized"), std::string::npos)
        << wrongAet.err;
}

TEST(PacsOrthanc, WrongAeTitlesAreRefusedInOneLine) {
    const pacs::PacsNode n = pacsWorld().orthanc->node();
    const std::string wrongCalled = "NOT-ORTHANC@" + n.host + ":" + std::to_string(n.port);
    expectOneLineFailure(wvcPacs({"echo", "--pacs", wrongCalled}),
                         "called AE title not recognized");
    expectOneLineFailure(wvcPacs({"find", "--pacs", node(), "--aet", "STRANGER"}),
                         "does not know wvc's AE title STRANGER (calling AE title not recognized)");
    const std::string out = makeScratchDir("pacs-aet");
    expectOneLineFailure(wvcPacs({"get", "--pacs", wrongCalled, "--series", pacsWorld().secondUid,
                                  "-o", out + "/series"}),
                         "called AE title not recognized");
    expectNothingLike(out, "series");
    try {
        pacs::PacsClient client(n, {"STRANGER", 10});
        client.echo();
        FAIL() << "no error";
    } catch (const pacs::PacsAeTitleError& e) {
        EXPECT_EQ(e.exitCode(), 5);
    }
}

TEST(PacsOrthanc, AnUnknownSeriesUidLeavesNothing) {
    const std::string out = makeScratchDir("pacs-unknown");
    const ProcessResult r = wvcPacs({"get", "--pacs", node(), "--series",
                                     "1.2.826.0.1.3680043.2.99999.1", "-o", out + "/series"});
    expectOneLineFailure(r, "holds no series 1.2.826.0.1.3680043.2.99999.1");
    expectNothingLike(out, "series");
    const ProcessResult malformed =
        wvcPacs({"get", "--pacs", node(), "--series", "../etc", "-o", out + "/series"});
    EXPECT_EQ(malformed.exitCode, 2) << malformed.err;
}

TEST(PacsOrthanc, AnIncompleteRetrieveLeavesNoSeriesAndNoCacheEntry) {
    PacsWorld& w = pacsWorld();
    const std::string dir = makeScratchDir("pacs-incomplete");
    writePhantomSeries(dir + "/fourth", 4);
    const std::string uid = dicomTag(filesIn(dir + "/fourth").front(), 0x0020, 0x000e);
    w.orthanc->upload(filesIn(dir + "/fourth"));
    const std::vector<std::string> instances = w.orthanc->instancesOf(w.orthanc->seriesId(uid));
    ASSERT_EQ(instances.size(), 90u);
    fs::remove(w.orthanc->storagePath(instances[45])); // the archive lost one image
    const ProcessResult r = wvcPacs({"get", "--pacs", node(), "--series", uid, "-o", dir + "/got"});
    expectOneLineFailure(r, "incomplete retrieve of series " + uid);
    expectNothingLike(dir, "got");
    const ProcessResult prepare =
        runProgram("wvc-prepare", {"dicom://" + node() + "/" + uid, "-o", dir + "/study"});
    EXPECT_EQ(prepare.exitCode, 5) << prepare.err;
    EXPECT_NE(prepare.err.find("incomplete retrieve of series " + uid), std::string::npos)
        << prepare.err;
    EXPECT_FALSE(fs::exists(dir + "/study")) << "no partial study";
    const std::string programsCache = std::getenv("WVC_PACS_CACHE");
    EXPECT_FALSE(fs::exists(programsCache + "/" + uid)) << "no cached series that looks complete";
    expectNothingLike(programsCache, uid);
    pacs::SeriesCache cache(dir + "/cache");
    pacs::PacsClient client(w.orthanc->node());
    EXPECT_THROW(cache.fetch(client, uid), pacs::PacsIncompleteError);
    EXPECT_FALSE(cache.contains(uid));
    EXPECT_TRUE(filesIn(dir + "/cache").empty());
    std::error_code ec;
    EXPECT_TRUE(fs::is_empty(dir + "/cache", ec)) << "no series folder, no temporary";
    w.orthanc->rest().remove("/series/" + w.orthanc->seriesId(uid));
}

TEST(PacsOrthanc, ACancelledRetrieveLeavesNothingInTheCache) {
    PacsWorld& w = pacsWorld();
    const std::string dir = makeScratchDir("pacs-cancel");
    pacs::SeriesCache cache(dir + "/cache");
    pacs::PacsClient client(w.orthanc->node());
    std::atomic<bool> cancel{false};
    Progress progress;
    progress.cancel = &cancel;
    int reports = 0;
    progress.report = [&](const std::string& stage, double fraction) {
        EXPECT_EQ(stage, "retrieve");
        if (fraction > 0.1)
            cancel = true;
        ++reports;
    };
    EXPECT_THROW(cache.fetch(client, w.supineUid, {}, progress), CancelledError);
    EXPECT_GT(reports, 2);
    EXPECT_FALSE(cache.contains(w.supineUid));
    std::error_code ec;
    EXPECT_TRUE(fs::is_empty(dir + "/cache", ec));
    bool retrieved = false;
    const std::string folder = cache.fetch(client, w.supineUid, {}, {}, &retrieved);
    EXPECT_TRUE(retrieved);
    EXPECT_TRUE(cache.contains(w.supineUid));
    EXPECT_EQ(filesIn(folder).size(), 91u) << "90 images and the manifest";
    cache.fetch(client, w.supineUid, {}, {}, &retrieved);
    EXPECT_FALSE(retrieved) << "a cached series is not retrieved again";
}

TEST(PacsOrthanc, AHungPacsTimesOut) {
    PacsWorld& w = pacsWorld();
    const std::string out = makeScratchDir("pacs-hung");
    w.orthanc->pause();
    const ProcessResult echo = wvcPacs({"echo", "--pacs", node(), "--timeout", "1"});
    const ProcessResult get = wvcPacs({"get", "--pacs", node(), "--series", w.secondUid, "-o",
                                       out + "/series", "--timeout", "1"});
    w.orthanc->resume();
    expectOneLineFailure(echo, "did not answer within 1 s");
    expectOneLineFailure(get, "did not answer within 1 s");
    expectNothingLike(out, "series");
    EXPECT_EQ(wvcPacs({"echo", "--pacs", node()}).exitCode, 0) << "and answers again";
}

TEST(PacsOrthanc, APacsThatIsDownIsSaidSo) {
    PacsWorld& w = pacsWorld();
    const std::string out = makeScratchDir("pacs-down");
    w.orthanc->stop();
    const ProcessResult echo = wvcPacs({"echo", "--pacs", node()});
    const ProcessResult get =
        wvcPacs({"get", "--pacs", node(), "--series", w.secondUid, "-o", out + "/series"});
    const ProcessResult store = wvcPacs({"store", "--pacs", node(), w.second});
    const ProcessResult prepare =
        runProgram("wvc-prepare", {"dicom://" + node() + "/" + w.secondUid, "-o", out + "/study"});
    w.orthanc->start();
    EXPECT_EQ(prepare.exitCode, 5) << prepare.err;
    EXPECT_NE(prepare.err.find("wvc-prepare: PACS " + node() + " is down"), std::string::npos)
        << prepare.err;
    EXPECT_FALSE(fs::exists(out + "/study"));
    expectOneLineFailure(echo, "is down: nothing listens at 127.0.0.1:");
    expectOneLineFailure(get, "is down");
    expectOneLineFailure(store, "is down");
    expectNothingLike(out, "series");
    EXPECT_EQ(wvcPacs({"echo", "--pacs", node()}).exitCode, 0) << "and answers once it is back";
}
