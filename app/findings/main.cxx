/// @file main.cxx
/// @brief `wvc-findings STUDY list [--json] | add --point X,Y,Z [--size MM] [--type polyp]
/// [--note TEXT] | remove ID`: the findings of a study (STUDY/findings.json) for scripts and
/// other tools. `add` prints the new id. Any failure is one line on stderr and the exit code
/// of its kind (2 input, 4 io).

#include "FindingsOptions.h"

#include "wvc/core/Error.h"
#include "wvc/findings/CRads.h"
#include "wvc/findings/ColonSegmentEstimator.h"
#include "wvc/findings/FindingsStore.h"
#include "wvc/study/StudyFolder.h"

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

std::string fixed(double v, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

std::string padded(std::string text, std::size_t width) {
    if (text.size() < width)
        text.append(width - text.size(), ' ');
    return text + " ";
}

void list(const wvc::FindingsStore& store, bool json) {
    if (json) {
        std::cout << wvc::FindingsFile::format(store.document());
        return;
    }
    if (store.findings().empty())
        std::cout << "no findings" << std::endl;
    else
        std::cout << "id  type         segment     size_mm c_rads position_mm            note"
                  << std::endl;
    for (const wvc::Finding& f : store.findings()) {
        const auto crads = wvc::suggestedCRads(f);
        const auto& p = f.positionMm;
        std::cout << padded(std::to_string(f.id), 3) << padded(wvc::findingTypeName(f.type), 12)
                  << padded(wvc::colonSegmentName(f.segment), 11)
                  << padded(f.sizeMm > 0 ? fixed(f.sizeMm, 1) : "-", 7)
                  << padded(crads ? wvc::cradsName(*crads) : "-", 6)
                  << padded(fixed(p[0], 1) + "," + fixed(p[1], 1) + "," + fixed(p[2], 1), 22)
                  << f.note << std::endl;
    }
    const wvc::CRadsCategory study = wvc::studyCRads(store.findings());
    std::cout << "study C-RADS: " << wvc::cradsName(study) << " (" << wvc::cradsMeaning(study)
              << ")" << std::endl;
}

int add(wvc::FindingsStore& store, const wvc::FindingsOptions& o) {
    const wvc::Study summary = wvc::StudyFolder::readSummary(o.studyDir);
    const wvc::StudyInfo& info = summary.info;
    for (int a = 0; a < 3; ++a) {
        const double lo = info.originMm[a], hi = lo + (info.dims[a] - 1) * info.spacingMm[a];
        if (o.point[a] < std::min(lo, hi) - 1e-6 || o.point[a] > std::max(lo, hi) + 1e-6)
            throw wvc::InputError("--point " + fixed(o.point[0], 1) + "," + fixed(o.point[1], 1) +
                                  "," + fixed(o.point[2], 1) +
                                  " is outside the study's volume (axis " + "xyz"[a] + " from " +
                                  fixed(lo, 1) + " to " + fixed(hi, 1) + " mm)");
    }
    std::vector<std::array<double, 3>> path;
    for (const wvc::CenterlinePoint& p : summary.path)
        path.push_back(p.xyzMm);
    const wvc::ColonSegmentEstimator segments(path, info.axesLps);
    wvc::Finding f;
    f.type = *wvc::parseFindingType(o.type);
    f.positionMm = o.point;
    f.sizeMm = o.sizeMm;
    f.segment = segments.segmentOf(o.point);
    f.note = o.note;
    f.source = "wvc-findings";
    std::cout << store.add(f) << std::endl;
    return 0;
}

int run(const wvc::FindingsOptions& o) {
    if (!wvc::StudyFolder::exists(o.studyDir))
        throw wvc::InputError(o.studyDir + " is not a study folder (no complete study.json)");
    wvc::FindingsStore store(o.studyDir);
    switch (o.verb) {
    case wvc::FindingsOptions::Verb::List:
        list(store, o.json);
        return 0;
    case wvc::FindingsOptions::Verb::Add:
        return add(store, o);
    case wvc::FindingsOptions::Verb::Remove:
        store.remove(o.id);
        return 0;
    }
    return 0;
}

int fail(const std::string& message, int code) {
    std::string line = message;
    for (auto& c : line)
        if (c == '\n' || c == '\r')
            c = ' ';
    std::cerr << "wvc-findings: " << line << std::endl;
    return code;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const wvc::FindingsOptions o =
            wvc::FindingsOptions::parse(std::vector<std::string>(argv + 1, argv + argc));
        if (o.help)
            return 0;
        return run(o);
    } catch (const wvc::Error& e) {
        return fail(e.what(), e.exitCode());
    } catch (const std::exception& e) {
        return fail(std::string("internal error: ") + e.what(), 70);
    }
}
