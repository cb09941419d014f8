/// @file StudyVtkFiles.cxx
/// @brief VTK XML reading and writing with errors captured.

#include "StudyVtkFiles.h"

#include "VtkXmlFileCheck.h"

#include "wvc/core/Error.h"

#include <vtkErrorCode.h>
#include <vtkLogger.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sys/stat.h>
#include <type_traits>

namespace wvc {

namespace {

/// @brief Output window that keeps the first error VTK reports instead of printing it.
class StudyCapturingWindow : public vtkOutputWindow {
public:
    static StudyCapturingWindow* New();
    vtkTypeMacro(StudyCapturingWindow, vtkOutputWindow);
    void DisplayText(const char*) override {}
    void DisplayErrorText(const char* text) override { keep(text); }
    void DisplayWarningText(const char*) override {}
    void DisplayGenericWarningText(const char*) override {}
    void DisplayDebugText(const char*) override {}
    std::string firstError;

private:
    void keep(const char* text) {
        if (!firstError.empty() || !text)
            return;
        // VTK's text is "ERROR: In file, line N\nclass (0x...): message\n\n": keep the message.
        std::string t = text;
        const auto colon = t.find("): ");
        if (colon != std::string::npos)
            t = t.substr(colon + 3);
        while (!t.empty() && (t.back() == '\n' || t.back() == ' ' || t.back() == '\r'))
            t.pop_back();
        for (auto& c : t)
            if (c == '\n' || c == '\r')
                c = ' ';
        firstError = t.empty() ? "unknown VTK error" : t;
    }
};
vtkStandardNewMacro(StudyCapturingWindow);

/// @brief Installs a StudyCapturingWindow for its lifetime (one at a time, process-wide).
class StudyMessageCapture {
public:
    StudyMessageCapture() : lock_(mutex()) {
        previous_ = vtkOutputWindow::GetInstance();
        window_ = vtkSmartPointer<StudyCapturingWindow>::New();
        vtkOutputWindow::SetInstance(window_);
        // The pipeline also logs a failed write through vtkLogger: mute its stderr sink, so
        // that a full disk is one line from the program, not a page from VTK.
        previousLoggerVerbosity_ = int(vtkLogger::GetCurrentVerbosityCutoff());
        vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    }
    ~StudyMessageCapture() {
        vtkLogger::SetStderrVerbosity(vtkLogger::Verbosity(previousLoggerVerbosity_));
        vtkOutputWindow::SetInstance(previous_);
    }
    const std::string& firstError() const { return window_->firstError; }

private:
    static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    std::lock_guard<std::mutex> lock_;
    int previousLoggerVerbosity_ = 0;
    vtkSmartPointer<vtkOutputWindow> previous_;
    vtkSmartPointer<StudyCapturingWindow> window_;
};

std::string baseName(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool isRegularFile(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

/// Why a VTK write failed, in words a user can act on.
std::string writeFailure(vtkXMLWriter* writer, const std::string& firstError, int savedErrno) {
    if (writer->GetErrorCode() == vtkErrorCode::OutOfDiskSpaceError || savedErrno == ENOSPC)
        return "no space left on the device";
    if (savedErrno == EROFS || savedErrno == EACCES || savedErrno == EPERM)
        return std::strerror(savedErrno);
    return firstError.empty() ? "write failed" : firstError;
}

template <class Writer> void writeFile(const std::string& path, vtkDataObject* data) {
    std::string error;
    {
        StudyMessageCapture capture;
        auto writer = vtkSmartPointer<Writer>::New();
        writer->SetInputData(data);
        writer->SetFileName(path.c_str());
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff();
        // LZ4: several times faster than zlib to write and to read (the workstation opens a
        // study at once), for somewhat larger files; every VTK XML reader decodes it.
        writer->SetCompressorTypeToLZ4();
        writer->SetCompressionLevel(1);
        errno = 0;
        if (!writer->Write() || writer->GetErrorCode() != 0)
            error = writeFailure(writer, capture.firstError(), errno);
    }
    if (!error.empty()) {
        std::remove(path.c_str());
        throw IoError("cannot write " + path + ": " + error);
    }
}

template <class Reader, class Data> vtkSmartPointer<Data> readChecked(const std::string& path) {
    if (!isRegularFile(path))
        throw InputError("study file " + baseName(path) + " is missing");
    checkVtkXmlFile(path, "study file " + baseName(path)); // before VTK allocates what it says
    StudyMessageCapture capture;
    auto reader = vtkSmartPointer<Reader>::New();
    reader->SetFileName(path.c_str());
    if constexpr (std::is_base_of_v<vtkXMLStructuredDataReader, Reader>)
        reader->SetWholeSlices(0); // as VolumeFileReader::makeReader: no leak on a short slice
    reader->Update();
    vtkSmartPointer<Data> out = reader->GetOutput();
    if (!capture.firstError().empty() || reader->GetErrorCode() != 0 || !out)
        throw InputError(
            "study file " + baseName(path) + " is unreadable: " +
            (capture.firstError().empty() ? std::string("read failed") : capture.firstError()));
    return out;
}

} // namespace

void StudyVtkFiles::writeImage(const std::string& path, vtkImageData* image) {
    writeFile<vtkXMLImageDataWriter>(path, image);
}

void StudyVtkFiles::writePolyData(const std::string& path, vtkPolyData* mesh) {
    writeFile<vtkXMLPolyDataWriter>(path, mesh);
}

vtkSmartPointer<vtkImageData> StudyVtkFiles::readImage(const std::string& path) {
    auto image = readChecked<vtkXMLImageDataReader, vtkImageData>(path);
    if (!image->GetPointData() || !image->GetPointData()->GetScalars())
        throw InputError("study file " + baseName(path) + " has no voxel values");
    return image;
}

vtkSmartPointer<vtkPolyData> StudyVtkFiles::readPolyData(const std::string& path) {
    return readChecked<vtkXMLPolyDataReader, vtkPolyData>(path);
}

} // namespace wvc
