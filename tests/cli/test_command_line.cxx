/// @file test_command_line.cxx
/// @brief wvc_cli: options parsed with CLI11, mistakes worded as each program words them.

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"

#include <gtest/gtest.h>

namespace {

struct Parsed {
    std::string output, input;
    bool flag = false;
};

bool parseInto(Parsed& p, const std::vector<std::string>& args, wvc::cli::Wording w = {}) {
    CLI::App app("test");
    wvc::cli::configure(app);
    app.add_option("-o,--output", p.output);
    app.add_flag("--flag", p.flag);
    app.add_option("input", p.input);
    w.usage = "usage: test INPUT -o OUT";
    return wvc::cli::parse(app, args, w);
}

std::string errorOf(const std::vector<std::string>& args, const wvc::cli::Wording& w = {}) {
    Parsed p;
    try {
        parseInto(p, args, w);
    } catch (const wvc::InputError& e) {
        return e.what();
    }
    return "";
}

TEST(CommandLine, OptionsAndPositionalsInAnyOrder) {
    Parsed p;
    ASSERT_TRUE(parseInto(p, {"-o", "out", "in", "--flag"}));
    EXPECT_EQ(p.output, "out");
    EXPECT_EQ(p.input, "in");
    EXPECT_TRUE(p.flag);
    Parsed q;
    ASSERT_TRUE(parseInto(q, {"in", "--output=out"}));
    EXPECT_EQ(q.output, "out");
    EXPECT_EQ(q.input, "in");
}

TEST(CommandLine, HelpPrintsTheUsageAndReturnsFalse) {
    Parsed p;
    testing::internal::CaptureStdout();
    EXPECT_FALSE(parseInto(p, {"in", "--help"}));
    EXPECT_EQ(testing::internal::GetCapturedStdout(), "usage: test INPUT -o OUT\n");
}

TEST(CommandLine, MistakesAreOneSentenceInTheProgramsWords) {
    EXPECT_EQ(errorOf({"--bogus"}), "unknown option '--bogus'");
    EXPECT_EQ(errorOf({"in", "extra"}), "unexpected argument 'extra'");
    EXPECT_EQ(errorOf({"in", "-o"}), "-o needs a value");
    EXPECT_EQ(errorOf({"in", "--output"}), "--output needs a value");
    wvc::cli::Wording w;
    w.unknownOption = "no such option %s";
    w.suffix = " (see --help)";
    EXPECT_EQ(errorOf({"--what"}, w), "no such option --what (see --help)");
}

TEST(CommandLine, AMistakeIsAnInputErrorWithExitCodeTwo) {
    Parsed p;
    try {
        parseInto(p, {"--bogus"});
        FAIL() << "no error";
    } catch (const wvc::Error& e) {
        EXPECT_EQ(e.exitCode(), 2);
    }
}

} // namespace
