#include "wvc/reading/ReadingFiles.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <nlohmann/json.hpp>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace wvc {

namespace {

using nlohmann::json;

constexpr char kMagic[4] = {'W', 'V', 'C', 'R'};
constexpr std::size_t kMarksHeader = 4 + 4 + 4 + 8 + 8 + 4;
constexpr std::size_t kMaxMarksFile = 512u * 1024u * 1024u;

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int b = 0; b < 4; ++b)
        out.push_back(static_cast<std::uint8_t>(v >> (8 * b)));
}
void putU64(std::vector<std::uint8_t>& out, std::uint64_t v) {
    for (int b = 0; b < 8; ++b)
        out.push_back(static_cast<std::uint8_t>(v >> (8 * b)));
}
std::uint64_t getLe(const std::uint8_t* p, int bytes) {
    std::uint64_t v = 0;
    for (int b = 0; b < bytes; ++b)
        v |= static_cast<std::uint64_t>(p[b]) << (8 * b);
    return v;
}

std::string hex(std::uint64_t v) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

bool isFile(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::vector<std::uint8_t> readBytes(const std::string& path, const char* name) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in)
        throw IoError(std::string("cannot read ") + name + ": " + std::strerror(errno));
    const std::streamoff size = in.tellg();
    if (size < 0 || static_cast<std::size_t>(size) > kMaxMarksFile)
        throw InputError(std::string(name) + " is too large to be a reading");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), size))
        throw IoError(std::string("cannot read ") + name);
    return bytes;
}

std::vector<std::uint8_t> inflateMarks(const std::uint8_t* data, std::size_t size,
                                       std::size_t count) {
    std::vector<std::uint8_t> marks(count);
    uLongf length = static_cast<uLongf>(count);
    const int rc = ::uncompress(marks.data(), &length, data, static_cast<uLong>(size));
    if (rc != Z_OK || length != count)
        throw InputError("reading.marks: the marks do not inflate to one byte per element");
    return marks;
}

ReadingRecord parseMarks(const std::vector<std::uint8_t>& bytes, const SurfaceElements& elements) {
    if (bytes.size() < kMarksHeader || std::memcmp(bytes.data(), kMagic, 4) != 0)
        throw InputError("reading.marks is not a wvc reading (no WVCR header)");
    const std::uint8_t* p = bytes.data() + 4;
    if (getLe(p, 4) != static_cast<std::uint64_t>(ReadingFiles::kVersion))
        throw InputError("reading.marks has an unsupported version");
    const std::uint64_t count = getLe(p + 4, 4);
    const std::uint64_t signature = getLe(p + 8, 8);
    ReadingRecord record;
    record.readingId = getLe(p + 16, 8);
    const std::uint64_t length = getLe(p + 24, 4);
    if (count != static_cast<std::uint64_t>(elements.count()) || signature != elements.signature())
        throw InputError("reading.marks belongs to another preparation of the study (" +
                         std::to_string(count) + " surface elements, the study has " +
                         std::to_string(elements.count()) + ")");
    if (length != bytes.size() - kMarksHeader)
        throw InputError("reading.marks is truncated or has trailing bytes");
    record.marks = inflateMarks(bytes.data() + kMarksHeader, length, count);
    for (std::uint8_t& m : record.marks)
        m &= kKnownMarkBits;
    return record;
}

/// Frames and times from reading.json, when it belongs to these marks.
void readJson(const std::string& path, ReadingRecord& record) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return; // the marks alone are a reading
    std::ostringstream text;
    text << in.rdbuf();
    const json j = json::parse(text.str(), nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.value("format", "") != "wvc-reading")
        throw InputError("reading.json is not a wvc reading");
    if (j.value("reading_id", "") != hex(record.readingId))
        return; // written for an earlier reading; the marks are newer
    if (j.contains("frames") && j["frames"].is_object())
        for (int p = 0; p < kReadingPassCount; ++p) {
            const auto& v = j["frames"].value(readingPassName(static_cast<ReadingPass>(p)), json());
            if (v.is_number_integer() && v.get<long long>() >= 0)
                record.frames[static_cast<std::size_t>(p)] = v.get<long long>();
        }
    record.started = j.value("started", "");
    record.updated = j.value("updated", "");
}

} // namespace

std::string ReadingFiles::path(const std::string& folder, const char* name) {
    return folder.empty() || folder.back() == '/' ? folder + name : folder + "/" + name;
}

std::optional<ReadingRecord> ReadingFiles::load(const std::string& folder,
                                                const SurfaceElements& elements) {
    const std::string marksPath = path(folder, kMarksName);
    if (!isFile(marksPath))
        return std::nullopt;
    ReadingRecord record = parseMarks(readBytes(marksPath, kMarksName), elements);
    readJson(path(folder, kJsonName), record);
    return record;
}

void ReadingFiles::save(const std::string& folder, const SurfaceElements& elements,
                        const ReadingRecord& record, const Coverage& coverage,
                        const ViewingRules& rules) {
    uLongf packedSize = ::compressBound(static_cast<uLong>(record.marks.size()));
    std::vector<std::uint8_t> packed(packedSize);
    if (::compress2(packed.data(), &packedSize, record.marks.data(),
                    static_cast<uLong>(record.marks.size()), 1) != Z_OK)
        throw IoError("cannot compress the seen marks");
    std::vector<std::uint8_t> bytes(kMagic, kMagic + 4);
    putU32(bytes, kVersion);
    putU32(bytes, static_cast<std::uint32_t>(record.marks.size()));
    putU64(bytes, elements.signature());
    putU64(bytes, record.readingId);
    putU32(bytes, static_cast<std::uint32_t>(packedSize));
    bytes.insert(bytes.end(), packed.begin(), packed.begin() + static_cast<long>(packedSize));
    writeFileAtomically(path(folder, kMarksName), bytes);

    json j;
    j["format"] = "wvc-reading";
    j["version"] = kVersion;
    j["marks_file"] = kMarksName;
    j["surface_elements"] = elements.count();
    j["signature"] = hex(elements.signature());
    j["reading_id"] = hex(record.readingId);
    j["surface_area_mm2"] = coverage.surfaceAreaMm2;
    j["seen"] = coverage.seen;
    j["seen_forward"] = coverage.forward;
    j["seen_backward"] = coverage.backward;
    j["seen_both"] = coverage.both;
    json frames = json::object();
    for (int p = 0; p < kReadingPassCount; ++p)
        frames[readingPassName(static_cast<ReadingPass>(p))] =
            record.frames[static_cast<std::size_t>(p)];
    j["frames"] = frames;
    j["rules"] = {{"viewing_distance_mm", rules.viewingDistanceMm},
                  {"max_grazing_deg", rules.maxGrazingDeg},
                  {"samples_across", rules.samplesAcross}};
    j["started"] = record.started;
    j["updated"] = record.updated;
    writeFileAtomically(path(folder, kJsonName), j.dump(2) + "\n");
}

std::string ReadingFiles::moveAside(const std::string& folder) {
    std::string moved;
    for (const char* name : {kMarksName, kJsonName}) {
        const std::string from = path(folder, name);
        if (!isFile(from))
            continue;
        const std::string to = from + ".old";
        if (std::rename(from.c_str(), to.c_str()) != 0)
            throw IoError("cannot move " + from + " aside: " + std::strerror(errno));
        moved += (moved.empty() ? "" : ", ") + std::string(name) + " -> " + name + ".old";
    }
    return moved;
}

} // namespace wvc
