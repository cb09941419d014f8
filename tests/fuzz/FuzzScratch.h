#pragma once
/// @file FuzzScratch.h
/// @brief For the fuzz targets that read files: a scratch folder of their own, sanitizer
/// reports on a copy of stderr (the scan readers point file descriptor 2 elsewhere while
/// they read), and VTK's own messages off.

#include <sanitizer/common_interface_defs.h>
#include <vtkObject.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace wvc::fuzz {

/// A fresh folder under $TMPDIR for this process, made once.
inline const std::string& scratchFolder(const char* name) {
    static const std::string dir = [name] {
        const auto d = std::filesystem::temp_directory_path() /
                       (std::string(name) + "-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d.string();
    }();
    return dir;
}

/// Call once at start-up.
inline void quietReadersLoudReports() {
    static const int reports = ::dup(2);
    __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<std::intptr_t>(reports)));
    vtkObject::GlobalWarningDisplayOff();
}

inline void writeBytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

/// One seed file: `selector` followed by the bytes of `path`.
inline void writeSeed(const std::string& dir, const std::string& name, std::uint8_t selector,
                      const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream out(dir + "/" + name, std::ios::binary | std::ios::trunc);
    out.put(static_cast<char>(selector));
    out << bytes;
}

} // namespace wvc::fuzz
