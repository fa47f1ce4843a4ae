// scripts/secure-broker (issue 16.6 and 16.3's access control): the steps of docs/mqtt.md's
// Security section, run by the script, give a Mosquitto with TLS, a login per component and an
// ACL; a mission runs through it with each component on its own login, and the broker itself
// refuses what a login may not do: a component publishing on another component's topics, a
// component reading another's commands, a door sensor or an anonymous client reading the run id.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>

#include <sys/stat.h>

#include "../support/sam_robot.hpp"
#include "broker.hpp"
#include "cli.hpp"
#include "mqtt/client.hpp"
#include "mqtt/protocol.hpp"
#include "wait.hpp"

namespace midas::mqtt {
namespace {

using testing::CliRun;
using testing::midas;

const std::string kSam = std::string(MIDAS_SOURCE_DIR) + "/examples/sam";
const std::string kPrefix = "secure";

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

// The script run once into a temporary directory, and the broker started on what it wrote.
class SecureBroker : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir;
    // Mosquitto started as root reads its files as the user mosquitto, through this directory.
    std::filesystem::permissions(dir_->file(""), std::filesystem::perms(0755));
    port_ = testing::free_port();
    std::string cmd = std::string(MIDAS_SOURCE_DIR) + "/scripts/secure-broker " + dir_->file("pki") + " --port " +
                      std::to_string(port_) + " --prefix " + kPrefix + " --robot " + kSam + " >" +
                      dir_->file("script.out") + " 2>&1";
    script_status_ = std::system(cmd.c_str());
    if (script_status_ != 0) return;
    broker_ = new testing::ChildProcess({testing::kMosquitto, "-c", dir_->file("pki/mosquitto.conf")}, dir_->file("broker.log"));
    for (int i = 0; i < 1000 && !testing::port_open(port_); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  static void TearDownTestSuite() {
    delete broker_;
    delete dir_;
  }
  void SetUp() override {
    ASSERT_TRUE(testing::have_mosquitto()) << "no " << testing::kMosquitto << " (scripts/setup installs mosquitto)";
    ASSERT_EQ(script_status_, 0) << slurp(dir_->file("script.out"));
    ASSERT_TRUE(testing::port_open(port_)) << slurp(dir_->file("broker.log"));
  }
  static std::string file(const std::string& name) { return dir_->file("pki/" + name); }
  static std::string password(const std::string& user) { return slurp(file("passwords/" + user)); }
  static std::string url() { return "mqtts://localhost:" + std::to_string(port_); }
  static BrokerOptions login(const std::string& user) {
    BrokerSettings s;
    s.username = user;
    s.password = user.empty() ? "" : password(user);
    s.cafile = file("ca.pem");
    return broker_options(url(), s);
  }
  // A client logged in as `user` (empty: anonymous) that keeps what it receives on `topics`.
  struct Listener {
    Listener(const BrokerOptions& b, const std::vector<std::string>& topics) : client(b, unique_client_id("listener")) {
      for (const std::string& t : topics) client.subscribe(t);
      client.on_message([this](const std::string& t, const std::string& p) {
        std::lock_guard lock(mutex);
        got.push_back(t + " " + p);
      });
      client.start();
    }
    // The network thread writes `got`; it must end before `got` does.
    ~Listener() { client.stop(); }
    std::vector<std::string> received() {
      std::lock_guard lock(mutex);
      return got;
    }
    bool saw(const std::string& payload) {
      for (const std::string& g : received())
        if (g.find(payload) != std::string::npos) return true;
      return false;
    }
    Client client;
    std::mutex mutex;
    std::vector<std::string> got;
  };
  struct Publisher {
    explicit Publisher(const BrokerOptions& b) : client(b, unique_client_id("publisher")) { client.start(); }
    Client client;
  };

  static testing::TempDir* dir_;
  static testing::ChildProcess* broker_;
  static int port_;
  static int script_status_;
};
testing::TempDir* SecureBroker::dir_ = nullptr;
testing::ChildProcess* SecureBroker::broker_ = nullptr;
int SecureBroker::port_ = 0;
int SecureBroker::script_status_ = -1;

TEST_F(SecureBroker, TheScriptWritesALoginPerComponentAndAnAclGivingEachItsOwnTopics) {
  std::string acl = slurp(file("acl"));
  for (const robot::ComponentSpec& c : midas::testing::sam_robot().components) {
    bool commanded = !c.commands.empty();
    EXPECT_EQ(std::filesystem::exists(file("passwords/" + c.name)), commanded) << c.name;
    EXPECT_EQ(acl.find("user " + c.name + "\n") != std::string::npos, commanded) << c.name;
    if (commanded) EXPECT_NE(acl.find("topic read secure/" + c.name + "/command\n"), std::string::npos) << acl;
  }
  EXPECT_NE(acl.find("user executor\ntopic write secure/+/command\n"), std::string::npos) << acl;
  EXPECT_EQ(acl.find("{{"), std::string::npos) << acl;
  // The keys and passwords are not for everyone.
  for (const char* f : {"ca.key", "passwords/executor", "passwd", "broker.key"}) {
    auto perms = std::filesystem::status(file(f)).permissions();
    EXPECT_EQ(perms & std::filesystem::perms::others_read, std::filesystem::perms::none) << f;
  }
  std::string conf = slurp(file("mosquitto.conf"));
  EXPECT_NE(conf.find("allow_anonymous false"), std::string::npos);
  EXPECT_NE(conf.find("acl_file " + file("acl")), std::string::npos);
  // A second run into the same directory would replace the CA the clients trust: refused.
  std::string again = std::string(MIDAS_SOURCE_DIR) + "/scripts/secure-broker " + file("") + " >/dev/null 2>&1";
  EXPECT_NE(std::system(again.c_str()), 0);
}

TEST_F(SecureBroker, AMissionRunsWithEachComponentOnItsOwnLogin) {
  std::vector<testing::ChildProcess> components;
  for (const robot::ComponentSpec& c : midas::testing::sam_robot().components) {
    if (c.commands.empty()) continue;
    components.emplace_back(std::vector<std::string>{MIDAS_BINARY, "component", c.name, "--broker", url(), "--cafile",
                                                     file("ca.pem"), "--username", c.name, "--password",
                                                     password(c.name), "--topic-prefix", kPrefix, "--robot", kSam,
                                                     "--quiet"},
                            dir_->file("components.out"));
  }
  CliRun r = midas("run " + kSam + " --goal 'bring migralgine to the person' -q --broker " + url() + " --cafile " +
                       file("ca.pem") + " --username executor --topic-prefix " + kPrefix,
                   "MIDAS_BROKER_PASSWORD=" + password("executor"));
  EXPECT_EQ(r.status, 0) << r.out << slurp(dir_->file("components.out"));
  EXPECT_NE(r.out.find("goal reached: (position migralgine pt5)"), std::string::npos) << r.out;
}

TEST_F(SecureBroker, AComponentLoginCannotPublishOnAnotherComponentsTopics) {
  Listener executor(login("executor"), {"secure/base/reply", "secure/base/tick"});
  Listener base(login("base"), {"secure/base/command", "secure/clock"});
  Publisher display(login("display")), base_pub(login("base")), executor_pub(login("executor"));
  ASSERT_TRUE(testing::eventually([&] {
    return executor.client.connected() && base.client.connected() && display.client.connected() &&
           base_pub.client.connected() && executor_pub.client.connected();
  }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the subscriptions are in
  display.client.publish("secure/base/reply", R"({"run":1,"id":1,"ok":false,"error":"forged by the display"})");
  display.client.publish("secure/base/tick", R"({"run":1,"tick":1,"events":[],"world":{},"forged":"display"})");
  display.client.publish("secure/base/command", R"({"run":1,"id":1,"verb":"stop","forged":"display"})");
  display.client.publish("secure/clock", R"({"run":1,"tick":1,"t_ns":0,"world":{},"forged":"display"})");
  // The controls: the same messages from the logins that may send them arrive.
  base_pub.client.publish("secure/base/reply", R"({"run":1,"id":1,"ok":true,"from":"base"})");
  executor_pub.client.publish("secure/base/command", R"({"run":1,"id":1,"verb":"stop","from":"executor"})");
  executor_pub.client.publish("secure/clock", R"({"run":1,"tick":1,"t_ns":0,"world":{},"from":"executor"})");
  ASSERT_TRUE(testing::eventually([&] { return executor.saw("\"from\":\"base\""); }));
  ASSERT_TRUE(testing::eventually([&] { return base.saw("\"verb\":\"stop\",\"from\":\"executor\""); }));
  ASSERT_TRUE(testing::eventually([&] { return base.saw("\"t_ns\":0,\"world\":{},\"from\":\"executor\""); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (const std::string& g : executor.received()) EXPECT_EQ(g.find("forged"), std::string::npos) << g;
  for (const std::string& g : base.received()) EXPECT_EQ(g.find("forged"), std::string::npos) << g;
}

TEST_F(SecureBroker, OnlyTheRobotsLoginsReadTheRunId) {
  Publisher executor(login("executor"));
  ASSERT_TRUE(testing::eventually([&] { return executor.client.connected(); }));
  executor.client.publish("secure/executor", R"({"run":424242,"active":false})", true);
  executor.client.publish("secure/camera/command", R"({"run":424242,"id":0,"verb":"claim"})");
  Listener camera(login("camera"), {"secure/executor", "secure/clock"});
  Listener arm(login("arm"), {"secure/camera/command", "secure/executor"});
  Listener sensor(login("home-devices"), {"secure/executor", "secure/clock", "secure/+/command", "secure/#"});
  ASSERT_TRUE(testing::eventually([&] { return camera.client.connected() && arm.client.connected() && sensor.client.connected(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  executor.client.publish("secure/clock", R"({"run":424242,"tick":7,"t_ns":70000000,"world":{}})");
  executor.client.publish("secure/camera/command", R"({"run":424242,"id":1,"verb":"recognize","args":{}})");
  // A component reads the clock and the run's state (the control) ...
  ASSERT_TRUE(testing::eventually([&] { return camera.saw("\"tick\":7"); }));
  ASSERT_TRUE(testing::eventually([&] { return camera.saw("\"active\":false"); }));
  ASSERT_TRUE(testing::eventually([&] { return arm.saw("\"active\":false"); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // ... but not another component's commands, and a door sensor reads nothing with the run id.
  for (const std::string& g : arm.received()) EXPECT_EQ(g.find("recognize"), std::string::npos) << g;
  EXPECT_TRUE(sensor.received().empty()) << sensor.received().front();
  // Without a login there is no connection at all.
  Client anonymous(login(""), unique_client_id("anonymous"));
  anonymous.start();
  ASSERT_TRUE(testing::eventually([&] { return !anonymous.fatal_error().empty(); }));
  EXPECT_NE(anonymous.fatal_error().find("without a username/password"), std::string::npos) << anonymous.fatal_error();
  // A wrong password for a component's login neither.
  BrokerOptions wrong = login("base");
  wrong.password = "not-the-password";
  Client guess(wrong, unique_client_id("guess"));
  guess.start();
  ASSERT_TRUE(testing::eventually([&] { return !guess.fatal_error().empty(); }));
  EXPECT_NE(guess.fatal_error().find("refused the username/password"), std::string::npos) << guess.fatal_error();
}

TEST(ComponentHost, ANameThatDoesNotResolveFailsAtOnceSayingSo) {
  auto t0 = std::chrono::steady_clock::now();
  CliRun r = midas("component base --robot " + kSam + " --broker mqtt://no-such-broker.invalid:1883");
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("host name 'no-such-broker.invalid'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("does not resolve"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("serving on"), std::string::npos) << r.out;
  EXPECT_LT(s, 30) << r.out;
  CliRun run = midas("run " + kSam + " --goal 'bring migralgine to the person' --broker mqtt://no-such-broker.invalid");
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_NE(run.out.find("does not resolve"), std::string::npos) << run.out;
}

TEST(TlsFileLimits, ATlsFileMustBeARegularFileOfAtMostAMebibyte) {
  auto refusal = [](const std::string& cafile) {
    BrokerSettings s;
    s.cafile = cafile;
    return testing::text_of([&] { broker_options("mqtts://127.0.0.1", s); });
  };
  EXPECT_NE(refusal("/dev/zero").find("is not a regular file"), std::string::npos) << refusal("/dev/zero");
  testing::TempDir dir;
  EXPECT_NE(refusal(dir.file("")).find("is a directory"), std::string::npos) << refusal(dir.file(""));
  std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(refusal(fifo).find("is not a regular file"), std::string::npos) << refusal(fifo);  // and no hang
  std::string big = dir.file("big.pem");
  {
    std::ofstream out(big);
    out << "-----BEGIN CERTIFICATE-----\n" << std::string(kMaxTlsFileBytes, 'A') << "\n-----END CERTIFICATE-----\n";
  }
  EXPECT_NE(refusal(big).find("more than the 1048576"), std::string::npos) << refusal(big);
  BrokerSettings key;
  key.certfile = big;
  key.keyfile = "/dev/zero";
  EXPECT_NE(testing::text_of([&] { broker_options("mqtts://127.0.0.1", key); }).find("--certfile"), std::string::npos);
}

}  // namespace
}  // namespace midas::mqtt
