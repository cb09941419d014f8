#pragma once
/// @file PacsTestSupport.h
/// @brief For the tests against a real Orthanc: one Orthanc per test program holding two
/// phantom series of one patient and study, the programs under test, DICOM file contents.

#include "PrepareTestSupport.h"

#include "wvc/pacs/LocalOrthanc.h"

#include <memory>
#include <string>
#include <vector>

namespace wvc::test {

/// @brief The Orthanc of a test program and what was uploaded into it.
struct PacsWorld {
    std::unique_ptr<pacs::LocalOrthanc> orthanc;
    std::string dir;       ///< scratch folder of the program
    std::string supine;    ///< the first series' folder (small phantom, seed 1)
    std::string second;    ///< a second series of the same study (seed 2)
    std::string supineUid; ///< their Series Instance UIDs
    std::string secondUid;
    std::string studyUid; ///< their Study Instance UID
};

/// Starts Orthanc and uploads the two series through its REST API (once per program); sets
/// WVC_PACS_CACHE to a scratch folder unless it is set.
PacsWorld& pacsWorld();
/// Ends it (stops Orthanc); for the program's last test or its environment's teardown.
void endPacsWorld();

/// `wvc-phantom --dicom DIR --size small --seed SEED [--same-study-as OTHER]`; throws when it
/// fails.
void writePhantomSeries(const std::string& dir, int seed, const std::string& sameStudyAs = {});
/// A program of the build ($WVC_BIN_DIR/NAME) run with `args` (30 s limit).
ProcessResult runProgram(const std::string& name, const std::vector<std::string>& args);
/// The regular files of a folder, full paths, sorted.
std::vector<std::string> filesIn(const std::string& dir);

/// A DICOM file's tag value (DCMTK), "" when absent.
std::string dicomTag(const std::string& file, unsigned group, unsigned element);
/// The bytes of a file's Pixel Data element.
std::string pixelData(const std::string& file);

} // namespace wvc::test
