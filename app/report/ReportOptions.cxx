/// @file ReportOptions.cxx
/// @brief wvc-report's options parsed with wvc_cli.

#include "ReportOptions.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"

namespace wvc {

const char* ReportOptions::usage() {
    return "usage: wvc-report STUDY -o OUT [--pdf] [--dicom] (neither: both; OUT/report.pdf, "
           "OUT/dicom/)";
}

ReportOptions ReportOptions::parse(const std::vector<std::string>& args) {
    ReportOptions o;
    std::vector<std::string> studies;
    CLI::App app("wvc-report");
    cli::configure(app);
    app.add_option("-o,--output", o.outDir);
    app.add_flag("--pdf", o.pdf);
    app.add_flag("--dicom", o.dicom);
    app.add_option("study", studies);
    cli::Wording w;
    w.usage = usage();
    w.suffix = std::string("; ") + usage();
    w.missingValueOf = {{"--output", "-o needs an output folder"}};
    if (!cli::parse(app, args, w)) {
        o.help = true;
        return o;
    }
    if (studies.size() > 1)
        throw InputError("more than one study ('" + studies[0] + "', '" + studies[1] + "')" +
                         w.suffix);
    if (studies.empty() || o.outDir.empty())
        throw InputError(std::string(studies.empty() ? "no study folder" : "no -o OUT") + w.suffix);
    o.studyDir = studies[0];
    if (!o.pdf && !o.dicom)
        o.pdf = o.dicom = true;
    return o;
}

} // namespace wvc
