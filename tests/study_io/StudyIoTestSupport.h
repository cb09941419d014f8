#pragma once
/// @file StudyIoTestSupport.h
/// @brief Paths for the study_io tests: the shared data folder and a scratch folder.

#include <cstdlib>
#include <filesystem>
#include <string>

namespace wvc::test {

/// `$WVC_SHARED_DATA`, or "" when it is unset or missing (tests then GTEST_SKIP).
inline std::string sharedData() {
    const char* dir = std::getenv("WVC_SHARED_DATA");
    if (!dir || !std::filesystem::is_directory(dir))
        return {};
    return dir;
}

/// A fresh, empty folder under `$WVC_TEST_TMP` (or the system temp dir), one per test name.
inline std::string scratchDir(const std::string& name) {
    const char* base = std::getenv("WVC_TEST_TMP");
    std::filesystem::path root = base ? base : std::filesystem::temp_directory_path().string();
    const auto dir = root / "study_io" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

} // namespace wvc::test

#define WVC_REQUIRE_SHARED_DATA(var)                                                               \
    const std::string var = wvc::test::sharedData();                                               \
    if (var.empty())                                                                               \
    GTEST_SKIP() << "shared test data not found (set WVC_SHARED_DATA to ../shared/data)"
