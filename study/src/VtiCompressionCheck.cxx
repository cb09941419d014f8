#include "VtiCompressionCheck.h"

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

constexpr std::size_t kMaxXmlBytes = 1 << 20; ///< the XML part read to find the arrays

/// The element starting with `open` ("<VTKFile") at or after `from`, up to its '>'.
std::string element(const std::string& xml, const std::string& open, std::size_t from = 0) {
    const auto at = xml.find(open, from);
    if (at == std::string::npos)
        return {};
    const auto end = xml.find('>', at);
    return xml.substr(at, end == std::string::npos ? std::string::npos : end - at + 1);
}

/// The value of attribute `name` in an element's text ("" when it has none).
std::string attribute(const std::string& tag, const std::string& name) {
    const std::string key = name + "=\"";
    for (auto at = tag.find(key); at != std::string::npos; at = tag.find(key, at + 1)) {
        if (at == 0 || !std::isspace(static_cast<unsigned char>(tag[at - 1])))
            continue;
        const auto end = tag.find('"', at + key.size());
        return end == std::string::npos ? std::string()
                                        : tag.substr(at + key.size(), end - at - key.size());
    }
    return {};
}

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
    double points = 0; ///< of the WholeExtent
};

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
    const std::vector<unsigned char> all =
        source.read(at, static_cast<std::size_t>((3 + blocks) * l.wordBytes));
    if (all.size() < (3 + blocks) * l.wordBytes)
        throw InputError(name + " has a compressed array with a cut block header");
    for (std::uint64_t i = 0; i < blocks; ++i)
        if (word(all, static_cast<std::size_t>(3 + i), l) > l.fileBytes)
            throw InputError(name + " has a compressed block larger than the file");
}

} // namespace

void checkVtiCompression(const std::string& path, const std::string& name) {
    std::string xml(kMaxXmlBytes, '\0');
    {
        std::ifstream in(path, std::ios::binary);
        in.read(xml.data(), static_cast<std::streamsize>(xml.size()));
        xml.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    }
    const std::string root = element(xml, "<VTKFile");
    if (attribute(root, "compressor").empty())
        return;
    VtiLayout l;
    std::error_code error;
    l.fileBytes = std::filesystem::file_size(path, error);
    l.wordBytes = attribute(root, "header_type") == "UInt64" ? 8 : 4;
    l.bigEndian = attribute(root, "byte_order") == "BigEndian";
    std::istringstream extent(attribute(element(xml, "<ImageData"), "WholeExtent"));
    long long e[6];
    if (!(extent >> e[0] >> e[1] >> e[2] >> e[3] >> e[4] >> e[5]))
        throw InputError(name + " has no WholeExtent");
    l.points = double(std::max(e[1] - e[0] + 1, 0LL)) * double(std::max(e[3] - e[2] + 1, 0LL)) *
               double(std::max(e[5] - e[4] + 1, 0LL));
    const auto appendedAt = xml.find("<AppendedData");
    const std::string appended = element(xml, "<AppendedData");
    // As VTK reads it: the first byte after the element and white space is taken for the
    // '_' that starts the appended data, whatever it is.
    auto underscore =
        appendedAt == std::string::npos ? std::string::npos : appendedAt + appended.size();
    while (underscore < xml.size() && std::isspace(static_cast<unsigned char>(xml[underscore])))
        ++underscore;
    if (underscore < xml.size() && xml[underscore] != '_')
        throw InputError(name + " has appended data that does not start with \"_\"");
    HeaderSource raw(path, false), base64(path, true);
    HeaderSource& appendedSource = attribute(appended, "encoding") == "raw" ? raw : base64;
    for (auto at = xml.find("<DataArray"); at != std::string::npos && at < appendedAt;
         at = xml.find("<DataArray", at + 1)) {
        const std::string tag = element(xml, "<DataArray", at);
        const std::string components = attribute(tag, "NumberOfComponents");
        const double maxBytes = l.points * std::max(std::atof(components.c_str()), 1.0) *
                                typeBytes(attribute(tag, "type"));
        const std::string format = attribute(tag, "format");
        if (format == "binary") {
            checkBlockHeader(base64, at + tag.size(), maxBytes, l, name);
        } else if (format == "appended") {
            const std::string offset = attribute(tag, "offset");
            if (underscore == std::string::npos || offset.empty() ||
                !std::all_of(offset.begin(), offset.end(),
                             [](unsigned char ch) { return std::isdigit(ch); }) ||
                offset.size() > 18)
                throw InputError(name + " has an appended array without its data");
            checkBlockHeader(appendedSource, underscore + 1 + std::stoull(offset), maxBytes, l,
                             name);
        }
    }
}

} // namespace wvc
