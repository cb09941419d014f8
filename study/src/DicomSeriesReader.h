#pragma once
/// @file DicomSeriesReader.h
/// @brief Reads the CT series of a DICOM folder (or one multi-frame DICOM file).

#include "SeriesGeometry.h"
#include "VolumeChecks.h"
#include "VolumeReaderMessages.h"

#include "wvc/core/Progress.h"
#include "wvc/study/VolumeReader.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkDICOMDirectory;
class vtkDICOMReader;
class vtkImageData;
class vtkStringArray;

namespace wvc {

/// @brief Picks the CT series with the most slices (vtkDICOMDirectory), reads it with
/// vtkDICOMReader (compressed syntaxes decode through GDCM) in file-native row order,
/// applies each slice's rescale slope/intercept to int16 HU, sorts the slices ascending
/// along the normal (row x column) and resamples uneven spacing or gantry tilt onto a
/// rectilinear grid. Every problem becomes an InputError with one sentence.
class DicomSeriesReader {
public:
    /// `wantedSeries`: a SeriesInstanceUID or SeriesNumber, or empty for the CT series with
    /// the most slices.
    DicomSeriesReader(const std::string& path, VolumeReaderMessages& messages,
                      std::string wantedSeries = {});
    LoadedVolume read(const Progress& progress);
    /// listDicomSeries (VolumeReader.h) for a folder.
    std::vector<DicomSeriesInfo> listSeries();

private:
    vtkSmartPointer<vtkStringArray> chooseSeriesFiles();
    vtkSmartPointer<vtkStringArray> pickCtSeries(vtkDICOMDirectory* directory);
    int findWantedSeries(vtkDICOMDirectory* directory) const;
    void readHeader(vtkDICOMReader* reader);
    void readPixels(vtkDICOMReader* reader, const Progress& progress);
    void judgeDecoderOutput(const std::string& printed);
    SliceStack describeSlices(vtkDICOMReader* reader);
    void sortAlongNormal(SliceStack& stack);
    vtkSmartPointer<vtkImageData> sortedHounsfieldSlices(vtkImageData* image);
    /// Notes each slice that does not look like its neighbours (SliceConsistency).
    void noteOddSlices(const SliceStack& stack);
    LoadedVolume toRectilinearVolume(SliceStack& stack, const Progress& progress);
    void failOnErrors(vtkDICOMReader* reader, const std::string& doing);

    std::string path_;
    std::string name_; ///< how messages name the input
    VolumeReaderMessages& messages_;
    std::string wantedSeries_;
    std::string seriesUid_;
    DicomSource dicom_; ///< the identifiers of the series' header
    std::vector<std::string> notes_;
    std::vector<HuRescale> rescale_; ///< per slice, in the reader's slice order
    std::vector<size_t> order_;      ///< sorted slice k = reader slice order_[k]
};

} // namespace wvc
