/// @file main.cxx
/// @brief wvc-phantom: writes a synthetic CT colonography phantom (NIfTI), its true lumen
/// mask and its ground truth JSON, and/or the CT as a DICOM series folder.

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"
#include "wvc/phantom/Phantom.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace {

const char* const kUsage = "usage: wvc-phantom [-o CT.nii.gz] [--dicom OUT_DIR "
                           "[--same-study-as DICOM]] [--size full|medium|small] [--seed N]";

struct Arguments {
    std::string output;
    std::string dicomFolder;
    wvc::PhantomDicomOptions dicomOptions;
    wvc::PhantomOptions options;
    bool help = false;
};

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::uint32_t parseSeed(const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || text[0] == '-' || *end != '\0' || errno != 0 || v > 0xffffffffull)
        throw wvc::InputError("--seed needs a number from 0 to 4294967295, got '" + text + "'");
    return static_cast<std::uint32_t>(v);
}

Arguments parseArguments(int argc, char** argv) {
    Arguments a;
    std::string size, seed;
    CLI::App app("wvc-phantom");
    wvc::cli::configure(app);
    app.add_option("-o,--output", a.output);
    app.add_option("--dicom", a.dicomFolder);
    app.add_option("--same-study-as", a.dicomOptions.sameStudyAs);
    app.add_option("--size", size);
    app.add_option("--seed", seed);
    wvc::cli::Wording wording;
    wording.usage = kUsage;
    wording.unknownOption = std::string("unknown argument '%s' (") + kUsage + ")";
    wording.extraArgument = wording.unknownOption;
    wording.missingValue = std::string("%s needs a value (") + kUsage + ")";
    if (!wvc::cli::parse(app, argc, argv, wording)) {
        a.help = true;
        return a;
    }
    if (!size.empty())
        a.options.size = wvc::parsePhantomSize(size);
    if (app.count("--seed"))
        a.options.seed = parseSeed(seed);
    if (a.output.empty() && a.dicomFolder.empty())
        throw wvc::InputError(std::string("no output given (") + kUsage + ")");
    if (!a.dicomOptions.sameStudyAs.empty() && a.dicomFolder.empty())
        throw wvc::InputError(std::string("--same-study-as needs --dicom (") + kUsage + ")");
    struct stat st;
    if (!a.dicomOptions.sameStudyAs.empty() && ::stat(a.dicomOptions.sameStudyAs.c_str(), &st) != 0)
        throw wvc::InputError("--same-study-as: " + a.dicomOptions.sameStudyAs + " does not exist");
    while (a.dicomFolder.size() > 1 && a.dicomFolder.back() == '/')
        a.dicomFolder.pop_back();
    return a;
}

/// Fails early (before the phantom is built) when the output's folder is not writable.
void checkOutputFolder(const std::string& output) {
    const auto slash = output.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : output.substr(0, slash + 1);
    struct stat st;
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw wvc::IoError("cannot write " + output + ": folder " + dir + " does not exist");
    if (::access(dir.c_str(), W_OK) != 0)
        throw wvc::IoError("cannot write " + output + ": folder " + dir + " is not writable");
}

void checkDicomFolder(const std::string& folder) {
    struct stat st;
    if (::stat(folder.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
        throw wvc::IoError("cannot write the DICOM series: " + folder + " is a file");
    checkOutputFolder(folder);
}

void reportNifti(const wvc::Phantom& phantom, const std::string& output, double seconds) {
    const auto& t = phantom.truth;
    std::printf("wrote %s (%s phantom, seed %u, %dx%dx%d at %.1fx%.1fx%.1f mm, %.1f s to "
                "write)\n",
                output.c_str(), t.size.c_str(), t.seed, t.dims[0], t.dims[1], t.dims[2],
                t.spacingMm[0], t.spacingMm[1], t.spacingMm[2], seconds);
    std::printf("wrote %s (%zu centerline points, %zu polyps, %lld lumen voxels)\n",
                wvc::phantomTruthPath(output).c_str(), t.centerlineMm.size(), t.polyps.size(),
                t.lumenVoxels);
    const std::string truth = wvc::phantomTruthPath(output);
    const std::string stem = truth.substr(0, truth.size() - std::string(".truth.json").size());
    std::printf("wrote %s.lumen.nii.gz (true lumen mask)\n", stem.c_str());
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(int argc, char** argv) {
    const Arguments args = parseArguments(argc, argv);
    if (args.help) // parse printed the usage
        return 0;
    if (!args.output.empty()) {
        if (!endsWith(args.output, ".nii") && !endsWith(args.output, ".nii.gz"))
            throw wvc::InputError("output must end in .nii.gz or .nii: " + args.output);
        checkOutputFolder(args.output);
    }
    if (!args.dicomFolder.empty())
        checkDicomFolder(args.dicomFolder);
    auto t0 = std::chrono::steady_clock::now();
    const wvc::Phantom phantom = wvc::generatePhantom(args.options);
    std::printf("generated the %s phantom in %.1f s\n", phantom.truth.size.c_str(),
                secondsSince(t0));
    if (!args.output.empty()) {
        t0 = std::chrono::steady_clock::now();
        wvc::writePhantom(phantom, args.output);
        reportNifti(phantom, args.output, secondsSince(t0));
    }
    if (!args.dicomFolder.empty()) {
        t0 = std::chrono::steady_clock::now();
        wvc::writePhantomDicom(phantom, args.dicomFolder, args.dicomOptions);
        const auto& t = phantom.truth;
        std::printf("wrote %s (DICOM CT series, %d slices of %dx%d at %.1fx%.1f mm, %.1f mm "
                    "apart, %.1f s)\n",
                    args.dicomFolder.c_str(), t.dims[2], t.dims[0], t.dims[1], t.spacingMm[0],
                    t.spacingMm[1], t.spacingMm[2], secondsSince(t0));
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const wvc::Error& e) {
        std::cerr << "wvc-phantom: " << e.what() << "\n";
        return e.exitCode();
    } catch (const std::exception& e) {
        std::cerr << "wvc-phantom: internal error: " << e.what() << "\n";
        return 70;
    }
}
