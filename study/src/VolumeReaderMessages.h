#pragma once
/// @file VolumeReaderMessages.h
/// @brief Keeps the messages of VTK, vtk-dicom and GDCM out of stderr while a scan is read,
/// and hands them to the reader so that it can turn them into one InputError sentence.

#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

class vtkObject;
class vtkOutputWindow;

namespace wvc {

/// @brief While alive: a collecting vtkOutputWindow is VTK's output window, std::cerr and
/// std::clog write into a buffer (GDCM prints its warnings there), and the VTK objects
/// passed to watch() report their ErrorEvent/WarningEvent here. Everything is restored on
/// destruction. One instance at a time in the process (a static mutex serializes them).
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
    /// Strips VTK's "ERROR: In file, line" prefix and the "Class (0x...): " part.
    static std::string concise(const std::string& vtkText);

private:
    static std::mutex& scopeMutex();
    std::unique_lock<std::mutex> lock_;
    vtkOutputWindow* previousWindow_ = nullptr;
    vtkOutputWindow* collectingWindow_ = nullptr;
    std::stringstream swallowed_;
    std::streambuf* previousCerr_ = nullptr;
    std::streambuf* previousClog_ = nullptr;
    std::vector<std::string> errors_;
    std::vector<std::string> warnings_;
};

} // namespace wvc
