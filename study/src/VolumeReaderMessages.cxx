#include "VolumeReaderMessages.h"

#include "VolumeReaderOutputWindow.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObject.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace wvc {
namespace {

void forwardEvent(vtkObject*, unsigned long eventId, void* clientData, void* callData) {
    auto* collector = static_cast<VolumeReaderMessages*>(clientData);
    const char* text = static_cast<const char*>(callData);
    std::string message = text ? text : "unknown VTK error";
    if (eventId == vtkCommand::ErrorEvent)
        collector->addError(message);
    else
        collector->addWarning(message);
}

std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos)
        return {};
    const auto last = s.find_last_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
}

} // namespace

std::mutex& VolumeReaderMessages::scopeMutex() {
    static std::mutex mutex;
    return mutex;
}

VolumeReaderMessages::VolumeReaderMessages() : lock_(scopeMutex()) {
    previousWindow_ = vtkOutputWindow::GetInstance();
    previousWindow_->Register(nullptr);
    auto* window = VolumeReaderOutputWindow::New();
    window->setCollector(this);
    collectingWindow_ = window;
    vtkOutputWindow::SetInstance(window);
    // vtkErrorMacro logs through vtkLogger besides the output window; mute its stderr sink.
    // (The cutoff equals the stderr verbosity unless a log file or callback was added.)
    previousLoggerVerbosity_ = int(vtkLogger::GetCurrentVerbosityCutoff());
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    std::cerr.flush();
    std::fflush(stderr);
    captured_ = std::tmpfile();
    if (captured_) {
        savedStderr_ = ::dup(STDERR_FILENO);
        if (savedStderr_ >= 0)
            ::dup2(::fileno(captured_), STDERR_FILENO);
    }
}

VolumeReaderMessages::~VolumeReaderMessages() {
    if (savedStderr_ >= 0) {
        std::cerr.flush();
        std::fflush(stderr);
        ::dup2(savedStderr_, STDERR_FILENO);
        ::close(savedStderr_);
    }
    if (captured_)
        std::fclose(captured_);
    vtkLogger::SetStderrVerbosity(vtkLogger::Verbosity(previousLoggerVerbosity_));
    vtkOutputWindow::SetInstance(previousWindow_);
    previousWindow_->UnRegister(nullptr);
    static_cast<VolumeReaderOutputWindow*>(collectingWindow_)->setCollector(nullptr);
    collectingWindow_->Delete();
}

void VolumeReaderMessages::watch(vtkObject* object) {
    if (!object)
        return;
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(forwardEvent);
    command->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, command);
    object->AddObserver(vtkCommand::WarningEvent, command);
    // The executive reports "Algorithm ... returned failure" through its own error event.
    if (auto* algorithm = vtkAlgorithm::SafeDownCast(object)) {
        algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, command);
        algorithm->GetExecutive()->AddObserver(vtkCommand::WarningEvent, command);
    }
}

void VolumeReaderMessages::addError(const std::string& text) {
    errors_.push_back(text);
}

void VolumeReaderMessages::addWarning(const std::string& text) {
    warnings_.push_back(text);
}

std::string VolumeReaderMessages::firstError() const {
    return errors_.empty() ? std::string() : concise(errors_.front());
}

std::string VolumeReaderMessages::takeStderrText() {
    if (!captured_ || savedStderr_ < 0)
        return {};
    std::cerr.flush();
    std::fflush(stderr);
    const int fd = ::fileno(captured_);
    const off_t end = ::lseek(fd, 0, SEEK_END);
    std::string text;
    if (end > capturedRead_) {
        text.resize(size_t(std::min<long long>(end - capturedRead_, 65536)));
        const ssize_t got = ::pread(fd, text.data(), text.size(), off_t(capturedRead_));
        text.resize(got > 0 ? size_t(got) : 0);
        capturedRead_ = end;
    }
    return text;
}

std::string VolumeReaderMessages::describeErrorCode(unsigned long code) {
    switch (code) {
    case vtkErrorCode::FileNotFoundError:
        return "file not found";
    case vtkErrorCode::CannotOpenFileError:
        return "the file cannot be opened";
    case vtkErrorCode::UnrecognizedFileTypeError:
        return "unrecognized file type";
    case vtkErrorCode::PrematureEndOfFileError:
        return "the file ends early (truncated)";
    case vtkErrorCode::FileFormatError:
        return "the file is malformed";
    default:
        return "read error " + std::to_string(code);
    }
}

std::string VolumeReaderMessages::concise(const std::string& vtkText) {
    std::string text = trimmed(vtkText);
    // Relayed messages nest "ERROR: In file, line N\nClass (0x..): " prefixes; keep the last.
    for (;;) {
        const auto errorPrefix = text.find("ERROR: In ");
        if (errorPrefix == std::string::npos)
            break;
        const auto lineEnd = text.find('\n', errorPrefix);
        if (lineEnd == std::string::npos)
            break;
        text = trimmed(text.substr(lineEnd + 1));
    }
    const auto classEnd = text.find("): ");
    if (classEnd != std::string::npos && text.find(" (0x") < classEnd)
        text = trimmed(text.substr(classEnd + 3));
    const auto newline = text.find('\n');
    if (newline != std::string::npos)
        text = trimmed(text.substr(0, newline));
    while (!text.empty() && (text.back() == '.' || text.back() == ':'))
        text.pop_back();
    return text.empty() ? "unknown error" : text;
}

} // namespace wvc
