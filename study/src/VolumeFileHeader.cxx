#include "VolumeFileHeader.h"

#include "wvc/core/Error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace wvc {
namespace {

constexpr std::streamoff kMaxHeaderBytes = 65536;

std::string lowerTrimmed(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char ch) { return char(std::tolower(ch)); });
    const auto first = s.find_first_not_of(" \t\r");
    const auto last = s.find_last_not_of(" \t\r");
    return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

/// A NUL or another control byte (but tab and carriage return): not header text. (VTK
/// 9.1's NRRD reader loops forever on a NUL in its header.)
bool hasControlByte(const std::string& line) {
    return std::any_of(line.begin(), line.end(), [](unsigned char ch) {
        return (ch < 0x20 && ch != '\t' && ch != '\r') || ch == 0x7f;
    });
}

/// Splits "key = value" (MetaImage) or "key: value" (NRRD); false for other lines.
bool splitField(const std::string& line, bool metaImage, std::string* key, std::string* value) {
    const auto at = metaImage ? line.find('=') : line.find(": ");
    if (at == std::string::npos)
        return false;
    // NRRD field names are exact, as VTK's reader matches them ("Sizes" or " sizes" is
    // another field); MetaImage keys are not case-sensitive.
    *key = metaImage ? lowerTrimmed(line.substr(0, at)) : line.substr(0, at);
    *value = line.substr(at + (metaImage ? 1 : 2));
    const auto first = value->find_first_not_of(" \t");
    const auto last = value->find_last_not_of(" \t\r");
    *value = first == std::string::npos ? std::string() : value->substr(first, last - first + 1);
    return true;
}

/// The numbers in "(1,0,0) (0,1,0)" or "1 0 0 0 1 0"; empty when any token is not a number.
std::vector<double> numbers(std::string text) {
    std::replace_if(
        text.begin(), text.end(), [](char ch) { return ch == '(' || ch == ')' || ch == ','; }, ' ');
    std::istringstream in(text);
    std::vector<double> values;
    std::string token;
    while (in >> token) {
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end == token.c_str() || *end != '\0' || !std::isfinite(v))
            return {};
        values.push_back(v);
    }
    return values;
}

} // namespace

VolumeFileHeader::VolumeFileHeader(const std::string& path, bool metaImage)
    : path_(path), metaImage_(metaImage) {
    std::ifstream in(path, std::ios::binary);
    std::string line, key, value;
    bool first = true;
    while (in.tellg() >= 0 && in.tellg() < kMaxHeaderBytes && std::getline(in, line)) {
        if (first) {
            magic_ = line.substr(0, 64);
            if (!magic_.empty() && magic_.back() == '\r')
                magic_.pop_back();
            first = false;
            if (!metaImage)
                continue;
        }
        if (!metaImage && lowerTrimmed(line).empty()) { // NRRD: a blank line ends the header
            if (dataFile_.empty()) {
                dataFile_ = path;
                dataOffset_ = in.tellg();
            }
            break;
        }
        if (metaImage)
            checkMetaImageLine(line);
        else if (hasControlByte(line))
            controlByte_ = true;
        if (!splitField(line, metaImage, &key, &value))
            continue;
        parseField(key, value, in.tellg());
        if (metaImage && key == "elementdatafile")
            break; // the last field of a MetaImage header
    }
    finishGeometry();
}

void VolumeFileHeader::checkMetaImageLine(const std::string& line) {
    if (!badLine_.empty())
        return;
    if (line.size() > 255 || hasControlByte(line)) {
        badLine_ = "a header line longer than 255 bytes or with a control byte";
        return;
    }
    const auto equals = line.find('=');
    const std::string key = lowerTrimmed(line.substr(0, equals));
    if (equals == std::string::npos) {
        if (!key.empty())
            badLine_ = "a header line that is not \"Key = value\"";
        return;
    }
    const bool name = !key.empty() && key.size() <= 64 && std::isalpha((unsigned char)key[0]) &&
                      std::all_of(key.begin(), key.end(),
                                  [](unsigned char ch) { return std::isalnum(ch) || ch == '_'; });
    if (!name)
        badLine_ = "a header field whose name is not letters, digits and underscores";
}

namespace {

/// Whether `text` is a whole number from 1 to 16 (an axis or channel count).
bool isSmallWholeNumber(const std::string& text) {
    return !text.empty() && text.size() <= 2 &&
           std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); }) &&
           std::stoi(text) >= 1 && std::stoi(text) <= 16;
}

} // namespace

void VolumeFileHeader::checkMetaImageStructure(const std::string& name) const {
    if (!badLine_.empty())
        throw InputError(name + " is not a MetaImage file (" + badLine_ + ")");
    const std::pair<const char*, const char*> required[] = {{"ndims", "NDims"},
                                                            {"dimsize", "DimSize"},
                                                            {"elementtype", "ElementType"},
                                                            {"elementdatafile", "ElementDataFile"}};
    for (const auto& [key, shown] : required)
        if (!fields_.count(key))
            throw InputError(name + " has no " + shown + " field in its header");
    // MetaIO reads NDims values for each per-axis field and allocates the channels per voxel
    // as the header says: a huge count made it loop for hours (fuzz_volume_files found it).
    if (!isSmallWholeNumber(ndims_))
        throw InputError(name + " has no usable NDims (\"" + ndims_.substr(0, 32) +
                         "\"; 1 to 16 axes)");
    if (fields_.count("elementnumberofchannels") && !isSmallWholeNumber(channels_))
        throw InputError(name + " has no usable ElementNumberOfChannels (\"" +
                         channels_.substr(0, 32) + "\"; 1 to 16)");
}

void VolumeFileHeader::parseField(const std::string& key, const std::string& value,
                                  std::streamoff next) {
    const std::string lower = lowerTrimmed(value);
    fields_.insert(key);
    if (key == "encoding")
        encoding_ = lower;
    if (!metaImage_ && key == "dimension")
        dimension_ = lower;
    if (metaImage_ && key == "ndims")
        ndims_ = lower;
    if (metaImage_ && key == "elementnumberofchannels")
        channels_ = lower;
    if (!metaImage_ && key == "sizes") {
        sizes_ = lower;
        sizesBeforeDimension_ = sizesBeforeDimension_ || dimension_.empty();
    }
    if ((key == "compresseddata" && lower == "true") || (key == "encoding" && lower != "raw") ||
        key == "line skip" || key == "byte skip" || (key == "headersize" && lower != "0"))
        checkable_ = false;
    if (key == "elementdatafile" || key == "data file" || key == "datafile") {
        if (lower == "local") {
            dataFile_ = path_;
            dataOffset_ = next;
        } else if (lower.find("list") != std::string::npos || value.find('%') != value.npos) {
            checkable_ = false;
            dataFileList_ = true;
        } else {
            dataFile_ = (std::filesystem::path(path_).parent_path() / value).string();
            dataOffset_ = 0;
        }
    }
    if (key == "space")
        rasSpace_ = lower == "right-anterior-superior" || lower == "ras";
    const bool axesKey =
        metaImage_ ? (key == "transformmatrix" || key == "rotation" || key == "orientation")
                   : key == "space directions";
    const bool originKey = metaImage_ ? (key == "offset" || key == "position" || key == "origin")
                                      : key == "space origin";
    const std::vector<double> v = numbers(value);
    if (axesKey && v.size() == 9) {
        std::copy(v.begin(), v.end(), axesLps_.begin());
        hasAxes_ = true;
    }
    if (originKey && v.size() == 3) {
        std::copy(v.begin(), v.end(), originLps_.begin());
        hasOrigin_ = true;
    }
}

void VolumeFileHeader::finishGeometry() {
    const double flip = rasSpace_ ? -1.0 : 1.0; // RAS to LPS negates x and y
    for (int axis = 0; axis < 3 && hasAxes_; ++axis) {
        double* u = &axesLps_[axis * 3];
        const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        if (!(length > 0.0)) {
            hasAxes_ = false;
            axesLps_ = {1, 0, 0, 0, 1, 0, 0, 0, 1};
            break;
        }
        u[0] *= flip / length;
        u[1] *= flip / length;
        u[2] /= length;
    }
    originLps_[0] *= flip;
    originLps_[1] *= flip;
}

bool VolumeFileHeader::sizesMatchDimension() const {
    const auto whole = [](const std::string& token) {
        return !token.empty() && token.size() <= 9 &&
               std::all_of(token.begin(), token.end(),
                           [](unsigned char ch) { return std::isdigit(ch); }) &&
               std::stol(token) > 0;
    };
    if (sizesBeforeDimension_ || !whole(dimension_) || std::stol(dimension_) > 16)
        return false;
    std::istringstream in(sizes_);
    std::string token;
    long count = 0;
    while (in >> token) {
        if (!whole(token))
            return false;
        ++count;
    }
    return count == std::stol(dimension_);
}

void VolumeFileHeader::checkNrrdStructure(const std::string& name) const {
    const bool magic = magic_.size() == 8 && magic_.compare(0, 7, "NRRD000") == 0 &&
                       magic_[7] >= '1' && magic_[7] <= '5';
    if (!magic)
        throw InputError(name + " is not a NRRD file (its first line is not NRRD0001 to NRRD0005)");
    if (controlByte_)
        throw InputError(name + " is not a NRRD file (a control byte in its header)");
    for (const char* field : {"type", "dimension", "sizes", "encoding"})
        if (!fields_.count(field))
            throw InputError(name + " has no \"" + field + "\" field in its header");
    if (!sizesMatchDimension())
        throw InputError(name + " has no usable \"dimension\" and \"sizes\" (1 to 16 axes, a " +
                         "positive whole number of voxels each)");
    static const std::set<std::string> encodings{"raw", "ascii", "text", "txt", "gzip", "gz"};
    if (!encodings.count(encoding_))
        throw InputError(name + " has an encoding wvc cannot read (\"" + encoding_.substr(0, 32) +
                         "\"; raw, ascii or gzip)");
    std::error_code error;
    if (!dataFileList_ &&
        (dataFile_.empty() || !std::filesystem::is_regular_file(dataFile_, error)))
        throw InputError(name + " has no voxel data (no blank line after its header, or no "
                                "data file)");
}

void VolumeFileHeader::checkDataComplete(const std::array<int, 3>& dims, int bytesPerVoxel,
                                         const std::string& name) const {
    if (!checkable_ || dataFile_.empty() || dataOffset_ < 0)
        return;
    std::error_code error;
    const auto size = std::filesystem::file_size(dataFile_, error);
    if (error)
        throw InputError(name + " refers to a voxel data file that cannot be read (" + dataFile_ +
                         ")");
    const double needed = double(dims[0]) * dims[1] * dims[2] * bytesPerVoxel;
    const double available = double(size) - double(dataOffset_);
    if (available < needed)
        throw InputError(name + " is truncated: it holds " +
                         std::to_string((long long)std::max(available, 0.0)) + " of the " +
                         std::to_string((long long)needed) +
                         " bytes of voxel data its header announces");
}

} // namespace wvc
