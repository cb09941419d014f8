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

/// The first line of the usage, quoted in one-line refusals.
const char* const kShortUsage = "usage: wvc-phantom [-o CT.nii.gz] [--dicom OUT_DIR "
                                "[--same-study-as DICOM]] [--size full|medium|small] [--seed N]";
const char* const kUsage =
    "usage: wvc-phantom [-o CT.nii.gz] [--dicom OUT_DIR [--same-study-as DICOM]]\n"
    "                   [--size full|medium|small] [--seed N]\n"
    "                   [--submerged] [--kissing] [--stomach] [--oral-contrast] [--collapsed]\n"
    "                   [--tangled-sigmoid] [--rectal-tube] [--table] [--hard-cases]\n"
    "                   [--noise HU] [--slice-mm T] [--quantize HU]\n"
    "       wvc-phantom --colon-model SURFACE.vtk --spacing MM -o CT.nii.gz [--max-dim N]\n"
    "Hard cases seen on real scans (any combination; --hard-cases turns all on):\n"
    "  --submerged        >= 150 mm of the descending colon filled with tagged fluid\n"
    "  --kissing          two sigmoid loops whose walls touch over >= 20 mm\n"
    "  --stomach          a large stomach gas bubble under the left diaphragm\n"
    "  --oral-contrast    contrast-filled small-bowel loops lying against the colon\n"
    "  --collapsed        a 40 mm collapsed colon segment\n"
    "  --tangled-sigmoid  a redundant sigmoid whose loops pile up in the pelvis\n"
    "  --rectal-tube      a rectal catheter with its balloon in the rectum\n"
    "  --table            the CT table (with air inside) under the patient\n"
    "Scan artefacts: with any of them the volume is the noiseless thin-slice phantom of the\n"
    "seed (--noise 0; without these options every phantom has 18 HU of white noise) plus\n"
    "exactly the artefacts asked for, with the same anatomy, geometry and centerline:\n"
    "  --noise HU         low-dose noise, spatially correlated, of this standard deviation\n"
    "  --slice-mm T       thick slices: T mm thick (Gaussian slice profile), one every T mm\n"
    "  --quantize HU      8-bit export steps: values rounded to multiples of HU\n"
    "--colon-model voxelizes a closed colon surface (VTK legacy polydata, mm) into a CT with\n"
    "air inside it, at --spacing mm (no axis over --max-dim voxels, default 256).";

struct Arguments {
    std::string output;
    std::string dicomFolder;
    wvc::PhantomDicomOptions dicomOptions;
    wvc::PhantomOptions options;
    std::string colonModel;
    double spacingMm = 0;
    int maxDim = 256;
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

double parseNumber(const std::string& text, const char* option, double lo, double hi) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(v >= lo && v <= hi))
        throw wvc::InputError(std::string(option) + " needs a number from " +
                              std::to_string(int(lo)) + " to " + std::to_string(int(hi)) +
                              ", got '" + text + "'");
    return v;
}

/// --noise, --slice-mm and --quantize into options.artefacts.
void parseArtefacts(Arguments& a, const std::string& noise, const std::string& slice,
                    const std::string& quantize) {
    wvc::PhantomScanArtefacts& s = a.options.artefacts;
    if (!noise.empty())
        s.noiseHu = parseNumber(noise, "--noise", 0, 1000);
    if (!slice.empty())
        s.sliceMm = parseNumber(slice, "--slice-mm", 0, 20);
    if (!quantize.empty())
        s.quantizeHu = parseNumber(quantize, "--quantize", 0, 256);
    s.noiseless = !noise.empty() || !slice.empty() || !quantize.empty();
    if (s.noiseless && !a.colonModel.empty())
        throw wvc::InputError("--noise, --slice-mm and --quantize are for the synthetic "
                              "phantom, not --colon-model");
}

/// The --colon-model options: a surface, its voxel spacing and grid limit, a NIfTI output.
void parseModelOptions(Arguments& a, const std::string& spacing, const std::string& maxDim) {
    if (a.colonModel.empty()) {
        if (!spacing.empty() || !maxDim.empty())
            throw wvc::InputError("--spacing and --max-dim go with --colon-model");
        return;
    }
    if (spacing.empty())
        throw wvc::InputError("--colon-model needs --spacing MM");
    a.spacingMm = parseNumber(spacing, "--spacing", 0.2, 20);
    if (!maxDim.empty())
        a.maxDim = int(parseNumber(maxDim, "--max-dim", 16, 1024));
    if (a.options.hard.any())
        throw wvc::InputError("the hard cases are for the synthetic phantom, not --colon-model");
    if (a.output.empty() || !a.dicomFolder.empty())
        throw wvc::InputError("--colon-model writes NIfTI only: give -o CT.nii.gz");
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
    wvc::PhantomHardCases& h = a.options.hard;
    app.add_flag("--submerged", h.submerged);
    app.add_flag("--kissing", h.kissing);
    app.add_flag("--stomach", h.stomach);
    app.add_flag("--oral-contrast", h.oralContrast);
    app.add_flag("--collapsed", h.collapsed);
    app.add_flag("--tangled-sigmoid", h.tangledSigmoid);
    app.add_flag("--rectal-tube", h.rectalTube);
    app.add_flag("--table", h.table);
    bool allHard = false;
    app.add_flag("--hard-cases", allHard);
    std::string noise, slice, quantize;
    app.add_option("--noise", noise);
    app.add_option("--slice-mm", slice);
    app.add_option("--quantize", quantize);
    std::string spacing, maxDim;
    app.add_option("--colon-model", a.colonModel);
    app.add_option("--spacing", spacing);
    app.add_option("--max-dim", maxDim);
    wvc::cli::Wording wording;
    wording.usage = kUsage;
    wording.unknownOption = std::string("unknown argument '%s' (") + kShortUsage + ")";
    wording.extraArgument = wording.unknownOption;
    wording.missingValue = std::string("%s needs a value (") + kShortUsage + ")";
    if (!wvc::cli::parse(app, argc, argv, wording)) {
        a.help = true;
        return a;
    }
    if (!size.empty())
        a.options.size = wvc::parsePhantomSize(size);
    if (app.count("--seed"))
        a.options.seed = parseSeed(seed);
    if (allHard)
        a.options.hard = wvc::PhantomHardCases::all();
    parseModelOptions(a, spacing, maxDim);
    parseArtefacts(a, noise, slice, quantize);
    if (a.output.empty() && a.dicomFolder.empty())
        throw wvc::InputError(std::string("no output given (") + kShortUsage + ")");
    if (!a.dicomOptions.sameStudyAs.empty() && a.dicomFolder.empty())
        throw wvc::InputError(std::string("--same-study-as needs --dicom (") + kShortUsage + ")");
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

int voxelizeModel(const Arguments& args) {
    auto t0 = std::chrono::steady_clock::now();
    const auto surface = wvc::readColonSurface(args.colonModel);
    const wvc::Phantom phantom = wvc::voxelizeColonSurface(surface, args.spacingMm, args.maxDim);
    const auto& t = phantom.truth;
    std::printf("voxelized %s at %.2f mm into %dx%dx%d in %.1f s\n", args.colonModel.c_str(),
                t.spacingMm[0], t.dims[0], t.dims[1], t.dims[2], secondsSince(t0));
    wvc::writePhantom(phantom, args.output);
    reportNifti(phantom, args.output, secondsSince(t0));
    return 0;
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
    if (!args.colonModel.empty())
        return voxelizeModel(args);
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
