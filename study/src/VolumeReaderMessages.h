#pragma once
/// @file VolumeReaderMessages.h
/// @brief Keeps the messages of VTK, vtk-dicom and GDCM out of stderr while a scan is read,
/// and hands them to the reader so that it can turn them into one InputError sentence.

#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

class vtkObject;
class vtkOutputWindow;

namespace wvc {

/// @brief While alive: a collecting vtkOutputWindow is VTK's output window, vtkLogger does
/// not print to stderr, file descriptor 2 writes into a temporary file (GDCM, MetaIO and
/// libjpeg print their warnings and errors there directly; takeStderrText() reads them), and
/// the VTK objects passed to watch() report their ErrorEvent/WarningEvent here. Everything
/// is restored on destruction. One instance at a time in the process (a static mutex
/// serializes them); what other threads print to stderr meanwhile is dropped too.
class VolumeReaderMessages {
public:
    VolumeReaderMessages();
    ~VolumeReaderMessages();
    VolumeReaderMessages(const VolumeReaderMessages&) = delete;
    VolumeReaderMessages& operator=(const VolumeReaderMessages&) = delete;

    /// Routes the error and warning events of `object` into this collector.
    void watch(vtkObject* object);
    /// Records an error text (VTK style "ERROR: In file, line\nClass (0x..): text").
    void addError(const std::string& text);
    void addWarning(const std::string& text);

    bool hasErrors() const { return !errors_.empty(); }
    /// The first error reduced to its message sentence, "" if none.
    std::string firstError() const;
    /// Forgets the errors collected so far (e.g. after an expected probe failure).
    void clearErrors() { errors_.clear(); }

    /// A sentence for a vtkErrorCode value (for readers that set a code but say nothing).
    static std::string describeErrorCode(unsigned long code);
    /// What was printed to stderr since the last call (at most 64 KiB of it).
    std::string takeStderrText();

    /// Strips VTK's "ERROR: In file, line" prefix and the "Class (0x...): " part.
    static std::string concise(const std::string& vtkText);

private:
    static std::mutex& scopeMutex();
    std::unique_lock<std::mutex> lock_;
    vtkOutputWindow* previousWindow_ = nullptr;
    vtkOutputWindow* collectingWindow_ = nullptr;
    int previousLoggerVerbosity_ = 0;
    int savedStderr_ = -1;          ///< duplicate of the original fd 2, restored at the end
    std::FILE* captured_ = nullptr; ///< temporary file that fd 2 points to meanwhile
    long long capturedRead_ = 0;    ///< bytes of it already returned by takeStderrText()
    std::vector<std::string> errors_;
    std::vector<std::string> warnings_;
};

} // namespace wvc
