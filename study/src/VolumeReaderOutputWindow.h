#pragma once
/// @file VolumeReaderOutputWindow.h
/// @brief A vtkOutputWindow that forwards VTK's messages to a VolumeReaderMessages.

#include <vtkOutputWindow.h>

namespace wvc {

class VolumeReaderMessages;

/// @brief VTK output window installed while a scan is read: errors and warnings go to the
/// collector instead of stderr; plain and debug text is dropped.
class VolumeReaderOutputWindow : public vtkOutputWindow {
public:
    static VolumeReaderOutputWindow* New();
    vtkTypeMacro(VolumeReaderOutputWindow, vtkOutputWindow);

    void setCollector(VolumeReaderMessages* collector) { collector_ = collector; }

    void DisplayText(const char* text) override;
    void DisplayErrorText(const char* text) override;
    void DisplayWarningText(const char* text) override;
    void DisplayGenericWarningText(const char* text) override;
    void DisplayDebugText(const char*) override {}

protected:
    VolumeReaderOutputWindow() = default;
    ~VolumeReaderOutputWindow() override = default;

private:
    VolumeReaderMessages* collector_ = nullptr;
    VolumeReaderOutputWindow(const VolumeReaderOutputWindow&) = delete;
    void operator=(const VolumeReaderOutputWindow&) = delete;
};

} // namespace wvc
