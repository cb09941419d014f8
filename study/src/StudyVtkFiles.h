#pragma once
/// @file StudyVtkFiles.h
/// @brief Private: VTK XML writes and checked VTK XML reads for the study folder.

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace wvc {

/// @brief VTK XML image and polydata files of the study folder. Writes are LZ4-compressed
/// binary appended, to exactly the path given (StudyFolderStaging hands out temporaries and
/// renames them into place); on failure IoError with the reason (a full disk says so) and
/// the file removed. Reads capture VTK's messages and turn any failure into one InputError
/// sentence that names the file.
class StudyVtkFiles {
public:
    static void writeImage(const std::string& path, vtkImageData* image);
    static void writePolyData(const std::string& path, vtkPolyData* mesh);
    static vtkSmartPointer<vtkImageData> readImage(const std::string& path);
    static vtkSmartPointer<vtkPolyData> readPolyData(const std::string& path);
};

} // namespace wvc
