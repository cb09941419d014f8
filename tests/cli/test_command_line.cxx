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

TEST(CommandLine, AnOptionGivenTwiceKeepsItsLastValue) {
    Parsed p;
    ASSERT_TRUE(parseInto(p, {"-o", "first", "in", "--output", "second"}));
    EXPECT_EQ(p.output, "second");
}

TEST(CommandLine, AValueMayStartWithADash) {
    Parsed p;
    ASSERT_TRUE(parseInto(p, {"in", "-o", "-5,3"}));
    EXPECT_EQ(p.output, "-5,3");
}

TEST(CommandLine, MissingValuesWordedPerOption) {
    wvc::cli::Wording w;
    w.missingValueOf = {{"--output", "-o needs a folder"}};
    EXPECT_EQ(errorOf({"in", "--output"}, w), "-o needs a folder");
    EXPECT_EQ(errorOf({"in", "-o"}, w), "-o needs a folder");
    w.missingValueOf = {{"-o", "%s wants a folder"}};
    EXPECT_EQ(errorOf({"in", "--output"}, w), "--output wants a folder");
}

TEST(CommandLine, TheLastArgumentMayHaveItsOwnWording) {
    wvc::cli::Wording w;
    w.unknownLast = "option %s lacks its value";
    EXPECT_EQ(errorOf({"in", "--bogus"}, w), "option --bogus lacks its value");
    EXPECT_EQ(errorOf({"in", "extra"}, w), "option extra lacks its value");
    EXPECT_EQ(errorOf({"--bogus", "in"}, w), "unknown option '--bogus'");
    EXPECT_EQ(errorOf({"in", "--bogus", "x", "--bogus"}, w), "unknown option '--bogus'");
}

TEST(CommandLine, UnknownOptionsMayBeNamedBare) {
    wvc::cli::Wording w;
    w.unknownOption = "Unknown option '%s'.";
    w.bareUnknownOption = true;
    EXPECT_EQ(errorOf({"--bogus=3"}, w), "Unknown option 'bogus'.");
    EXPECT_EQ(errorOf({"-x"}, w), "Unknown option 'x'.");
}

TEST(CommandLine, HelpAllPrintsTheLongUsageWhereThereIsOne) {
    wvc::cli::Wording w;
    w.usage = "short\n"; // ends in a newline already: none added
    w.usageAll = "long";
    testing::internal::CaptureStdout();
    EXPECT_TRUE(wvc::cli::printHelp({"x", "--help-all"}, w));
    EXPECT_TRUE(wvc::cli::printHelp({"-h"}, w));
    EXPECT_FALSE(wvc::cli::printHelp({"x", "-help"}, w));
    EXPECT_EQ(testing::internal::GetCapturedStdout(), "long\nshort\n");
    w.usageAll.clear();
    EXPECT_EQ(errorOf({"--help-all"}, w), "unknown option '--help-all'");
}

TEST(CommandLine, QtOptionsHelpListsQApplicationsOwnOptions) {
    const std::string help = wvc::cli::qtOptionsHelp();
    EXPECT_EQ(help.rfind("  --qmljsdebugger <value>", 0), 0u) << help;
    EXPECT_NE(help.find("  --platform <platformName[:options]>  QPA plugin."), std::string::npos);
    EXPECT_NE(help.back(), '\n');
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
