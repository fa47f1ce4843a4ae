// `midas component` and `midas run --broker` on the SAM apartment (examples/sam), as a user runs them.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <utility>

#include "broker.hpp"
#include "cli.hpp"

namespace midas::mqtt {
namespace {

using testing::CliRun;
using testing::midas;

// The progress lines without the ones that hold wall-clock figures.
std::string progress(const std::string& out) {
  std::istringstream in(out);
  std::string kept;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("plan:", 0) != 0 && line.rfind("summary:", 0) != 0) kept += line + "\n";
  return kept;
}

TEST(ComponentCli, RunThroughTheBrokerPrintsWhatTheInProcessRunPrints) {
  ASSERT_TRUE(testing::have_mosquitto()) << "no " << testing::kMosquitto << " (scripts/setup installs mosquitto)";
  testing::TestBroker broker;
  testing::ChildProcess components({MIDAS_BINARY, "component", "all", "--robot", MIDAS_SOURCE_DIR "/examples/sam", "--broker", broker.url(), "--topic-prefix", "cli"},
                                   broker.dir().file("component.out"));
  CliRun local = midas("run examples/sam --goal 'bring migralgine to the person'");
  ASSERT_EQ(local.status, 0) << local.out;
  // A generous answer time-out: under the sanitizers on a busy machine a component may answer late.
  CliRun remote = midas("run examples/sam --goal 'bring migralgine to the person' --topic-prefix cli --answer-timeout 30 --broker " +
                        broker.url());
  ASSERT_EQ(remote.status, 0) << remote.out;
  EXPECT_EQ(progress(remote.out), progress(local.out));
  EXPECT_NE(remote.out.find("goal reached: (position migralgine pt5)"), std::string::npos);
}

TEST(ComponentCli, ErrorsNameTheOption) {
  const std::string run = "run examples/sam --goal 'bring migralgine to the person' --broker mqtt://127.0.0.1:1";
  // Each command line, and what its error says. The run options reach midas-net with the rest of
  // the command line, which checks them there (--door-wait).
  const std::pair<std::string, std::string> refused[] = {
      {"component base --robot examples/sam --broker http://127.0.0.1:1", "--broker"},
      {"component wheel --robot examples/sam --broker mqtt://127.0.0.1:1", "unknown component 'wheel'"},
      {run + " --fault arm-fails", "--fault"},
      {run + " --door-wait -1", "--door-wait: error: must be 0 or more seconds"},
  };
  for (const auto& [args, error] : refused) {
    CliRun r = midas(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.out.find(error), std::string::npos) << args << ": " << r.out;
  }
}

TEST(ComponentCli, NoBrokerIsAFailureThatSaysSo) {
  int port = testing::free_port();
  CliRun r = midas("run examples/sam --goal 'bring migralgine to the person' --broker mqtt://127.0.0.1:" + std::to_string(port));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("no connection to the MQTT broker at mqtt://127.0.0.1:" + std::to_string(port)), std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace midas::mqtt
