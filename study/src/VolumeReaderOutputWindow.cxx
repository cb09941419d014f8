#include "VolumeReaderOutputWindow.h"

#include "VolumeReaderMessages.h"

#include <vtkObjectFactory.h>

namespace wvc {

vtkStandardNewMacro(VolumeReaderOutputWindow);

void VolumeReaderOutputWindow::DisplayText(const char*) {
    // Plain text (PrintSelf output, progress chatter) is not a message about the input.
}

void VolumeReaderOutputWindow::DisplayErrorText(const char* text) {
    if (collector_ && text)
        collector_->addError(text);
}

void VolumeReaderOutputWindow::DisplayWarningText(const char* text) {
    if (collector_ && text)
        collector_->addWarning(text);
}

void VolumeReaderOutputWindow::DisplayGenericWarningText(const char* text) {
    if (collector_ && text)
        collector_->addWarning(text);
}

} // namespace wvc
