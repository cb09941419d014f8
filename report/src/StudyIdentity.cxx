#include "wvc/report/StudyIdentity.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace wvc {

namespace {
/// FNV-1a, 64 bit, with a seed: two of them make the 128 bits of a generated UID.
std::uint64_t fnv1a(const std::string& text, std::uint64_t seed) {
    std::uint64_t h = 14695981039346656037ull ^ seed;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}
} // namespace

std::string uidFromBytes(const unsigned char (&bytes)[16]) {
    // The 128-bit number in decimal: repeated division of the big-endian bytes by 10.
    unsigned char n[16];
    std::copy(bytes, bytes + 16, n);
    std::string digits;
    bool nonzero = true;
    while (nonzero) {
        unsigned remainder = 0;
        nonzero = false;
        for (unsigned char& b : n) {
            const unsigned value = (remainder << 8) | b;
            b = static_cast<unsigned char>(value / 10);
            remainder = value % 10;
            nonzero = nonzero || b != 0;
        }
        digits += static_cast<char>('0' + remainder);
    }
    std::reverse(digits.begin(), digits.end());
    return "2.25." + digits;
}

StudyIdentity StudyIdentity::of(const StudyInfo& info, const std::string& studyJsonText) {
    StudyIdentity id;
    id.source = info.source;
    if (info.dicom.present()) {
        id.fromDicom = true;
        id.ids = info.dicom;
        return id;
    }
    const std::uint64_t a = fnv1a(studyJsonText, 0x77766321u);
    const std::uint64_t b = fnv1a(studyJsonText, 0x2e32352eu);
    unsigned char bytes[16];
    for (int i = 0; i < 8; ++i) {
        bytes[i] = static_cast<unsigned char>(a >> (56 - 8 * i));
        bytes[8 + i] = static_cast<unsigned char>(b >> (56 - 8 * i));
    }
    bytes[0] &= 0x7f; // keeps the decimal under 39 digits, the UID under 64 characters
    char patient[32];
    std::snprintf(patient, sizeof patient, "WVC-%012llx",
                  static_cast<unsigned long long>(a & 0xffffffffffffull));
    id.ids.patientId = patient;
    id.ids.patientName = "WVC^STUDY";
    id.ids.studyInstanceUid = uidFromBytes(bytes);
    id.ids.studyId = "1";
    id.ids.studyDescription = "CT colonography (wvc, not from DICOM)";
    return id;
}

} // namespace wvc
