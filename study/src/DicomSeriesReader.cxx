#include "DicomSeriesReader.h"

#include "SliceConsistency.h"

#include "DicomSourceTags.h"
#include "SliceStackResampler.h"
#include "VolumeChecks.h"

#include "wvc/core/Error.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDICOMDirectory.h>
#include <vtkDICOMItem.h>
#include <vtkDICOMMetaData.h>
#include <vtkDICOMReader.h>
#include <vtkDICOMTag.h>
#include <vtkDICOMValue.h>
#include <vtkDataObject.h>
#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <sys/stat.h>

namespace wvc {
namespace {

bool isDirectory(const std::string& path) {
    struct stat info {};
    return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

std::string degrees(double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.1f", v);
    return buffer;
}

struct ProgressRelay {
    const Progress* progress = nullptr;
    vtkDICOMReader* reader = nullptr;
};

void relayProgress(vtkObject*, unsigned long, void* clientData, void* callData) {
    auto* relay = static_cast<ProgressRelay*>(clientData);
    const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
    (*relay->progress)("load", 0.1 + 0.6 * fraction);
    if (relay->progress->cancelled())
        relay->reader->SetAbortExecute(1);
}

/// Reads `count` doubles of `tag` for slice (file, frame); false if absent.
bool readDoubles(vtkDICOMMetaData* meta, int file, int frame, vtkDICOMTag tag, double* out,
                 unsigned count) {
    const vtkDICOMValue& value = meta->Get(file, frame, tag);
    if (!value.IsValid() || value.GetNumberOfValues() < count)
        return false;
    value.GetValues(out, count);
    for (unsigned v = 0; v < count; ++v)
        if (!std::isfinite(out[v]))
            return false;
    return true;
}

/// `text` without leading and trailing spaces (DICOM pads IS and LO values).
std::string trimmedText(const std::string& text) {
    const auto first = text.find_first_not_of(' ');
    if (first == std::string::npos)
        return {};
    return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

/// How a series is named to the user: `#5 "Prone" (CT, 361 files, UID 1.2.3)`.
std::string describeSeries(vtkDICOMDirectory* directory, int series) {
    const vtkDICOMItem& record = directory->GetSeriesRecord(series);
    const std::string number = trimmedText(record.Get(DC::SeriesNumber).AsString());
    std::string text = number.empty() ? std::string() : "#" + number;
    const std::string description = trimmedText(record.Get(DC::SeriesDescription).AsString());
    if (!description.empty())
        text += (text.empty() ? "\"" : " \"") + description + "\"";
    const std::string modality = trimmedText(record.Get(DC::Modality).AsString());
    const std::string uid = trimmedText(record.Get(DC::SeriesInstanceUID).AsString());
    text += (text.empty() ? "(" : " (") + (modality.empty() ? "no modality" : modality) + ", " +
            std::to_string(directory->GetFileNamesForSeries(series)->GetNumberOfValues()) +
            " files" + (uid.empty() ? std::string() : ", UID " + uid) + ")";
    return text;
}

} // namespace

DicomSeriesReader::DicomSeriesReader(const std::string& path, VolumeReaderMessages& messages,
                                     std::string wantedSeries)
    : path_(path), name_((isDirectory(path) ? "DICOM folder " : "DICOM file ") + path),
      messages_(messages), wantedSeries_(std::move(wantedSeries)) {}

std::vector<DicomSeriesInfo> DicomSeriesReader::listSeries() {
    auto directory = vtkSmartPointer<vtkDICOMDirectory>::New();
    messages_.watch(directory);
    directory->SetDirectoryName(path_.c_str());
    directory->SetScanDepth(2);
    directory->RequirePixelDataOn();
    directory->Update();
    messages_.clearErrors(); // unreadable files are skipped by the scan, not fatal
    std::vector<DicomSeriesInfo> list;
    for (int s = 0; s < directory->GetNumberOfSeries(); ++s) {
        const vtkDICOMItem& record = directory->GetSeriesRecord(s);
        DicomSeriesInfo info;
        info.label = describeSeries(directory, s);
        info.modality = trimmedText(record.Get(DC::Modality).AsString());
        info.files = directory->GetFileNamesForSeries(s)->GetNumberOfValues();
        for (const vtkDICOMTag& tag :
             {vtkDICOMTag(DC::SeriesInstanceUID), vtkDICOMTag(DC::SeriesDescription),
              vtkDICOMTag(DC::SeriesNumber)})
            if (info.selector.empty())
                info.selector = trimmedText(record.Get(tag).AsString());
        list.push_back(info);
    }
    return list;
}

LoadedVolume DicomSeriesReader::read(const Progress& progress) {
    progress("load", 0.0);
    vtkSmartPointer<vtkStringArray> files = chooseSeriesFiles();
    progress.check();
    auto reader = vtkSmartPointer<vtkDICOMReader>::New();
    messages_.watch(reader);
    reader->SetFileNames(files);
    reader->SetMemoryRowOrderToFileNative();
    reader->AutoRescaleOff(); // each slice's own slope/intercept is applied below
    readHeader(reader);
    SliceStack stack = describeSlices(reader);
    sortAlongNormal(stack);
    if (stack.positions.size() >= size_t(kMinSlices))
        SeriesGeometry early(stack); // refuses missing or duplicate slices before decoding
    readPixels(reader, progress);
    stack.hu = sortedHounsfieldSlices(reader->GetOutput());
    noteOddSlices(stack);
    LoadedVolume volume = toRectilinearVolume(stack, progress);
    progress("load", 1.0);
    return volume;
}

vtkSmartPointer<vtkStringArray> DicomSeriesReader::chooseSeriesFiles() {
    auto directory = vtkSmartPointer<vtkDICOMDirectory>::New();
    messages_.watch(directory);
    const bool folder = isDirectory(path_);
    if (folder) {
        directory->SetDirectoryName(path_.c_str());
        directory->SetScanDepth(2);
    } else {
        vtkNew<vtkStringArray> names;
        names->InsertNextValue(path_);
        directory->SetInputFileNames(names);
    }
    directory->RequirePixelDataOn();
    directory->Update();
    messages_.clearErrors(); // unreadable files are skipped by the scan, not fatal
    if (directory->GetNumberOfSeries() > 0)
        return pickCtSeries(directory);
    if (folder)
        throw InputError("no DICOM image found in folder " + path_);
    vtkNew<vtkDICOMReader> probe;
    if (!probe->CanReadFile(path_.c_str()))
        throw InputError(path_ + " is neither a readable DICOM image nor a volume file " +
                         "of a supported type (.nii, .nii.gz, .mha, .mhd, .nrrd, .nhdr, .vti)");
    auto single = vtkSmartPointer<vtkStringArray>::New(); // let the reader judge it
    single->InsertNextValue(path_);
    return single;
}

vtkSmartPointer<vtkStringArray> DicomSeriesReader::pickCtSeries(vtkDICOMDirectory* directory) {
    if (!wantedSeries_.empty()) {
        const int wanted = findWantedSeries(directory);
        seriesUid_ = directory->GetSeriesRecord(wanted).Get(DC::SeriesInstanceUID).AsString();
        notes_.push_back("read the series asked for: " + describeSeries(directory, wanted));
        return directory->GetFileNamesForSeries(wanted);
    }
    const int seriesCount = directory->GetNumberOfSeries();
    int best = -1;
    vtkIdType bestCount = 0;
    std::vector<int> ctSeries;
    std::map<std::string, int> modalities;
    for (int s = 0; s < seriesCount; ++s) {
        const std::string modality = directory->GetSeriesRecord(s).Get(DC::Modality).AsString();
        ++modalities[modality.empty() ? "unknown" : modality];
        const vtkIdType count = directory->GetFileNamesForSeries(s)->GetNumberOfValues();
        if (modality != "CT")
            continue;
        ctSeries.push_back(s);
        if (count > bestCount) {
            best = s;
            bestCount = count;
        }
    }
    if (best < 0 && seriesCount == 1)
        return directory->GetFileNamesForSeries(0); // readHeader() says precisely what it is
    if (best < 0) {
        std::string found;
        for (const auto& [modality, count] : modalities)
            found += (found.empty() ? "" : ", ") + modality;
        throw InputError(name_ + " holds no CT image (modality " + found + ")");
    }
    seriesUid_ = directory->GetSeriesRecord(best).Get(DC::SeriesInstanceUID).AsString();
    if (ctSeries.size() > 1) {
        std::string others;
        for (int s : ctSeries)
            if (s != best)
                others += (others.empty() ? "" : "; ") + describeSeries(directory, s);
        notes_.push_back("chose CT series " + describeSeries(directory, best) + ", the most " +
                         "files of " + std::to_string(ctSeries.size()) + " CT series; also " +
                         "here: " + others +
                         " (choose one with --series NUMBER, UID or \"DESCRIPTION\")");
    }
    return directory->GetFileNamesForSeries(best);
}

int DicomSeriesReader::findWantedSeries(vtkDICOMDirectory* directory) const {
    std::vector<int> matches;
    std::string all;
    for (int s = 0; s < directory->GetNumberOfSeries(); ++s) {
        const vtkDICOMItem& record = directory->GetSeriesRecord(s);
        if (trimmedText(record.Get(DC::SeriesInstanceUID).AsString()) == wantedSeries_ ||
            trimmedText(record.Get(DC::SeriesNumber).AsString()) == wantedSeries_ ||
            trimmedText(record.Get(DC::SeriesDescription).AsString()) == wantedSeries_)
            matches.push_back(s);
        all += (all.empty() ? "" : "; ") + describeSeries(directory, s);
    }
    if (matches.empty())
        throw InputError(name_ + " holds no series " + wantedSeries_ + " (it holds: " + all + ")");
    if (matches.size() > 1)
        throw InputError(name_ + " holds several series that match " + wantedSeries_ +
                         "; give the UID of one (" + all + ")");
    return matches.front();
}

void DicomSeriesReader::failOnErrors(vtkDICOMReader* reader, const std::string& doing) {
    const unsigned long code = reader->GetErrorCode();
    if (!messages_.hasErrors() && code == vtkErrorCode::NoError)
        return;
    std::string why = messages_.hasErrors() ? messages_.firstError()
                                            : VolumeReaderMessages::describeErrorCode(code);
    throw InputError("cannot " + doing + " " + name_ + ": " + why);
}

void DicomSeriesReader::readHeader(vtkDICOMReader* reader) {
    reader->UpdateInformation();
    failOnErrors(reader, "read");
    vtkDICOMMetaData* meta = reader->GetMetaData();
    vtkInformation* info = reader->GetOutputInformation(0);
    if (meta->Get(DC::SamplesPerPixel).AsInt() > 1)
        checkSingleComponent(meta->Get(DC::SamplesPerPixel).AsInt(), name_); // colour
    const std::string modality = meta->Get(DC::Modality).AsString();
    const std::string sopClass = meta->Get(DC::SOPClassUID).AsString();
    const bool ctStorage = sopClass == "1.2.840.10008.5.1.4.1.1.2" || // CT Image Storage
                           sopClass == "1.2.840.10008.5.1.4.1.1.2.1"; // Enhanced CT
    if (modality != "CT" && !(modality.empty() && ctStorage))
        throw InputError(name_ + " is not a CT image (modality " +
                         (modality.empty() ? std::string("unknown") : modality) + ")");
    checkSingleComponent(vtkImageData::GetNumberOfScalarComponents(info), name_);
    if (seriesUid_.empty())
        seriesUid_ = meta->Get(DC::SeriesInstanceUID).AsString();
    dicom_ = readDicomSource(meta);
    int extent[6] = {0, -1, 0, -1, 0, -1};
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    const std::array<int, 3> dims{extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
                                  extent[5] - extent[4] + 1};
    if (reader->GetTimeDimension() > 1)
        throw InputError(name_ + " holds " + std::to_string(reader->GetTimeDimension()) +
                         " acquisitions of the same slices (a time series); give one volume");
    checkVolumeSize(dims, 4, name_); // stored values plus the int16 copy
}

void DicomSeriesReader::readPixels(vtkDICOMReader* reader, const Progress& progress) {
    ProgressRelay relay{&progress, reader};
    vtkNew<vtkCallbackCommand> observer;
    observer->SetCallback(relayProgress);
    observer->SetClientData(&relay);
    const unsigned long tag = reader->AddObserver(vtkCommand::ProgressEvent, observer);
    messages_.takeStderrText(); // forget what the header pass printed
    reader->Update();
    reader->RemoveObserver(tag);
    progress.check();
    failOnErrors(reader, "decode");
    judgeDecoderOutput(messages_.takeStderrText());
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    if (!image->GetPointData() || !image->GetPointData()->GetScalars() ||
        image->GetNumberOfPoints() <= 0)
        throw InputError(name_ + " holds no image data");
    checkEnoughSlices({dims[0], dims[1], dims[2]}, name_);
}

void DicomSeriesReader::noteOddSlices(const SliceStack& stack) {
    for (const SliceConsistency::Outlier& odd : SliceConsistency::outliers(stack.hu)) {
        char text[300];
        std::snprintf(
            text, sizeof text,
            "slice %d of %zu (at %.1f mm along the series) does not look like its "
            "neighbours (correlation %.2f, theirs with each other %.2f): its pixel "
            "data may be corrupt; check it before reading",
            odd.slice + 1, stack.positions.size(),
            stack.positions.empty()
                ? 0.0
                : std::sqrt(
                      std::pow(stack.positions[size_t(odd.slice)][0] - stack.positions[0][0], 2) +
                      std::pow(stack.positions[size_t(odd.slice)][1] - stack.positions[0][1], 2) +
                      std::pow(stack.positions[size_t(odd.slice)][2] - stack.positions[0][2], 2)),
            odd.withNeighbours, odd.acrossIt);
        notes_.push_back(text);
    }
}

void DicomSeriesReader::judgeDecoderOutput(const std::string& printed) {
    // GDCM prints "Error: In <file>, line N, function ...\n<what>" when a codec fails and
    // vtk-dicom then keeps whatever the buffer holds; libjpeg warns "Corrupt JPEG data: ..."
    // and goes on with the rest of the image.
    if (printed.find("Error: In ") != std::string::npos) {
        std::string what; // the first message line, e.g. libjpeg's, rather than GDCM's location
        for (size_t at = 0; at < printed.size() && what.empty();) {
            const size_t end = std::min(printed.find('\n', at), printed.size());
            const std::string line = printed.substr(at, end - at);
            if (line.find_first_not_of(" \t\r") != std::string::npos &&
                line.rfind("Error: In ", 0) != 0 && line.rfind("Warning: In ", 0) != 0)
                what = line;
            at = end + 1;
        }
        throw InputError("cannot decode " + name_ + ": its compressed pixel data is corrupt" +
                         (what.empty() ? std::string() : " (" + what + ")"));
    }
    const auto corrupt = printed.find("Corrupt JPEG data");
    if (corrupt != std::string::npos)
        notes_.push_back("the JPEG decoder reported: " +
                         printed.substr(corrupt, printed.find('\n', corrupt) - corrupt));
}

SliceStack DicomSeriesReader::describeSlices(vtkDICOMReader* reader) {
    vtkDICOMMetaData* meta = reader->GetMetaData();
    vtkIntArray* fileIndex = reader->GetFileIndexArray();
    vtkIntArray* frameIndex = reader->GetFrameIndexArray();
    const vtkIdType slices = fileIndex ? fileIndex->GetNumberOfTuples() : 0;
    if (slices <= 0 || !frameIndex || frameIndex->GetNumberOfTuples() != slices)
        throw InputError(name_ + " has slices that cannot be matched to its files");
    SliceStack stack;
    rescale_.assign(size_t(slices), HuRescale{});
    double firstOrientation[6] = {0, 0, 0, 0, 0, 0};
    for (vtkIdType k = 0; k < slices; ++k) {
        const int file = int(fileIndex->GetComponent(k, 0));
        const int frame = int(frameIndex->GetComponent(k, 0));
        double position[3], orientation[6];
        if (!readDoubles(meta, file, frame, DC::ImagePositionPatient, position, 3) ||
            !readDoubles(meta, file, frame, DC::ImageOrientationPatient, orientation, 6))
            throw InputError(name_ + " lacks the image position or orientation of slice " +
                             std::to_string(k + 1) + ", so the slices cannot be placed");
        if (k == 0)
            std::copy(orientation, orientation + 6, firstOrientation);
        for (int v = 0; v < 6; ++v)
            if (std::abs(orientation[v] - firstOrientation[v]) > 1e-3)
                throw InputError(name_ + " has slices with different orientations (e.g. a "
                                         "variable gantry tilt), which is not supported");
        stack.positions.push_back({position[0], position[1], position[2]});
        double slope = 1.0, intercept = 0.0;
        if (readDoubles(meta, file, frame, DC::RescaleSlope, &slope, 1) && slope == 0.0)
            throw InputError(name_ + " has a rescale slope of zero");
        readDoubles(meta, file, frame, DC::RescaleIntercept, &intercept, 1);
        rescale_[size_t(k)] = {slope, intercept};
    }
    stack.rowDirection = {firstOrientation[0], firstOrientation[1], firstOrientation[2]};
    stack.columnDirection = {firstOrientation[3], firstOrientation[4], firstOrientation[5]};
    double spacing[3] = {0, 0, 0};
    reader->GetOutputInformation(0)->Get(vtkDataObject::SPACING(), spacing);
    stack.pixelSpacingI = spacing[0];
    stack.pixelSpacingJ = spacing[1];
    if (!(spacing[0] > 0.0) || !(spacing[1] > 0.0) || !std::isfinite(spacing[0] + spacing[1]))
        throw InputError(name_ + " has an invalid pixel spacing");
    return stack;
}

void DicomSeriesReader::sortAlongNormal(SliceStack& stack) {
    const Vec3& r = stack.rowDirection;
    const Vec3& c = stack.columnDirection;
    const Vec3 n{r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2], r[0] * c[1] - r[1] * c[0]};
    const size_t count = stack.positions.size();
    std::vector<double> along(count);
    for (size_t k = 0; k < count; ++k)
        along[k] = n[0] * stack.positions[k][0] + n[1] * stack.positions[k][1] +
                   n[2] * stack.positions[k][2];
    order_.resize(count);
    std::iota(order_.begin(), order_.end(), size_t(0));
    std::stable_sort(order_.begin(), order_.end(),
                     [&](size_t a, size_t b) { return along[a] < along[b]; });
    std::vector<Vec3> positions(count);
    for (size_t k = 0; k < count; ++k)
        positions[k] = stack.positions[order_[k]];
    stack.positions = positions;
}

vtkSmartPointer<vtkImageData> DicomSeriesReader::sortedHounsfieldSlices(vtkImageData* image) {
    int dims[3];
    image->GetDimensions(dims);
    if (size_t(dims[2]) != order_.size())
        throw InputError(name_ + " decoded to " + std::to_string(dims[2]) + " slices instead of " +
                         std::to_string(order_.size()));
    vtkSmartPointer<vtkImageData> hu = toHounsfieldInt16(image, rescale_, nullptr);
    if (std::is_sorted(order_.begin(), order_.end()))
        return hu;
    auto sorted = vtkSmartPointer<vtkImageData>::New();
    sorted->CopyStructure(hu);
    sorted->AllocateScalars(VTK_SHORT, 1);
    const size_t slice = size_t(dims[0]) * dims[1];
    const short* src = static_cast<const short*>(hu->GetScalarPointer());
    short* dst = static_cast<short*>(sorted->GetScalarPointer());
    for (size_t k = 0; k < order_.size(); ++k)
        std::memcpy(dst + k * slice, src + order_[k] * slice, slice * sizeof(short));
    return sorted;
}

LoadedVolume DicomSeriesReader::toRectilinearVolume(SliceStack& stack, const Progress& progress) {
    const SeriesGeometry geometry(stack);
    LoadedVolume volume;
    const Vec3 n = geometry.normal();
    volume.axesLps = {stack.rowDirection[0],
                      stack.rowDirection[1],
                      stack.rowDirection[2],
                      stack.columnDirection[0],
                      stack.columnDirection[1],
                      stack.columnDirection[2],
                      n[0],
                      n[1],
                      n[2]};
    int dims[3];
    stack.hu->GetDimensions(dims);
    volume.description = "DICOM series " + (seriesUid_.empty() ? "in " + path_ : seriesUid_) +
                         " (CT, " + std::to_string(dims[2]) + " slices)";
    volume.notes = notes_;
    volume.dicom = dicom_;
    if (geometry.evenlySpaced() && !geometry.tilted()) {
        volume.ct = stack.hu;
        volume.ct->SetOrigin(stack.positions.front().data());
        const double spacingK = geometry.offsets().back() / double(dims[2] - 1);
        volume.ct->SetSpacing(stack.pixelSpacingI, stack.pixelSpacingJ, spacingK);
        return volume;
    }
    const SliceStackResampler resampler(stack, geometry);
    checkVolumeSize(resampler.outputDims(), 2, name_ + " after resampling");
    volume.ct = resampler.resample(progress);
    if (geometry.tilted())
        volume.notes.push_back("resampled gantry tilt of " + degrees(geometry.tiltDegrees()) +
                               " degrees onto a rectilinear grid along the tilted slice planes");
    if (!geometry.evenlySpaced())
        volume.notes.push_back("resampled uneven slice spacing (" + degrees(geometry.minSpacing()) +
                               " to " + degrees(geometry.maxSpacing()) + " mm) to a uniform " +
                               degrees(resampler.sliceSpacing()) + " mm");
    else
        volume.notes.push_back("slice spacing " + degrees(resampler.sliceSpacing()) + " mm");
    return volume;
}

} // namespace wvc
