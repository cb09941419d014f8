/// @file test_prepare_options.cxx
/// @brief wvc-prepare's command line: every option, and each mistake in its own words.

#include "ParseError.h"
#include "PrepareOptions.h"

#include <gtest/gtest.h>

namespace {

using wvc::PrepareOptions;

std::string prepareErrorOf(const std::vector<std::string>& args) {
    return wvc::test::parseError(PrepareOptions::parse, args);
}

const std::string kUsage =
    "usage: wvc-prepare INPUT|dicom://AET@HOST:PORT/SERIES_UID -o STUDY_DIR [--force] "
    "[--step-mm S] [--series NUMBER|UID|DESC] [--aet WVC] [--timeout S] [--corrections FILE]";

TEST(PrepareOptions, EveryOptionIsParsed) {
    const PrepareOptions o = PrepareOptions::parse(
        {"--force", "scan.nii.gz", "-o", "study", "--step-mm", "0.5", "--series", "3"});
    EXPECT_EQ(o.input, "scan.nii.gz");
    EXPECT_EQ(o.studyDir, "study");
    EXPECT_TRUE(o.force);
    EXPECT_DOUBLE_EQ(o.stepMm, 0.5);
    EXPECT_EQ(o.series, "3");
    EXPECT_FALSE(o.help);
    const PrepareOptions pacs = PrepareOptions::parse(
        {"dicom://ORTHANC@pacs:4242/1.2.3", "-o", "s", "--aet", "READER1", "--timeout", "5"});
    EXPECT_EQ(pacs.input, "dicom://ORTHANC@pacs:4242/1.2.3");
    EXPECT_EQ(pacs.aeTitle, "READER1");
    EXPECT_EQ(pacs.timeoutS, 5);
    EXPECT_EQ(PrepareOptions::parse({"-", "--output", "s"}).input, "-") << "'-' is an input";
}

TEST(PrepareOptions, Defaults) {
    const PrepareOptions o = PrepareOptions::parse({"scan", "-o", "study"});
    EXPECT_FALSE(o.force);
    EXPECT_DOUBLE_EQ(o.stepMm, 1.0);
    EXPECT_EQ(o.series, "");
    EXPECT_EQ(o.aeTitle, "WVC");
    EXPECT_EQ(o.timeoutS, 30);
}

TEST(PrepareOptions, HelpPrintsTheUsage) {
    testing::internal::CaptureStdout();
    EXPECT_TRUE(PrepareOptions::parse({"--bogus", "-h"}).help);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), kUsage + "\n");
    EXPECT_EQ(PrepareOptions::usage(), kUsage);
}

TEST(PrepareOptions, MistakesInItsOwnWords) {
    EXPECT_EQ(prepareErrorOf({"scan", "-o"}), "-o needs a study folder; " + kUsage);
    EXPECT_EQ(prepareErrorOf({"scan", "--output"}), "-o needs a study folder; " + kUsage);
    EXPECT_EQ(prepareErrorOf({"scan", "-o", "s", "--step-mm"}),
              "--step-mm needs a value; " + kUsage);
    EXPECT_EQ(prepareErrorOf({"scan", "-o", "s", "--series"}),
              "--series needs a series number or UID; " + kUsage);
    EXPECT_EQ(prepareErrorOf({"scan", "-o", "s", "--series", ""}),
              "--series needs a series number or UID; " + kUsage);
    EXPECT_EQ(prepareErrorOf({"scan", "-o", "s", "--bogus"}),
              "unknown option '--bogus'; " + kUsage);
    EXPECT_EQ(prepareErrorOf({"a", "b", "-o", "x"}), "more than one input ('a', 'b'); " + kUsage);
    EXPECT_EQ(prepareErrorOf({}), "no input; " + kUsage);
    EXPECT_EQ(prepareErrorOf({"-o", "x"}), "no input; " + kUsage);
    EXPECT_EQ(prepareErrorOf({"scan"}), "no -o STUDY_DIR; " + kUsage);
    EXPECT_EQ(prepareErrorOf({"a", "-o", "x", "--timeout", "0"}),
              "--timeout wants a number of seconds from 1 to 3600, not '0'");
    EXPECT_EQ(prepareErrorOf({"a", "-o", "x", "--aet"}), "--aet needs a value; " + kUsage);
    EXPECT_EQ(prepareErrorOf({"a", "-o", "x", "--step-mm", "zero"}),
              "--step-mm wants a number of millimetres from 0.1 to 20, not 'zero'");
    EXPECT_EQ(prepareErrorOf({"a", "-o", "x", "--step-mm", "-1"}),
              "--step-mm wants a number of millimetres from 0.1 to 20, not '-1'");
}

} // namespace
