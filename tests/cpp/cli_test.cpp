// The CLI as a person runs it: real process, real files, exit codes and messages; and
// the text parsers under it (point_io), on the inputs that reach them from the CLI.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <streambuf>
#include <string>

#include "cli_runner.hpp"
#include "io/json.hpp"
#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define RECURVE_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RECURVE_TEST_ASAN 1
#endif
#endif

namespace {

using recurve::test::CliRun;
using recurve::test::writeTemp;
const auto run = recurve::test::runCli;
const auto cli = recurve::test::cliPath;
const auto shell = recurve::test::runShell;

// A shell prefix that stops a command after 20 s and, outside AddressSanitizer (which
// reserves terabytes of address space), caps its memory at 1 GiB: an input read whole
// fails here instead of exhausting the machine.
std::string bounded() {
#ifdef RECURVE_TEST_ASAN
  return "timeout 20 ";
#else
  return "ulimit -v 1048576; timeout 20 ";
#endif
}

// ---- the parsers ------------------------------------------------------------------------

recurve::ParsedPoints parse(const std::string& text) {
  std::istringstream in(text);
  return recurve::parsePoints(in);
}

// The line and message of the ParseError `text` raises; line 0 when it parses.
std::pair<std::size_t, std::string> parseFailure(const std::string& text) {
  try {
    parse(text);
  } catch (const recurve::ParseError& e) {
    return {e.line(), e.what()};
  }
  return {0, ""};
}

TEST(PointIo, LastLineWithoutNewlineIsParsed) {
  const auto parsed = parse("0 0\n1 0\n0 1");
  ASSERT_EQ(parsed.points.size(), 3u);
  EXPECT_EQ(parsed.points[2].x, 0);
  EXPECT_EQ(parsed.points[2].y, 1);
  EXPECT_EQ(parsed.lines, (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(parse("0 0\r\n# c\r\n2,3\r").points.size(), 2u);
  EXPECT_EQ(parse("5 6").points.size(), 1u);
  std::istringstream edges("0 1\n1 2");
  EXPECT_EQ(recurve::parseEdges(edges), (std::vector<recurve::Edge>{{0, 1}, {1, 2}}));
}

TEST(PointIo, ControlBytesInANumberLineAreRefusedWithTheLine) {
  // strtod stops at a NUL, so "1\09" would read as 1.
  const auto [line, message] =
      parseFailure(std::string("0 0\n1\0"
                               "9 0\n1 1\n",
                               12));
  EXPECT_EQ(line, 2u);
  EXPECT_NE(message.find("control byte \\x00"), std::string::npos) << message;
  EXPECT_EQ(parseFailure("0 0\n\x1b[2J1 0\n").first, 2u);
  EXPECT_EQ(parseFailure("0 0\n1\x7f 0\n").first, 2u);
  EXPECT_EQ(parseFailure("0 0\n1\x0b0 0\n").first, 2u);  // a vertical tab is no line end
  // Comments may hold anything; tabs separate numbers.
  EXPECT_EQ(parse(std::string("# \0\x1b\n1\t2\n", 9)).points.size(), 1u);
  std::istringstream edges(
      std::string("0 1\n1\0"
                  "2 3\n",
                  10));
  EXPECT_THROW(recurve::parseEdges(edges), recurve::ParseError);
}

TEST(PointIo, OnlyDecimalNumbersAreRead) {
  // strtod alone reads hexadecimal, which docs/formats.md (and the app) do not allow.
  for (const char* bad : {"0x1p3 0", "0 0X10", "1 0x.8p1", "1e 2", ". 1", "1.2.3 0", "1e5.5 0"}) {
    const auto [line, message] = parseFailure(std::string("0 0\n") + bad + "\n");
    EXPECT_EQ(line, 2u) << bad;
    EXPECT_NE(message.find("not a number pair"), std::string::npos) << bad << ": " << message;
  }
  const auto good = parse("5. -.25\n+1e3 2E-2\n-0 7\n");
  ASSERT_EQ(good.points.size(), 3u);
  EXPECT_EQ(good.points[0].x, 5);
  EXPECT_EQ(good.points[0].y, -0.25);
  EXPECT_EQ(good.points[1].x, 1000);
  EXPECT_EQ(good.points[1].y, 0.02);
  // The spellings of infinity and NaN are read, for validation to refuse with the point.
  EXPECT_TRUE(std::isinf(parse("inf -Infinity\n").points[0].x));
  // Truth indices are decimal digits only, as the app reads them.
  for (const char* bad : {"0x1 2", "1e0 2", "1.0 2", "+1 2", "-0 2"}) {
    std::istringstream edges(std::string("0 1\n") + bad + "\n");
    EXPECT_THROW(recurve::parseEdges(edges), recurve::ParseError) << bad;
  }
  std::istringstream padded("007 8\n");
  EXPECT_EQ(recurve::parseEdges(padded), (std::vector<recurve::Edge>{{7, 8}}));
}

std::string utf16(const std::u16string& text, bool littleEndian) {
  std::string out = littleEndian ? "\xFF\xFE" : "\xFE\xFF";
  for (const char16_t unit : text) {
    const char low = static_cast<char>(unit & 0xFF), high = static_cast<char>(unit >> 8);
    out += littleEndian ? std::string{low, high} : std::string{high, low};
  }
  return out;
}

TEST(PointIo, Utf16WithItsByteOrderMarkAndEveryLineEndAreRead) {
  // As the app reads files: LF, CRLF and a lone CR each end a line.
  const auto lines = parse("0 0\r1 0\r\n# c\r\r2 3\n4 5");
  ASSERT_EQ(lines.points.size(), 4u);
  EXPECT_EQ(lines.lines, (std::vector<std::size_t>{1, 2, 5, 6}));
  EXPECT_EQ(parseFailure("0 0\r1\r").first, 2u);
  for (const bool little : {true, false}) {
    const auto parsed = parse(utf16(u"# caf\u00e9 \U0001F600\r\n0.5 1\r2,3\n", little));
    ASSERT_EQ(parsed.points.size(), 2u) << little;
    EXPECT_EQ(parsed.points[0].x, 0.5);
    EXPECT_EQ(parsed.points[1].y, 3);
    EXPECT_EQ(parsed.lines, (std::vector<std::size_t>{2, 3}));
    const auto [line, message] = parseFailure(utf16(u"0 0\n1 \u00e9\n", little));
    EXPECT_EQ(line, 2u);
    EXPECT_NE(message.find("\\xC3\\xA9"), std::string::npos) << message;   // quoted as UTF-8
    EXPECT_EQ(parseFailure(utf16(u"0 0\n", little) + "\x31").first, 2u);   // half a unit
    EXPECT_EQ(parseFailure(utf16(u"0 0\n\xD800 1\n", little)).first, 2u);  // lone surrogate
  }
  // Without its byte order mark UTF-16 is not told apart from binary: its NULs are refused.
  EXPECT_NE(parseFailure(std::string("0\0 \0"
                                     "0\0\n\0",
                                     8))
                .second.find("control byte"),
            std::string::npos);
}

TEST(PointIo, LongLineIsRefusedWithABoundedEscapedExcerpt) {
  const std::string fits = "0" + std::string(recurve::kMaxLineBytes - 2, ' ') + "1";
  EXPECT_EQ(parse("0 0\n" + fits + "\n").points.size(), 2u);
  const auto [line, message] = parseFailure("0 0\n" + fits + " \n");
  EXPECT_EQ(line, 2u);
  EXPECT_NE(message.find("longer than 4096 bytes"), std::string::npos) << message;
  const auto hostile = parseFailure("\x1b[31m" + std::string(10'000'000, 'x'));
  EXPECT_EQ(hostile.first, 1u);
  EXPECT_LT(hostile.second.size(), 150u);
  EXPECT_EQ(hostile.second.find('\x1b'), std::string::npos);
  EXPECT_NE(hostile.second.find("'\\x1B[31mxxx"), std::string::npos) << hostile.second;
}

TEST(PointIo, ExcerptEscapesAndCuts) {
  EXPECT_EQ(recurve::excerptLine("1 2"), "1 2");
  EXPECT_EQ(recurve::excerptLine(std::string("a\0\x1b\\\xff", 5)), "a\\x00\\x1B\\\\\\xFF");
  const std::string cut = recurve::excerptLine(std::string(100, 'y'));
  EXPECT_EQ(cut, std::string(60, 'y') + "...");
  const std::string escapes = recurve::excerptLine(std::string(100, '\x01'));
  EXPECT_LE(escapes.size(), 63u);
  EXPECT_EQ(escapes.substr(escapes.size() - 7), "\\x01...");
  const auto bad = parseFailure("0 0\n1 2 3\n");
  EXPECT_NE(bad.second.find("found 3 fields: '1 2 3'"), std::string::npos) << bad.second;
}

// An endless stream of comment lines, made up as it is read.
class EndlessComments : public std::streambuf {
 public:
  EndlessComments() {
    line_.assign(4000, 'c');
    line_.front() = '#';
    line_.back() = '\n';
  }

 protected:
  int_type underflow() override {
    setg(line_.data(), line_.data(), line_.data() + line_.size());
    return traits_type::to_int_type(line_.front());
  }

 private:
  std::string line_;
};

TEST(PointIo, InputSizeAndPointCountAreCapped) {
  EndlessComments endless;
  std::istream in(&endless);
  try {
    recurve::parsePoints(in);
    ADD_FAILURE() << "an endless input parsed";
  } catch (const recurve::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 256 MiB"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), (recurve::kMaxInputBytes + 4000) / 4000);  // holds byte 256 MiB + 1
  }
  std::string many;
  for (std::size_t i = 0; i <= recurve::kMaxInputPoints; ++i) many += "0 0\n";
  const auto [line, message] = parseFailure(many);
  EXPECT_EQ(line, recurve::kMaxInputPoints + 1);
  EXPECT_NE(message.find("more than 4000000 points"), std::string::npos) << message;
}

TEST(PointIo, JsonPointsAreReadWithTheirLines) {
  // As the app writes curves (one value a line), with fields before and after the points
  // that are skipped, nested values and strings with escapes among them.
  const auto parsed = parse(
      "{\n \"format\": \"recurve-curves\",\n \"params\": {\"delta\": 1.5, \"x\": [1, [2]]},\n"
      " \"name\": \"a \\\"quoted\\\" name\",\n \"points\": [\n  [\n   0.5,\n   -2e-3\n  ],\n"
      "  [1, 2]\n ],\n \"stats\": null, \"ok\": true\n}\n");
  ASSERT_EQ(parsed.points.size(), 2u);
  EXPECT_EQ(parsed.points[0].x, 0.5);
  EXPECT_EQ(parsed.points[0].y, -2e-3);
  EXPECT_EQ(parsed.points[1].y, 2);
  EXPECT_EQ(parsed.lines, (std::vector<std::size_t>{6, 10}));
  // After comments and blank lines, and UTF-16 like the text format.
  EXPECT_EQ(parse("# made by hand\n\n{\"points\": []}").points.size(), 0u);
  EXPECT_EQ(
      parse(std::string("\xFF\xFE{\0\"\0p\0o\0i\0n\0t\0s\0\"\0:\0[\0[\0001\0,\0002\0]\0]\0}\0", 38))
          .points.size(),
      1u);
}

TEST(PointIo, BadJsonPointsAreRefusedWithTheLine) {
  EXPECT_EQ(parseFailure("{\"points\": [[0, 0],\n[1, \"x\"]]}").first, 2u);
  EXPECT_EQ(parseFailure("{\"points\": [[0, 0],\n[1, \"x\"]]}").second,
            "points[1]: y is not a number: '\"x\"'");
  EXPECT_EQ(parseFailure("{\"points\": [[0, 0, 1]]}").second,
            "points[0] must be [x, y], two numbers");
  EXPECT_EQ(parseFailure("{\"points\": [[0x10, 1]]}").second,
            "points[0]: x is not a number: '0x10'");
  EXPECT_EQ(parseFailure("\n{\"a\": 1,\n\"b\": 2}").first, 2u);
  EXPECT_EQ(parseFailure("{\"a\": 1}").second,
            "a JSON point file needs \"points\": [[x, y], ...], as the app writes them");
  EXPECT_EQ(parseFailure("{\"points\": [], \"points\": []}").second, "\"points\" is given twice");
  EXPECT_EQ(parseFailure("{\"points\": []} 1 2").second, "text after the JSON object");
  EXPECT_EQ(parseFailure("{\"points\": [[1, 2]").second,
            "expected ',' or ']' in \"points\" in the JSON");
  // A document cut short is wrong on its last line, not on one past the input.
  EXPECT_EQ(parseFailure("{\"points\": [[1, 2]").first, 1u);
  EXPECT_EQ(parseFailure("{\"points\":\n[[1, 2]\n").first, 2u);
  EXPECT_EQ(parseFailure("{\"a\": [1,").first, 1u);
  EXPECT_EQ(parseFailure("{\"a\": " + std::string(100, '[')).second,
            "nested deeper than 64 levels");
  // A document on one line longer than a text line may be (as the CLI writes its own).
  std::string wide = "{\"x\": \"" + std::string(10000, 'a') + "\", \"points\": [[1, 2]]}";
  EXPECT_EQ(parse(wide).points.size(), 1u);
  // A text file whose later line looks like JSON is read as text.
  EXPECT_EQ(parseFailure("0 0\n{\"points\": []}").first, 2u);
}

// ---- the CLI ----------------------------------------------------------------------------

TEST(Cli, SquareEdgesInInputOrder) {
  const auto path = writeTemp("square.xy", "# a square\n0 0\n1,0\n\n1 1\n0 1\n");
  const CliRun r = run("reconstruct " + path);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "0 1\n0 3\n1 2\n2 3\n");
}

TEST(Cli, NonFiniteCoordinateNamesFileAndLine) {
  const auto path = writeTemp("bad.xy", "0 0\n# comment\n1 nan\n1 1\n");
  const CliRun r = run("reconstruct " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(path + ":3:"), std::string::npos) << r.out;
}

TEST(Cli, UnparsableLineNamesFileAndLine) {
  const auto path = writeTemp("junk.xy", "0 0\n1 0\nhello world\n");
  const CliRun r = run("reconstruct " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(path + ":3:"), std::string::npos) << r.out;
}

TEST(Cli, JsonAndPolylinesFormats) {
  const auto path = writeTemp("tri.xy", "0 0\n2 0\n1 2\n");
  const CliRun json = run("reconstruct --format json " + path);
  EXPECT_EQ(json.status, 0);
  EXPECT_NE(json.out.find("\"edges\":[[0,1],[0,2],[1,2]]"), std::string::npos) << json.out;
  const CliRun lines = run("reconstruct --format polylines " + path);
  EXPECT_EQ(lines.out, "closed 0 1 2\n");
}

TEST(Cli, JsonPointsAreReconstructedAndTheirErrorsNameTheLine) {
  const auto path = writeTemp("curves.json",
                              "{\n \"format\": \"recurve-curves\",\n \"points\": [\n  [0, 0],\n"
                              "  [1, 0],\n  [1, 1],\n  [0, 1]\n ],\n \"polylines\": []\n}\n");
  const CliRun r = run("reconstruct " + path);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "0 1\n0 3\n1 2\n2 3\n");
  const auto bad = writeTemp("bad.json", "{\"points\": [\n[0, 0],\n[1, 1e999]\n]}");
  const CliRun refused = run("reconstruct " + bad);
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.out.find(bad + ":3: point 1"), std::string::npos) << refused.out;
}

TEST(Cli, UnknownAlgorithmIsReported) {
  const auto path = writeTemp("two.xy", "0 0\n1 0\n");
  const CliRun r = run("reconstruct --algorithm nope " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown algorithm 'nope'"), std::string::npos);
}

TEST(Cli, BenchCountsAreCheckedAndNamed) {
  for (const std::string& args :
       {std::string("bench --sizes 1000,abc"), std::string("bench --sizes -5"),
        std::string("bench --sizes 2.5"), std::string("bench --repeats x"),
        std::string("bench --repeats 0"), std::string("bench-edits --edits 3x")}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    const std::string option =
        args.substr(args.find("--"), args.find(' ', args.find("--")) - args.find("--"));
    const std::string value = args.substr(args.rfind(' ') + 1);
    const std::string bad = option == "--sizes" ? value.substr(value.rfind(',') + 1) : value;
    EXPECT_NE(r.out.find(option), std::string::npos) << args << ": " << r.out;
    EXPECT_NE(r.out.find("'" + bad + "'"), std::string::npos) << args << ": " << r.out;
  }
}

TEST(Cli, AlgorithmsSaysWhichAreIncremental) {
  const CliRun r = run("algorithms");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("cncur\tCNCUR\t"), std::string::npos);
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind('\t', 0) == 0) continue;  // a parameter of the algorithm above
    const std::string last = line.substr(line.rfind('\t') + 1);
    // The local rules, and auto, which a session updates a window at a time.
    const bool local = line.rfind("cncur\t", 0) == 0 || line.rfind("nn-crust\t", 0) == 0 ||
                       line.rfind("auto\t", 0) == 0;
    EXPECT_EQ(last, local ? "incremental" : "global") << line;
  }
}

TEST(Cli, AlgorithmsListsEachParameterUnderItsAlgorithm) {
  const std::string out = run("algorithms").out;
  const auto cncur = out.find("cncur\tCNCUR\t");
  ASSERT_NE(cncur, std::string::npos);
  const auto delta = out.find("\n\t--delta\t", cncur);
  ASSERT_NE(delta, std::string::npos);
  EXPECT_LT(delta, out.find("\ncrust\t", cncur));
  const std::string line = out.substr(delta + 1, out.find('\n', delta + 1) - delta - 1);
  EXPECT_NE(line.find("off when absent"), std::string::npos) << line;
  // Every registered parameter is listed, with its default where it has one.
  for (const recurve::AlgorithmInfo& a : recurve::algorithms())
    for (const recurve::ParamInfo& p : a.params)
      EXPECT_NE(out.find("\t--" + p.name + "\t" + p.label + "\t"), std::string::npos)
          << a.id << " " << p.name;
  EXPECT_NE(out.find("\t--outliers\t"), std::string::npos);
  EXPECT_NE(out.find("default 1, 0 to 1"), std::string::npos);
}

// The page's algorithm list is written from this (.ci/algorithm-list.mjs): every
// descriptor with its facts and About texts, which the wasm build leaves out.
TEST(Cli, AlgorithmsAsJsonHoldEveryDescriptorWithItsAboutTexts) {
  const CliRun r = run("algorithms --format json");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const recurve::AlgorithmInfo& a : recurve::algorithms()) {
    const auto at = r.out.find("{\"id\":\"" + a.id + "\",");
    ASSERT_NE(at, std::string::npos) << a.id;
    const std::string entry = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_NE(entry.find("\"summary\":" + recurve::json::quote(a.summary)), std::string::npos)
        << entry;
    EXPECT_NE(entry.find("\"source\":" + recurve::json::quote(a.source)), std::string::npos);
    EXPECT_NE(entry.find("\"pointLimit\":{\"points\":" + std::to_string(a.pointLimit.points)),
              std::string::npos)
        << entry;
    for (const recurve::ParamInfo& p : a.params)
      EXPECT_NE(entry.find("{\"name\":" + recurve::json::quote(p.name) +
                           ",\"whenToChange\":" + recurve::json::quote(p.whenToChange) + "}"),
                std::string::npos)
          << a.id << " " << p.name;
  }
  // CNCUR's preset, exact after a round trip through the text.
  const auto preset = r.out.find("\"preset\":");
  ASSERT_NE(preset, std::string::npos);
  EXPECT_EQ(std::strtod(r.out.c_str() + preset + 9, nullptr), 1.8);
  EXPECT_EQ(run("algorithms --format yaml").status, 64);
}

TEST(Cli, LastLineWithoutNewlineIsRead) {
  const auto path = writeTemp("no-final-newline.xy", "0 0\n1 0\n0 1");
  const CliRun r = run("reconstruct - < " + path);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "0 1\n0 2\n1 2\n");
  EXPECT_EQ(run("reconstruct " + path).out, "0 1\n0 2\n1 2\n");
}

TEST(Cli, InputWithoutNewlinesIsRefusedInBoundedMemory) {
  const auto points = writeTemp("endless-truth.xy", "0 0\n1 0\n0 1\n");
  for (const std::string& args :
       {std::string("reconstruct /dev/zero"), std::string("reconstruct - < /dev/zero"),
        "eval --truth /dev/zero " + points}) {
    const CliRun r = shell(bounded() + cli() + " " + args + " 2>&1");
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    const std::string where = args.find('<') != std::string::npos ? "<stdin>" : "/dev/zero";
    EXPECT_NE(r.out.find(where + ":1: line is longer than 4096 bytes"), std::string::npos)
        << args << "\n"
        << r.out;
    EXPECT_LT(r.out.size(), 200u) << args;
  }
}

TEST(Cli, BadLineIsQuotedShortAndEscaped) {
  const auto path = writeTemp("hostile-line.xy", "0 0\n\x1b[31m" + std::string(10'000'000, 'x'));
  const CliRun r = shell(bounded() + cli() + " reconstruct " + path + " 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(path + ":2: line is longer than 4096 bytes, the limit: '\\x1B[31mxxx"),
            std::string::npos)
      << r.out.substr(0, 300);
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  EXPECT_LT(r.out.size(), 300u);
  const auto junk =
      writeTemp("hostile-junk.xy", "0 0\n\x1b]0;title\x07 " + std::string(500, 'z') + "\n");
  const CliRun j = run("reconstruct " + junk);
  EXPECT_EQ(j.status, 2);
  EXPECT_NE(j.out.find(junk + ":2: control byte \\x1B"), std::string::npos) << j.out;
  EXPECT_EQ(j.out.find('\x1b'), std::string::npos);
  EXPECT_LT(j.out.size(), 300u);
}

TEST(Cli, NulInsideANumberIsRefusedWithFileAndLine) {
  const auto path = writeTemp("nul.xy", std::string("0 0\n1\0"
                                                    "9 0\n1 1\n",
                                                    12));
  const CliRun r = run("reconstruct " + path);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(path + ":2: control byte \\x00 in '1\\x009 0'"), std::string::npos) << r.out;
}

TEST(Cli, DirectoryIsRefusedNotReadAsEmpty) {
  const std::string dir = testing::TempDir() + "recurve-a-directory";
  std::filesystem::create_directories(dir);
  const CliRun r = run("reconstruct " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, dir + ": is a directory\n");
  const CliRun in = run("reconstruct - < " + dir);  // the shell opens it, reading fails
  EXPECT_EQ(in.status, 2);
  EXPECT_EQ(in.out, "<stdin>: read error: Is a directory\n");
  const CliRun missing = run("reconstruct " + dir + "/none.xy");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("none.xy: cannot open file: No such file or directory"),
            std::string::npos)
      << missing.out;
}

TEST(Cli, WriteErrorsFailNamingTheOutput) {
  const auto path = writeTemp("full.xy", "0 0\n1 0\n0 1\n");
  for (const std::string& args : {"reconstruct " + path, "reconstruct --format json " + path,
                                  std::string("algorithms"), std::string("--help")}) {
    // Standard error to the pipe, standard output to a full device.
    const CliRun r = shell(cli() + " " + args + " 2>&1 >/dev/full");
    EXPECT_EQ(r.status, 1) << args << "\n" << r.out;
    EXPECT_EQ(r.out, "recurve: write error: standard output: No space left on device\n") << args;
  }
}

TEST(Cli, DatasetIsNotWrittenOverUnaskedAndWriteErrorsFail) {
  namespace fs = std::filesystem;
  const std::string dir = testing::TempDir() + "recurve-cli-dataset";
  fs::remove_all(dir);
  fs::create_directories(dir);  // an empty folder is fine
  const CliRun first = run("dataset " + dir);
  ASSERT_EQ(first.status, 0) << first.out;
  const CliRun again = run("dataset " + dir);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.out.find(dir + ": not empty; pass --force"), std::string::npos) << again.out;
  EXPECT_EQ(run("dataset " + dir + " --force").status, 0);
  const auto file = writeTemp("recurve-not-a-folder", "x");
  EXPECT_NE(run("dataset " + file + " --force").out.find("exists and is not a directory"),
            std::string::npos);

  const std::string target = dir + "/smooth-blob3-dense.xy";
  ASSERT_TRUE(fs::exists(target));
  fs::remove(target);
  fs::create_symlink("/dev/full", target);
  const CliRun full = run("dataset " + dir + " --force");
  EXPECT_EQ(full.status, 1) << full.out;
  EXPECT_NE(full.out.find("write error: " + target + ": No space left on device"),
            std::string::npos)
      << full.out;
  EXPECT_EQ(full.out.find("wrote"), std::string::npos) << full.out;
}

TEST(Cli, SeedOutsideItsRangeIsRefused) {
  const std::string dir = testing::TempDir() + "recurve-seed-never-written";
  // Digits past 2^64 - 1 are a value out of range (2); other text is not a seed at all (64).
  for (const char* text :
       {"99999999999999999999999", "18446744073709551616", "-1", "+1", "1.5", "", "0x10"}) {
    const std::string seed = text;
    const CliRun r = run("dataset " + dir + " --seed '" + seed + "'");
    const bool digits = !seed.empty() && std::isdigit(static_cast<unsigned char>(seed[0]));
    EXPECT_EQ(r.status, digits && seed.size() > 10 ? 2 : 64) << seed << "\n" << r.out;
    EXPECT_NE(
        r.out.find("--seed needs an integer from 0 to 18446744073709551615, got '" + seed + "'"),
        std::string::npos)
        << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(Cli, RepeatedOptionsAreRefused) {
  const auto path = writeTemp("repeat.xy", "0 0\n1 0\n0 1\n");
  const std::pair<std::string, std::string> cases[] = {
      {"reconstruct --delta 1.5 --delta 2 " + path, "reconstruct option --delta given twice"},
      {"reconstruct --algorithm cncur --algorithm crust " + path, "option --algorithm given twice"},
      {"reconstruct --format json --format edges " + path, "option --format given twice"},
      {"dataset x --seed 1 --seed 2", "dataset option --seed given twice"},
      {"dataset x --force --force", "dataset option --force given twice"},
      {"bench --repeats 1 --repeats 2", "bench option --repeats given twice"},
      {"eval --truth a.gt --truth b.gt p.xy", "eval option --truth given twice"},
      {"eval --algorithm cncur --algorithms crust p.xy", "--algorithm and --algorithms both given"},
  };
  for (const auto& [args, message] : cases) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
  }
}

TEST(Cli, OtrIsRefusedPastItsPointLimit) {
  std::string grid;
  for (int i = 0; i < 71; ++i)
    for (int j = 0; j < 71; ++j) grid += std::to_string(i) + " " + std::to_string(j) + "\n";
  const auto path = writeTemp("otr-grid.xy", grid);  // 5041 points
  const CliRun r = shell(bounded() + cli() + " reconstruct --algorithm otr " + path + " 2>&1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(path + ": 5041 points, more than the 5000 otr takes"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("use auto, sigdt or crust"), std::string::npos) << r.out;
  const auto truth = writeTemp("otr-grid.gt", "0 1\n");
  EXPECT_EQ(
      shell(bounded() + cli() + " eval --truth " + truth + " --algorithm otr " + path + " 2>&1")
          .status,
      2);
}

TEST(Cli, HelpListsFormatsAndAlgorithms) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--format"), std::string::npos);
  EXPECT_NE(r.out.find("cncur"), std::string::npos);
}

}  // namespace
