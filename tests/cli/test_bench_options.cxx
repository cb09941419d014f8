/// @file test_bench_options.cxx
/// @brief The wvc-bench subcommands' command lines: every option, and each mistake in the
/// subcommand's own words.

#include "BenchOptions.h"
#include "ParseError.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using namespace wvc::bench;

template <class Parse> std::string errorOf(Parse parse, const std::vector<std::string>& args) {
    return wvc::test::parseError(parse, args);
}

/// Whether `parse` prints `usage` for --help and says so.
template <class Parse> void expectHelp(Parse parse, const std::string& usage) {
    testing::internal::CaptureStdout();
    EXPECT_TRUE(parse({"--help"}).help);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), usage + "\n");
}

TEST(BenchOptions, Codecs) {
    const CodecBenchOptions o =
        parseCodecBenchOptions({"--frames", "dir", "--json", "--repeat", "0", "--synthetic", "6",
                                "--quality", "80", "--subsampling", "444", "--level", "9"});
    EXPECT_EQ(o.framesDir, "dir");
    EXPECT_TRUE(o.json);
    EXPECT_EQ(o.repeat, 1) << "at least 1";
    EXPECT_EQ(o.syntheticCount, 6);
    EXPECT_EQ(o.params.jpegQuality, 80);
    EXPECT_EQ(o.params.subsampling, *wvc::parseSubsampling("444"));
    EXPECT_EQ(o.params.zlibLevel, 9);
    const CodecBenchOptions d = parseCodecBenchOptions({});
    EXPECT_EQ(d.repeat, 3);
    EXPECT_EQ(d.syntheticCount, 4);
    EXPECT_FALSE(d.json);
    expectHelp(parseCodecBenchOptions, codecBenchUsage());
    EXPECT_EQ(errorOf(parseCodecBenchOptions, {"--repeat"}), "option --repeat needs a value");
    EXPECT_EQ(errorOf(parseCodecBenchOptions, {"--bogus"}), "unknown option --bogus");
    EXPECT_EQ(errorOf(parseCodecBenchOptions, {"--subsampling", "411"}), "unknown subsampling");
    EXPECT_THROW(parseCodecBenchOptions({"--repeat", "x"}), std::invalid_argument);
}

TEST(BenchOptions, Compose) {
    const ComposeBenchOptions o = parseComposeBenchOptions({"--study", "s", "--frames", "7"});
    EXPECT_EQ(o.studyDir, "s");
    EXPECT_EQ(o.frames, 7);
    EXPECT_EQ(parseComposeBenchOptions({"--study", "s"}).frames, 20);
    const std::string usage = "usage: wvc-bench compose --study DIR [--frames N]";
    expectHelp(parseComposeBenchOptions, usage);
    EXPECT_EQ(errorOf(parseComposeBenchOptions, {"--study"}), "option --study needs a value");
    EXPECT_EQ(errorOf(parseComposeBenchOptions, {"--study", "s", "--bogus"}),
              "option --bogus needs a value");
    EXPECT_EQ(errorOf(parseComposeBenchOptions, {"--bogus", "1", "--study", "s"}),
              "unknown option '--bogus'");
    EXPECT_EQ(errorOf(parseComposeBenchOptions, {"--study", "s", "--frames", "0"}),
              "--frames wants a count from 1 to 10000, not '0'");
    EXPECT_EQ(errorOf(parseComposeBenchOptions, {}), usage);
}

TEST(BenchOptions, Distance) {
    const DistanceBenchOptions o =
        parseDistanceBenchOptions({"--size", "medium", "--threads", "3"});
    EXPECT_FALSE(o.full);
    EXPECT_EQ(o.threads, 3);
    const DistanceBenchOptions d = parseDistanceBenchOptions({"--threads", "-2"});
    EXPECT_TRUE(d.full);
    EXPECT_EQ(d.threads, 0);
    const std::string usage = "usage: wvc-bench distance [--size full|medium] [--threads N]";
    expectHelp(parseDistanceBenchOptions, usage);
    EXPECT_EQ(errorOf(parseDistanceBenchOptions, {"--size"}), usage);
    EXPECT_EQ(errorOf(parseDistanceBenchOptions, {"--bogus"}), usage);
    EXPECT_EQ(errorOf(parseDistanceBenchOptions, {"stray"}), usage);
}

TEST(BenchOptions, Endoscopic) {
    const EndoscopicBenchOptions o = parseEndoscopicBenchOptions(
        {"--study", "s", "--frames", "9", "--cpu-frames", "2", "--save", "png", "--wvc-only"});
    EXPECT_EQ(o.studyDir, "s");
    EXPECT_EQ(o.frames, 9);
    EXPECT_EQ(o.cpuFrames, 2);
    EXPECT_EQ(o.saveDir, "png");
    EXPECT_TRUE(o.wvcOnly);
    const EndoscopicBenchOptions d = parseEndoscopicBenchOptions({"--study", "s"});
    EXPECT_EQ(d.frames, 20);
    EXPECT_EQ(d.cpuFrames, 5);
    EXPECT_FALSE(d.wvcOnly);
    const std::string usage = "usage: wvc-bench endoscopic --study DIR [--frames N] "
                              "[--cpu-frames M] [--save DIR] [--wvc-only]";
    expectHelp(parseEndoscopicBenchOptions, usage);
    EXPECT_EQ(errorOf(parseEndoscopicBenchOptions, {"--save"}), "option --save needs a value");
    EXPECT_EQ(errorOf(parseEndoscopicBenchOptions, {"--bogus"}),
              "unknown option '--bogus'; " + usage);
    EXPECT_EQ(errorOf(parseEndoscopicBenchOptions, {"--study", "s", "--cpu-frames", "x"}),
              "--cpu-frames wants a count from 1 to 10000, not 'x'");
    EXPECT_EQ(errorOf(parseEndoscopicBenchOptions, {}), usage);
}

TEST(BenchOptions, Paper) {
    const PaperOptions o =
        parsePaperOptions({"--study", "s", "-o", "out", "--profile", "80211b", "--frames", "12"});
    EXPECT_EQ(o.studyDir, "s");
    EXPECT_EQ(o.outDir, "out");
    EXPECT_EQ(o.profileName, "80211b");
    EXPECT_EQ(o.frames, 12);
    EXPECT_FALSE(o.quick);
    EXPECT_EQ(o.samples, 8);
    const PaperOptions q = parsePaperOptions({"--study", "s", "--out", "out", "--quick"});
    EXPECT_TRUE(q.quick);
    EXPECT_EQ(q.profileName, "paper");
    EXPECT_EQ(q.frames, 10);
    EXPECT_EQ(q.samples, 1);
    EXPECT_EQ(q.liveFrames, 2);
    EXPECT_EQ(parsePaperOptions({"--study", "s", "-o", "o", "--quick", "--frames", "4"}).frames, 4);
    const std::string usage = "usage: wvc-bench paper --study STUDY_DIR -o OUT_DIR "
                              "[--profile paper|80211b|80211n|pda] [--quick] [--frames N]";
    expectHelp(parsePaperOptions, usage);
    EXPECT_EQ(errorOf(parsePaperOptions, {"--study"}), "--study needs a value\n" + usage);
    EXPECT_EQ(errorOf(parsePaperOptions, {"-o"}), "-o needs a value\n" + usage);
    EXPECT_EQ(errorOf(parsePaperOptions, {"--bogus"}), "unknown option '--bogus'\n" + usage);
    EXPECT_EQ(errorOf(parsePaperOptions, {"--study", "s"}),
              "--study and -o are required\n" + usage);
    EXPECT_EQ(errorOf(parsePaperOptions, {"--study", "s", "-o", "o", "--frames", "0"}),
              "--frames needs a positive integer, got '0'");
    EXPECT_EQ(errorOf(parsePaperOptions, {"--study", "s", "-o", "o", "--profile", "5g"}),
              "unknown --profile '5g' (paper, 80211b, 80211n, pda)");
    EXPECT_EQ(parsePaperOptions({"--study", "s", "-o", "o", "--profile", "pda"}).profileName,
              "pda");
}

TEST(BenchOptions, Load) {
    const LoadBenchOptions o =
        parseLoadBenchOptions({"--study", "s", "--clients", "16", "--seconds", "60", "--profile",
                               "80211b", "--pipelined", "-o", "r.json"});
    EXPECT_EQ(o.studyDir, "s");
    EXPECT_EQ(o.clients, 16);
    EXPECT_DOUBLE_EQ(o.seconds, 60.0);
    EXPECT_EQ(o.profile, "80211b");
    EXPECT_TRUE(o.pipelined);
    EXPECT_EQ(o.output, "r.json");
    const LoadBenchOptions d =
        parseLoadBenchOptions({"--study", "s", "--clients", "1", "--seconds", "2.5"});
    EXPECT_EQ(d.profile, "");
    EXPECT_FALSE(d.pipelined);
    EXPECT_DOUBLE_EQ(d.seconds, 2.5);
    expectHelp(parseLoadBenchOptions, loadBenchUsage());
    EXPECT_EQ(errorOf(parseLoadBenchOptions, {"--study", "s"}),
              "--study, --clients and --seconds are required (see --help)");
    EXPECT_EQ(errorOf(parseLoadBenchOptions, {"--study", "s", "--clients", "0", "--seconds", "1"}),
              "--clients needs a positive integer, got '0'");
    EXPECT_EQ(
        errorOf(parseLoadBenchOptions, {"--study", "s", "--clients", "201", "--seconds", "1"}),
        "--clients is at most 200 (127.0.0.10 to 127.0.0.209), not 201");
    EXPECT_EQ(errorOf(parseLoadBenchOptions, {"--study", "s", "--clients", "2", "--seconds", "x"}),
              "--seconds needs a positive number, got 'x'");
    EXPECT_EQ(errorOf(parseLoadBenchOptions,
                      {"--study", "s", "--clients", "2", "--seconds", "1", "--profile", "5g"}),
              "unknown --profile '5g' (paper, 80211b, 80211n, pda)");
    EXPECT_EQ(errorOf(parseLoadBenchOptions, {"--bogus"}), "unknown option '--bogus' (see --help)");
}

TEST(BenchOptions, Prepare) {
    const PrepareBenchOptions o =
        parsePrepareBenchOptions({"--size", "small", "--threads", "2", "--no-vtk"});
    EXPECT_EQ(o.size, wvc::PhantomSize::Small);
    EXPECT_EQ(o.threads, 2);
    EXPECT_FALSE(o.compareVtk);
    const PrepareBenchOptions d = parsePrepareBenchOptions({});
    EXPECT_EQ(d.size, wvc::PhantomSize::Full);
    EXPECT_EQ(d.threads, 0);
    EXPECT_TRUE(d.compareVtk);
    const std::string usage =
        "usage: wvc-bench prepare [--size full|medium|small] [--threads N] [--no-vtk]";
    expectHelp(parsePrepareBenchOptions, usage);
    EXPECT_EQ(errorOf(parsePrepareBenchOptions, {"--threads"}), usage);
    EXPECT_EQ(errorOf(parsePrepareBenchOptions, {"--bogus"}), usage);
    EXPECT_NE(errorOf(parsePrepareBenchOptions, {"--size", "huge"}), "");
}

TEST(BenchOptions, Pacs) {
    const PacsBenchOptions o = parsePacsBenchOptions({"--size", "small", "--runs", "5", "--nagle"});
    EXPECT_EQ(o.size, wvc::PhantomSize::Small);
    EXPECT_EQ(o.runs, 5);
    EXPECT_TRUE(o.nagle);
    const PacsBenchOptions d = parsePacsBenchOptions({});
    EXPECT_EQ(d.size, wvc::PhantomSize::Full);
    EXPECT_EQ(d.runs, 3);
    EXPECT_FALSE(d.nagle);
    const std::string usage =
        "usage: wvc-bench pacs [--size full|medium|small] [--runs N] [--nagle]";
    expectHelp(parsePacsBenchOptions, usage);
    EXPECT_EQ(errorOf(parsePacsBenchOptions, {"--runs"}), usage);
    EXPECT_EQ(errorOf(parsePacsBenchOptions, {"--runs", "0"}), usage);
    EXPECT_EQ(errorOf(parsePacsBenchOptions, {"--bogus"}), usage);
}

} // namespace
