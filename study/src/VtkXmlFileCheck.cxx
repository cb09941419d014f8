#include "VtkXmlFileCheck.h"

#include "XmlStartTag.h"
#include "XmlTagScanner.h"

#include "wvc/core/Error.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace wvc {

namespace {

double typeBytes(const std::string& type) {
    if (type == "Int8" || type == "UInt8" || type == "Char")
        return 1;
    if (type == "Int16" || type == "UInt16")
        return 2;
    if (type == "Int32" || type == "UInt32" || type == "Float32")
        return 4;
    return 8;
}

/// @brief Reads the decoded bytes of one block header from the file: raw, or base64 text.
class HeaderSource {
public:
    HeaderSource(const std::string& path, bool base64)
        : in_(path, std::ios::binary), base64_(base64) {}

    /// `n` decoded bytes from file offset `at` (fewer when the file ends first).
    std::vector<unsigned char> read(std::uint64_t at, std::size_t n) {
        in_.clear();
        in_.seekg(static_cast<std::streamoff>(at));
        std::vector<unsigned char> out;
        if (!base64_) {
            out.resize(n);
            in_.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(n));
            out.resize(static_cast<std::size_t>(std::max<std::streamsize>(in_.gcount(), 0)));
            return out;
        }
        unsigned bits = 0;
        int count = 0;
        char ch;
        while (out.size() < n && in_.get(ch)) {
            const int v = sextet(ch);
            if (v == -2)
                continue; // white space between the base64 characters
            if (v < 0)
                break;
            bits = (bits << 6) | unsigned(v);
            if ((count += 6) >= 8) {
                count -= 8;
                out.push_back(static_cast<unsigned char>(bits >> count));
            }
        }
        return out;
    }

private:
    static int sextet(char ch) {
        if (ch >= 'A' && ch <= 'Z')
            return ch - 'A';
        if (ch >= 'a' && ch <= 'z')
            return ch - 'a' + 26;
        if (ch >= '0' && ch <= '9')
            return ch - '0' + 52;
        if (ch == '+' || ch == '/')
            return ch == '+' ? 62 : 63;
        return std::isspace(static_cast<unsigned char>(ch)) ? -2 : -1;
    }
    std::ifstream in_;
    bool base64_;
};

/// @brief The file-wide facts the block headers are checked against.
struct VtiLayout {
    std::uint64_t fileBytes = 0;
    std::size_t wordBytes = 4; ///< header_type UInt32 or UInt64
    bool bigEndian = false;
    bool compressed = false;
    double maxValues = 0; ///< the most values one array of the file can carry
};

/// The largest ratio of uncompressed to compressed bytes a VTK compressor can reach: deflate
/// stays under 1032:1 and LZ4 under 256:1; LZMA has no small bound, so a generous one.
double largestExpansion(const std::string& compressor) {
    return compressor == "vtkLZMADataCompressor" ? double(1 << 16) : 1032.0;
}

std::uint64_t word(const std::vector<unsigned char>& b, std::size_t i, const VtiLayout& l) {
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < l.wordBytes; ++k) {
        const std::size_t at = i * l.wordBytes + (l.bigEndian ? k : l.wordBytes - 1 - k);
        v = (v << 8) | b[at];
    }
    return v;
}

/// Checks the block header at `at` of one array holding at most `maxBytes` bytes.
void checkBlockHeader(HeaderSource& source, std::uint64_t at, double maxBytes, const VtiLayout& l,
                      const std::string& name) {
    const std::vector<unsigned char> head = source.read(at, 3 * l.wordBytes);
    if (head.size() < 3 * l.wordBytes)
        throw InputError(name + " has a compressed array without its block header");
    const std::uint64_t blocks = word(head, 0, l), blockSize = word(head, 1, l),
                        lastSize = word(head, 2, l);
    if (double(blocks) * double(l.wordBytes) > double(l.fileBytes))
        throw InputError(name +
                         " has a compressed array announcing more blocks than the file holds");
    const std::uint64_t fullBlocks = blocks - (lastSize != 0 && blocks > 0 ? 1 : 0);
    if ((fullBlocks > 0 && double(blockSize) > maxBytes) || double(lastSize) > maxBytes)
        throw InputError(name + " has a compressed array announcing blocks larger than its image");
    const double values = (double(fullBlocks) * double(blockSize) + double(lastSize)) / 8.0;
    if (values > l.maxValues)
        throw InputError(name + " has a compressed array announcing more data than the file holds");
    const std::vector<unsigned char> all =
        source.read(at, static_cast<std::size_t>((3 + blocks) * l.wordBytes));
    if (all.size() < (3 + blocks) * l.wordBytes)
        throw InputError(name + " has a compressed array with a cut block header");
    for (std::uint64_t i = 0; i < blocks; ++i)
        if (word(all, static_cast<std::size_t>(3 + i), l) > l.fileBytes)
            throw InputError(name + " has a compressed block larger than the file");
}

/// The file offset of the '_' that starts the appended data, the first byte after white
/// space from `from` (the end of the AppendedData tag), as VTK takes it; 0 when it is not '_'.
std::uint64_t appendedDataStart(const std::string& path, std::uint64_t from) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(from));
    char ch;
    for (std::uint64_t at = from; in.get(ch); ++at)
        if (!std::isspace(static_cast<unsigned char>(ch)))
            return ch == '_' ? at : 0;
    return 0;
}

/// Throws when `count` values (of attribute `what` of a start tag) cannot fit in the file.
void checkCount(const XmlStartTag& tag, const std::string& what, double perItem, const VtiLayout& l,
                const std::string& name) {
    if (!tag.has(what))
        return;
    const double count = std::atof(tag[what].c_str());
    if (!(count * perItem <= l.maxValues))
        throw InputError(name + " announces " + what + "=\"" + tag[what] +
                         "\", more than the file holds");
}

/// True when `piece` lies within `whole` on every axis.
bool extentWithin(const long long* piece, const long long* whole) {
    for (int axis = 0; axis < 3; ++axis)
        if (piece[2 * axis] < whole[2 * axis] || piece[2 * axis + 1] > whole[2 * axis + 1])
            return false;
    return true;
}

/// The extent and counts of the file's elements, checked against what the file can carry,
/// and each image piece against the image's WholeExtent: VTK reads a piece outside it as a
/// part of the image, copying from where the piece has no data.
void checkAnnouncedSizes(const std::vector<ScannedXmlTag>& tags, const VtiLayout& l,
                         double& maxImagePoints, const std::string& name) {
    maxImagePoints = 0;
    long long whole[6] = {};
    bool haveWhole = false;
    for (const ScannedXmlTag& scanned : tags) {
        const XmlStartTag tag(scanned.text);
        if (scanned.name == "ImageData" || (scanned.name == "Piece" && tag.has("Extent"))) {
            std::istringstream extent(tag[scanned.name == "Piece" ? "Extent" : "WholeExtent"]);
            long long e[6];
            if (!(extent >> e[0] >> e[1] >> e[2] >> e[3] >> e[4] >> e[5]))
                throw InputError(name + " has no " +
                                 (scanned.name == "Piece" ? "Extent" : "WholeExtent"));
            if (scanned.name == "ImageData") {
                std::copy(e, e + 6, whole);
                haveWhole = true;
            } else if (haveWhole && !extentWithin(e, whole))
                throw InputError(name + " has a piece outside its image's WholeExtent");
            const auto side = [&](int axis) { // in double: no overflow on any extent
                return std::max(double(e[2 * axis + 1]) - double(e[2 * axis]) + 1.0, 0.0);
            };
            const double points = side(0) * side(1) * side(2);
            if (points > l.maxValues)
                throw InputError(name + " has an image extent larger than the file holds");
            maxImagePoints = std::max(maxImagePoints, points);
        }
        if (scanned.name == "Piece") {
            checkCount(tag, "NumberOfPoints", 3, l, name);
            for (const char* cells : {"NumberOfVerts", "NumberOfLines", "NumberOfStrips",
                                      "NumberOfPolys", "NumberOfCells"})
                checkCount(tag, cells, 1, l, name);
        }
    }
}

} // namespace

void checkVtkXmlFile(const std::string& path, const std::string& name) {
    const std::vector<ScannedXmlTag> tags = scanXmlStartTags(
        path, name, {"VTKFile", "ImageData", "Piece", "DataArray", "AppendedData"}, "AppendedData");
    XmlStartTag root("");
    for (const ScannedXmlTag& tag : tags)
        if (tag.name == "VTKFile") {
            root = XmlStartTag(tag.text);
            break;
        }
    VtiLayout l;
    std::error_code error;
    l.fileBytes = std::filesystem::file_size(path, error);
    l.wordBytes = root["header_type"] == "UInt64" ? 8 : 4;
    l.bigEndian = root["byte_order"] == "BigEndian";
    l.compressed = root.has("compressor");
    // Every encoding spends at least one byte a value (raw, base64, ASCII "0 "), so an array
    // holds at most as many values as the file has bytes, times the codec's expansion.
    l.maxValues =
        (double(l.fileBytes) + 1.0) * (l.compressed ? largestExpansion(root["compressor"]) : 1.0);
    double maxImagePoints = 0;
    checkAnnouncedSizes(tags, l, maxImagePoints, name);
    if (!l.compressed)
        return;
    const bool hasAppended = !tags.empty() && tags.back().name == "AppendedData";
    const std::uint64_t underscore = hasAppended ? appendedDataStart(path, tags.back().end) : 0;
    if (hasAppended && underscore == 0)
        throw InputError(name + " has appended data that does not start with \"_\"");
    HeaderSource raw(path, false), base64(path, true);
    HeaderSource& appendedSource =
        hasAppended && XmlStartTag(tags.back().text)["encoding"] == "raw" ? raw : base64;
    for (const ScannedXmlTag& scanned : tags) {
        if (scanned.name != "DataArray")
            continue;
        const XmlStartTag tag(scanned.text);
        const double maxBytes =
            maxImagePoints > 0
                ? maxImagePoints * std::max(std::atof(tag["NumberOfComponents"].c_str()), 1.0) *
                      typeBytes(tag["type"])
                : l.maxValues * 8.0;
        // As VTK reads an array: an "offset" attribute makes it appended whatever its
        // "format" says; otherwise "binary" is inline base64 and anything else ASCII.
        if (!tag.has("offset")) {
            if (tag["format"] == "binary")
                checkBlockHeader(base64, scanned.end, maxBytes, l, name);
            continue;
        }
        const std::string offset = tag["offset"];
        if (!hasAppended || offset.empty() ||
            !std::all_of(offset.begin(), offset.end(),
                         [](unsigned char ch) { return std::isdigit(ch); }) ||
            offset.size() > 18)
            throw InputError(name + " has an appended array without its data");
        checkBlockHeader(appendedSource, underscore + 1 + std::stoull(offset), maxBytes, l, name);
    }
}

} // namespace wvc
