/// @file test_program_command_lines.cxx
/// @brief Every program, run for real: --help prints its usage and exits 0, a bad command line
/// is its one stderr line (in the program's own words, Qt's for the Qt programs) and exit 2.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

/// @brief One finished run of a program.
struct ProgramRun {
    int exitCode = -1;
    std::string out, err;
    /// The last line of stderr (Qt may warn before it).
    std::string lastErrLine() const {
        std::string e = err;
        while (!e.empty() && e.back() == '\n')
            e.pop_back();
        return e.substr(e.rfind('\n') == std::string::npos ? 0 : e.rfind('\n') + 1);
    }
};

std::string readAll(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class ProgramCommandLines : public testing::Test {
protected:
    void SetUp() override {
        const char* bin = std::getenv("WVC_BIN_DIR");
        ASSERT_TRUE(bin) << "WVC_BIN_DIR not set";
        bin_ = bin;
        char dir[] = "/tmp/wvc-cli-XXXXXX";
        ASSERT_TRUE(::mkdtemp(dir));
        scratch_ = dir;
        ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
        ::setenv("XDG_RUNTIME_DIR", scratch_.c_str(), 1);
    }
    void TearDown() override { std::system(("rm -rf '" + scratch_ + "'").c_str()); }

    std::string path(const std::string& program) const { return bin_ + "/" + program; }

    /// Runs `program args` (args already shell-quoted where needed).
    ProgramRun run(const std::string& program, const std::string& args) const {
        const std::string out = scratch_ + "/out", err = scratch_ + "/err";
        const std::string command = "timeout 60 '" + path(program) + "' " + args + " >'" + out +
                                    "' 2>'" + err + "' </dev/null";
        const int status = std::system(command.c_str());
        ProgramRun r;
        r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = readAll(out);
        r.err = readAll(err);
        return r;
    }

    void expectHelp(const std::string& program, const std::string& args,
                    const std::string& usageStart) const {
        const ProgramRun r = run(program, args);
        EXPECT_EQ(r.exitCode, 0) << program << " " << args << ": " << r.err;
        EXPECT_EQ(r.out.rfind(usageStart, 0), 0u) << program << " " << args << ": " << r.out;
    }

    void expectRefusal(const std::string& program, const std::string& args,
                       const std::string& line) const {
        const ProgramRun r = run(program, args);
        EXPECT_EQ(r.exitCode, 2) << program << " " << args << ": " << r.err;
        EXPECT_EQ(r.lastErrLine(), line) << program << " " << args;
        EXPECT_EQ(r.out, "") << program << " " << args;
    }

    std::string bin_, scratch_;
};

TEST_F(ProgramCommandLines, Prepare) {
    const std::string usage =
        "usage: wvc-prepare INPUT -o STUDY_DIR [--force] [--step-mm S] [--series NUMBER|UID|DESC]";
    const ProgramRun r = run("wvc-prepare", "--help");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out, usage + "\n");
    expectRefusal("wvc-prepare", "in.nii -o s --bogus",
                  "wvc-prepare: unknown option '--bogus'; " + usage);
    expectRefusal("wvc-prepare", "in.nii -o", "wvc-prepare: -o needs a study folder; " + usage);
}

TEST_F(ProgramCommandLines, Render) {
    expectHelp("wvc-render", "s --help", "usage: wvc-render STUDY --view ");
    expectRefusal("wvc-render", "s --view axial --bogus", "wvc-render: unknown option '--bogus'");
    expectRefusal("wvc-render", "s --frames", "wvc-render: --frames needs a value");
}

TEST_F(ProgramCommandLines, Server) {
    expectHelp("wvc-server", "--help", "usage: wvc-server STUDY_DIR [--listen ADDR]");
    expectRefusal("wvc-server", "s --bogus", "wvc-server: unknown option --bogus (see --help)");
    expectRefusal("wvc-server", "s --port", "wvc-server: --port needs a value");
}

TEST_F(ProgramCommandLines, HeadlessClient) {
    expectHelp("wvc-client", "--help", "usage: wvc-client --headless ADDR:PORT --token T");
    expectHelp("wvc-client", "--headless 127.0.0.1:1 -h", "usage: wvc-client --headless");
    expectRefusal("wvc-client", "--headless 127.0.0.1:1 --token",
                  "wvc-client: option --token is unknown or lacks its value");
    expectRefusal("wvc-client", "--headless 127.0.0.1:1 --bogus x --token t",
                  "wvc-client: unknown option --bogus");
}

TEST_F(ProgramCommandLines, HandheldClientKeepsQtsWords) {
    expectHelp("wvc-client", "--help-all",
               "Usage: " + path("wvc-client") +
                   " [options] [ADDR:PORT]\n"
                   "wvc handheld viewer (use --headless for the scripted client)\n");
    EXPECT_NE(run("wvc-client", "--help-all").out.find("  --qwindowgeometry <geometry>"),
              std::string::npos);
    expectRefusal("wvc-client", "--bogus=3", "wvc-client: Unknown option 'bogus'.");
    expectRefusal("wvc-client", "--token", "wvc-client: Missing value after '--token'.");
    expectRefusal("wvc-client", "-platform offscreen nowhere",
                  "wvc-client: expected ADDR:PORT, got 'nowhere'");
}

TEST_F(ProgramCommandLines, WorkstationKeepsQtsWords) {
    const ProgramRun r = run("wvc-workstation", "--help");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out, "Usage: " + path("wvc-workstation") +
                         " [options] [INPUT | STUDY_DIR]\n"
                         "Virtual colonoscopy workstation. INPUT is a DICOM folder, a CT volume "
                         "file (.nii, .nii.gz, .mha, .mhd, .nrrd, .vti) or a prepared study "
                         "folder.\n\nOptions:\n"
                         "  -h, --help  Displays help on commandline options.\n"
                         "  --help-all  Displays help including Qt specific options.\n"
                         "  --serve     start serving handheld viewers once the study is open\n"
                         "\nArguments:\n"
                         "  input       scan or study folder to open\n");
    const ProgramRun all = run("wvc-workstation", "--help-all");
    EXPECT_EQ(all.exitCode, 0);
    EXPECT_NE(all.out.find("  --serve                              start serving handheld "
                           "viewers once the\n                                       study is "
                           "open\n  --qmljsdebugger <value> "),
              std::string::npos)
        << all.out;
    expectRefusal("wvc-workstation", "--bogus", "wvc-workstation: Unknown option 'bogus'.");
    expectRefusal("wvc-workstation", "a b --serve", "wvc-workstation: give at most one INPUT");
    expectRefusal("wvc-workstation", "'" + scratch_ + "/none'",
                  "wvc-workstation: " + scratch_ + "/none does not exist");
}

TEST_F(ProgramCommandLines, Bench) {
    expectHelp("wvc-bench", "--help", "usage: wvc-bench SUBCOMMAND [options]\n\nsubcommands:\n");
    expectHelp("wvc-bench", "codecs --help",
               "usage: wvc-bench codecs [--frames DIR] [--json] [--repeat N] [--synthetic N]\n"
               "                        [--quality Q] [--subsampling 444|422|420] [--level L]\n");
    for (const char* sub : {"compose", "distance", "endoscopic", "paper", "prepare"})
        expectHelp("wvc-bench", std::string(sub) + " -h", "usage: wvc-bench " + std::string(sub));
    expectRefusal("wvc-bench", "compose --bogus 1 --study s",
                  "wvc-bench compose: unknown option '--bogus'");
    expectRefusal("wvc-bench", "prepare --threads",
                  "wvc-bench prepare: usage: wvc-bench prepare [--size full|medium|small] "
                  "[--threads N] [--no-vtk]");
    const ProgramRun codecs = run("wvc-bench", "codecs --repeat");
    EXPECT_EQ(codecs.exitCode, 2);
    EXPECT_EQ(codecs.err.rfind("codecs: option --repeat needs a value\nusage: wvc-bench codecs", 0),
              0u)
        << codecs.err;
}

TEST_F(ProgramCommandLines, Phantom) {
    expectHelp("wvc-phantom", "--help", "usage: wvc-phantom [-o CT.nii.gz]");
    expectRefusal("wvc-phantom", "--seed",
                  "wvc-phantom: --seed needs a value (usage: "
                  "wvc-phantom [-o CT.nii.gz] [--dicom OUT_DIR] "
                  "[--size full|medium|small] [--seed N])");
}

} // namespace
