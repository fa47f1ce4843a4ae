// The trace, byte for byte: SAM's missions (a plain one, a far reach, a closed door and a missed
// grasp, each with its replan) and a scenario that writes every kind of line must give the very
// files the executor wrote before the trace became an observer written with nlohmann-json (renewed
// when SAM's handlers said "I have put the ?o down here" and "I have stopped: this plan did not
// work" in place of a button that does not exist and a failure told while it replans). The
// files are megabytes, so each is compared by its size and FNV-1a digest; a mismatch keeps the new
// file beside the temporary directory for a diff against an older build's.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "../support/cli_test.hpp"

namespace {

using midas::testing::CliResult;

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

struct Expected {
  const char* file;
  std::size_t size;
  std::uint64_t digest;
};

class TraceGolden : public midas::testing::CliTest {
 protected:
  void expect_traces(const std::vector<Expected>& expected) {
    for (const Expected& e : expected) {
      std::string path = (dir_ / e.file).string();
      ASSERT_TRUE(std::filesystem::exists(path)) << e.file << " was not written";
      std::string text = midas::read_file(path);
      std::uint64_t digest = fnv1a(text);
      if (text.size() == e.size && digest == e.digest) continue;
      std::string kept = (std::filesystem::temp_directory_path() / ("midas-golden-" + std::string(e.file))).string();
      std::filesystem::copy_file(path, kept, std::filesystem::copy_options::overwrite_existing);
      char hex[17];
      std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(digest));
      ADD_FAILURE() << e.file << ": " << text.size() << " bytes, digest " << hex << " (expected " << e.size
                    << " bytes); kept as " << kept;
    }
  }
};

TEST_F(TraceGolden, SamBringsTheTablets) {
  CliResult r = midas("run examples/sam --goal 'bring migralgine to the person' --trace " + file("run.jsonl"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  expect_traces({{"run.jsonl", 3397086, 0xceba706a651d3a96ULL}});
}

TEST_F(TraceGolden, SamPutsTheBookOnTheTable) {
  CliResult r = midas("run examples/sam --goal 'put the book on the table' --trace " + file("run.jsonl"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  expect_traces({{"run.jsonl", 5446665, 0x56a7aa63fc8c9becULL}});
}

TEST_F(TraceGolden, SamFindsTheKitchenDoorClosedAndReplans) {
  CliResult r = midas("run examples/sam --goal 'bring migralgine to the person' --fault door-closed=kitchen-door"
                      " --trace " + file("run.jsonl"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  expect_traces({{"run.jsonl", 1364505, 0x9e6bc901de111f44ULL}, {"run.replan-1.jsonl", 2577711, 0xe8f65280f7faa935ULL}});
}

TEST_F(TraceGolden, SamMissesAGraspAndReplans) {
  CliResult r = midas("run examples/sam --goal 'bring migralgine to the person' --fault arm-fails --trace " +
                      file("run.jsonl"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  expect_traces({{"run.jsonl", 2456, 0xa0fc95a8fcd70d7eULL}, {"run.replan-1.jsonl", 3397086, 0xceba706a651d3a96ULL}});
}

TEST_F(TraceGolden, EveryKindOfLine) {
  CliResult r = midas("exec tests/data/exec/golden/every_kind.xml --event Go@100 --event Unheard@120 --event Stop@150"
                      " --trace " + file("run.jsonl"));
  ASSERT_EQ(r.status, 1) << r.out << r.err;  // the counter fails (division by zero), by design
  expect_traces({{"run.jsonl", 4809, 0x5949b9d18b1bf265ULL}});
}

}  // namespace
