// Every flag of every subcommand, walked from the command line's own declarations
// (DescribeFlags), so a flag added later is covered without editing this file: a value of the
// wrong type, a number out of range, a missing value and a missing required argument each exit
// 2 with a message naming the flag, before anything is loaded or rendered.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "tests/support/run_cli.h"

namespace semloc::cli {
namespace {

using test_support::RunSemloc;
using ::testing::HasSubstr;

const std::string kEveryFlagSource = SEMLOC_SOURCE_DIR;

// A value each required argument accepts at parse time. Every case below fails while parsing,
// before a file is opened; should one not, output paths lie below a regular file, where nothing
// can be created.
std::string RequiredValue(const std::string& name) {
  static const std::map<std::string, std::string> kValues = {
      {"SCENE", kEveryFlagSource + "/scenes/station.yaml"},
      {"SUITE", kEveryFlagSource + "/suites/ci.yaml"},
      {"DIR", kEveryFlagSource + "/README.md/dir"},
      {"--out", kEveryFlagSource + "/README.md/out"},
      {"--case", "some_case"},
      {"--pose", "1,2,3"},
      {"--db", kEveryFlagSource + "/README.md/semloc.db"},
  };
  const auto it = kValues.find(name);
  return it == kValues.end() ? "x" : it->second;
}

// The words of `command` and its required arguments but `skip`.
std::vector<std::string> BaseArgs(const std::vector<FlagDescription>& flags,
                                  const std::string& command, const std::string& skip = "") {
  std::vector<std::string> args;
  std::istringstream words(command);
  for (std::string w; words >> w;) args.push_back(w);
  for (const FlagDescription& f : flags) {
    if (f.command != command || !f.required || f.name == skip) continue;
    if (f.name.rfind("--", 0) == 0) args.push_back(f.name);
    args.push_back(RequiredValue(f.name));
  }
  return args;
}

// Values of the wrong type or out of range for each kind of flag.
std::vector<std::string> BadValues(FlagKind kind) {
  switch (kind) {
    case FlagKind::kInteger:
      return {"abc", "1.5", "99999999999999999999"};
    case FlagKind::kUnsigned:
      return {"abc", "-1", "99999999999999999999"};
    case FlagKind::kNumber:
      return {"abc", "nan", "1e999x"};
    case FlagKind::kNumberList:
      return {"1,abc"};
    default:
      return {};
  }
}

std::string Shown(const std::vector<std::string>& args) {
  std::string text = "semloc";
  for (const std::string& a : args) text += " " + a;
  return text;
}

TEST(EveryFlag, TheCommandLineDeclaresTheSubcommandsFlags) {
  const std::vector<FlagDescription> flags = DescribeFlags();
  std::set<std::string> commands;
  for (const FlagDescription& f : flags) commands.insert(f.command);
  for (const char* c : {"validate", "render", "dataset", "templates", "detect-eval", "run",
                        "locate", "features train", "features eval", "sr-eval", "multimodal eval",
                        "multimodal train", "stress", "stress merge", "stress search"}) {
    EXPECT_TRUE(commands.count(c)) << c;
  }
  EXPECT_GT(flags.size(), 120u);
}

TEST(EveryFlag, AValueOfTheWrongTypeOrOutOfRangeExitsTwoNamingTheFlag) {
  const std::vector<FlagDescription> flags = DescribeFlags();
  int cases = 0;
  for (const FlagDescription& f : flags) {
    if (f.name.rfind("--", 0) != 0) continue;
    for (const std::string& bad : BadValues(f.kind)) {
      std::vector<std::string> args = BaseArgs(flags, f.command, f.name);
      args.push_back(f.name + "=" + bad);
      const test_support::CliResult r = RunSemloc(args);
      EXPECT_EQ(r.status, kExitBadInput) << Shown(args) << "\n" << r.err;
      EXPECT_THAT(r.err, HasSubstr(f.name)) << Shown(args);
      ++cases;
    }
  }
  EXPECT_GT(cases, 150);
}

TEST(EveryFlag, AFlagWithoutItsValueExitsTwoNamingTheFlag) {
  const std::vector<FlagDescription> flags = DescribeFlags();
  int cases = 0;
  for (const FlagDescription& f : flags) {
    if (f.name.rfind("--", 0) != 0 || f.kind == FlagKind::kSwitch) continue;
    std::vector<std::string> args = BaseArgs(flags, f.command, f.name);
    args.push_back(f.name);
    const test_support::CliResult r = RunSemloc(args);
    EXPECT_EQ(r.status, kExitBadInput) << Shown(args) << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(f.name)) << Shown(args);
    ++cases;
  }
  EXPECT_GT(cases, 120);
}

TEST(EveryFlag, AMissingRequiredArgumentExitsTwoNamingIt) {
  const std::vector<FlagDescription> flags = DescribeFlags();
  int cases = 0;
  for (const FlagDescription& f : flags) {
    if (!f.required) continue;
    const std::vector<std::string> args = BaseArgs(flags, f.command, f.name);
    const test_support::CliResult r = RunSemloc(args);
    EXPECT_EQ(r.status, kExitBadInput) << Shown(args) << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(f.name)) << Shown(args);
    ++cases;
  }
  EXPECT_GE(cases, 10);
}

TEST(EveryFlag, ASwitchGivenAWordExitsTwoNamingIt) {
  const std::vector<FlagDescription> flags = DescribeFlags();
  for (const FlagDescription& f : flags) {
    if (f.kind != FlagKind::kSwitch) continue;
    std::vector<std::string> args = BaseArgs(flags, f.command);
    args.push_back(f.name + "=maybe");
    const test_support::CliResult r = RunSemloc(args);
    EXPECT_EQ(r.status, kExitBadInput) << Shown(args) << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(f.name)) << Shown(args);
  }
}

}  // namespace
}  // namespace semloc::cli
