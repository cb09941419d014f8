#include "VolumeReaderMessages.h"

#include "VolumeReaderOutputWindow.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkObject.h>

#include <iostream>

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
    previousCerr_ = std::cerr.rdbuf(swallowed_.rdbuf());
    previousClog_ = std::clog.rdbuf(swallowed_.rdbuf());
}

VolumeReaderMessages::~VolumeReaderMessages() {
    std::cerr.rdbuf(previousCerr_);
    std::clog.rdbuf(previousClog_);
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
