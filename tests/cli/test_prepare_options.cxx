/// @file test_prepare_options.cxx
/// @brief wvc-prepare's command line: every option, and each mistake in its own words.

#include "ParseError.h"
#include "PrepareOptions.h"

#include <gtest/gtest.h>

namespace {

using wvc::PrepareOptions;

std::string errorOf(const std::vector<std::string>& args) {
    return wvc::test::parseError(PrepareOptions::parse, args);
}

const std::string kUsage =
    "usage: wvc-prepare INPUT -o STUDY_DIR [--force] [--step-mm S] [--series NUMBER|UID|DESC]";

TEST(PrepareOptions, EveryOptionIsParsed) {
    const PrepareOptions o = PrepareOptions::parse(
        {"--force", "scan.nii.gz", "-o", "study", "--step-mm", "0.5", "--series", "3"});
    EXPECT_EQ(o.input, "scan.nii.gz");
    EXPECT_EQ(o.studyDir, "study");
    EXPECT_TRUE(o.force);
    EXPECT_DOUBLE_EQ(o.stepMm, 0.5);
    EXPECT_EQ(o.series, "3");
    EXPECT_FALSE(o.help);
    EXPECT_EQ(PrepareOptions::parse({"-", "--output", "s"}).input, "-") << "'-' is an input";
}

TEST(PrepareOptions, Defaults) {
    const PrepareOptions o = PrepareOptions::parse({"scan", "-o", "study"});
    EXPECT_FALSE(o.force);
    EXPECT_DOUBLE_EQ(o.stepMm, 1.0);
    EXPECT_EQ(o.series, "");
}

TEST(PrepareOptions, HelpPrintsTheUsage) {
    testing::internal::CaptureStdout();
    EXPECT_TRUE(PrepareOptions::parse({"--bogus", "-h"}).help);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), kUsage + "\n");
    EXPECT_EQ(PrepareOptions::usage(), kUsage);
}

TEST(PrepareOptions, MistakesInItsOwnWords) {
    EXPECT_EQ(errorOf({"scan", "-o"}), "-o needs a study folder; " + kUsage);
    EXPECT_EQ(errorOf({"scan", "--output"}), "-o needs a study folder; " + kUsage);
    EXPECT_EQ(errorOf({"scan", "-o", "s", "--step-mm"}), "--step-mm needs a value; " + kUsage);
    EXPECT_EQ(errorOf({"scan", "-o", "s", "--series"}),
              "--series needs a series number or UID; " + kUsage);
    EXPECT_EQ(errorOf({"scan", "-o", "s", "--series", ""}),
              "--series needs a series number or UID; " + kUsage);
    EXPECT_EQ(errorOf({"scan", "-o", "s", "--bogus"}), "unknown option '--bogus'; " + kUsage);
    EXPECT_EQ(errorOf({"a", "b", "-o", "x"}), "more than one input ('a', 'b'); " + kUsage);
    EXPECT_EQ(errorOf({}), "no input; " + kUsage);
    EXPECT_EQ(errorOf({"-o", "x"}), "no input; " + kUsage);
    EXPECT_EQ(errorOf({"scan"}), "no -o STUDY_DIR; " + kUsage);
    EXPECT_EQ(errorOf({"a", "-o", "x", "--step-mm", "zero"}),
              "--step-mm wants a number of millimetres from 0.1 to 20, not 'zero'");
    EXPECT_EQ(errorOf({"a", "-o", "x", "--step-mm", "-1"}),
              "--step-mm wants a number of millimetres from 0.1 to 20, not '-1'");
}

} // namespace
