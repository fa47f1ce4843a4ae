// A broker that wants TLS and a password (issue 8): a real Mosquitto on loopback with a TLS
// listener, certificates made at test time (pki.hpp), a password file and no anonymous clients.
// The seed scenario runs through it with the right login; a wrong password, a CA that did not
// sign the broker's certificate and a missing client certificate fail at once, saying so; the
// TLS files are checked before any connection. Through the library and through `midas` itself.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../support/sam_robot.hpp"
#include "broker.hpp"
#include "cli.hpp"
#include "common/diagnostic.hpp"
#include "hallway.hpp"
#include "mission.hpp"
#include "mqtt/broker.hpp"
#include "mqtt/component_node.hpp"
#include "mqtt/remote_robot.hpp"
#include "robot/sim_robot.hpp"
#include "wait.hpp"
#include "world/route.hpp"
#include "../support/sam_facts.hpp"

namespace midas::mqtt {
namespace {

using testing::ChildProcess;
using testing::CliRun;
using testing::midas;
using testing::TestBroker;
using testing::eventually;
using testing::text_of;

const char* kUser = "robot";
const char* kPassword = "s3cret";

// The broker and the certificate tool are needed: missing, the test fails (scripts/setup).
#define REQUIRE_TOOLS()                                                                                       \
  ASSERT_TRUE(testing::have_mosquitto()) << "no " << testing::kMosquitto << " (scripts/setup installs mosquitto)"; \
  ASSERT_EQ(::access(testing::kOpenssl, X_OK), 0) << "no " << testing::kOpenssl << " (scripts/setup installs openssl)"

class Tls : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_TOOLS();
    broker_ = std::make_unique<TestBroker>(TestBroker::Config{{{kUser, kPassword}}, true, require_certificate_});
  }
  // The broker's URL and the given login, checked as `midas run` checks them.
  BrokerOptions login(const std::string& password, const std::string& cafile) const {
    return broker_options(broker_->url(), {kUser, password, cafile, "", ""});
  }
  RemoteOptions remote(const BrokerOptions& b) const {
    RemoteOptions o;
    o.robot = midas::testing::sam_robot();
    o.broker = b;
    o.prefix = "midas-tls";
    o.answer_timeout_s = 10;
    // Far longer than any refusal takes: a refusal that waited for it would show in the message
    // ("no connection ... within 60 s") and in the test's time.
    o.start_timeout_s = 60;
    return o;
  }
  NodeOptions node(const BrokerOptions& b) const {
    NodeOptions o;
    o.robot = midas::testing::sam_robot();
    o.broker = b;
    o.prefix = "midas-tls";
    return o;
  }
  std::string url() const { return broker_->url(); }

  bool require_certificate_ = false;
  world::World world_ = testing::hallway();
  std::unique_ptr<TestBroker> broker_;
};

TEST_F(Tls, SeedScenarioThroughTlsWithThePasswordIsAsInProcess) {
  world::RoutePlanner planner(world_);
  robot::SimRobot sim(midas::testing::sam_robot(), world_, planner);
  testing::Outcome local = testing::run_scenario(testing::table2_scenario(), sim);

  BrokerOptions b = login(kPassword, broker_->pki().ca());
  EXPECT_TRUE(b.tls);
  ComponentNode components(world_, node(b));
  components.start();
  RemoteRobot robot(world_, remote(b));
  robot.start();
  EXPECT_TRUE(components.connected());
  testing::Outcome out = testing::run_scenario(testing::table2_scenario(), robot);
  EXPECT_EQ(out.final_state(), "PlanCompleted") << out.failure;
  EXPECT_EQ(out.states, local.states);
  EXPECT_EQ(out.facts, local.facts);
  EXPECT_TRUE(midas::testing::holds(robot.state(), "(position migralgine pt5)"));
  EXPECT_TRUE(robot.dead_components().empty());
  EXPECT_EQ(components.stats().commands_executed, robot.commands().size());
}

// libmosquitto's own network thread ends for good at a TLS connection's abrupt end; the
// client's own thread must reconnect as over plain TCP.
TEST_F(Tls, BrokerRestartMidMissionIsSurvived) {
  world::RoutePlanner planner(world_);
  robot::SimRobot sim(midas::testing::sam_robot(), world_, planner);
  testing::Outcome local = testing::run_scenario(testing::table2_scenario(), sim);

  BrokerOptions b = login(kPassword, broker_->pki().ca());
  ComponentNode components(world_, node(b));
  components.start();
  RemoteRobot robot(world_, remote(b));
  robot.start();
  int restarts = 0;
  testing::Outcome out = testing::run_scenario(testing::table2_scenario(), robot, [&](exec::Executor&) {
    if (restarts == 0 && testing::carrying_out(robot, "base", "move_to")) {  // the base on its way to pt2
      broker_->restart();
      ++restarts;
    }
  });
  EXPECT_EQ(restarts, 1);
  EXPECT_EQ(out.final_state(), "PlanCompleted") << out.failure << robot.link_error();
  EXPECT_EQ(out.states, local.states);
  EXPECT_EQ(out.facts, local.facts);
  EXPECT_GE(robot.stats().reconnections, 1u);
  EXPECT_EQ(components.stats().commands_executed, robot.commands().size()) << "a command lost or executed twice";
}

TEST_F(Tls, ComponentsStartedBeforeTheBrokerConnectOnceItIsUp) {
  broker_->stop();
  BrokerOptions b = login(kPassword, broker_->pki().ca());
  ComponentNode components(world_, node(b));
  components.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // an attempt or two on a closed port
  EXPECT_FALSE(components.connected());
  broker_->start();
  EXPECT_TRUE(eventually([&] { return components.connected(); }));
  EXPECT_EQ(components.fatal_error(), "");
  RemoteRobot robot(world_, remote(b));
  EXPECT_NO_THROW(robot.start());
}

TEST_F(Tls, WrongPasswordIsRefusedAtOnceSayingSo) {
  RemoteRobot robot(world_, remote(login("wrong", broker_->pki().ca())));
  std::string e = text_of([&] { robot.start(); });
  EXPECT_NE(e.find("the MQTT broker at " + url() + " refused the username/password (user 'robot')"), std::string::npos) << e;
  EXPECT_NE(e.find("not authorised"), std::string::npos) << e;
  EXPECT_EQ(e.find("within"), std::string::npos) << "waited for the start time-out: " << e;

  // The components' side gives up too, rather than trying again every second.
  ComponentNode components(world_, node(login("wrong", broker_->pki().ca())));
  components.start();
  ASSERT_TRUE(eventually([&] { return !components.fatal_error().empty(); }));
  EXPECT_NE(components.fatal_error().find("refused the username/password"), std::string::npos) << components.fatal_error();
  EXPECT_FALSE(components.connected());
}

TEST_F(Tls, NoLoginIsRefusedAtOnceSayingWhatIsMissing) {
  RemoteRobot robot(world_, remote(broker_options(url(), {"", "", broker_->pki().ca(), "", ""})));
  std::string e = text_of([&] { robot.start(); });
  EXPECT_NE(e.find("refused a connection without a username/password (give --username and --password)"),
            std::string::npos)
      << e;
}

TEST_F(Tls, BrokerThatStartsRefusingTheLoginMidRunStopsTheRunAtOnce) {
  BrokerOptions b = login(kPassword, broker_->pki().ca());
  ComponentNode components(world_, node(b));
  components.start();
  RemoteOptions o = remote(b);
  // Far longer than the test takes: the refusal must stop the run, not this time-out.
  o.reconnect_timeout_s = 120;
  RemoteRobot robot(world_, o);
  robot.start();
  bool changed = false;
  testing::Outcome out = testing::run_scenario(testing::table2_scenario(), robot, [&](exec::Executor&) {
    if (!changed && testing::carrying_out(robot, "base", "move_to")) {  // on the way from pt1 to pt2
      std::string cmd = "/usr/bin/mosquitto_passwd -b " + broker_->dir().file("passwd") + " robot changed";
      ASSERT_EQ(std::system(cmd.c_str()), 0);
      broker_->restart();
      changed = true;
    }
  });
  ASSERT_TRUE(changed);
  EXPECT_TRUE(robot.link_lost());
  EXPECT_NE(robot.link_error().find("the MQTT broker at " + url() + " refused the username/password (user 'robot')"),
            std::string::npos)
      << robot.link_error();
  EXPECT_NE(robot.link_error().find("the run was stopped"), std::string::npos) << robot.link_error();
  EXPECT_EQ(out.result.reason, exec::EndReason::StopRequested);
  EXPECT_FALSE(midas::testing::holds(robot.state(), "(position migralgine pt5)"));
  EXPECT_TRUE(eventually([&] { return !components.fatal_error().empty(); }));
}

TEST_F(Tls, CaThatDidNotSignTheBrokersCertificateFailsTheHandshake) {
  RemoteRobot robot(world_, remote(login(kPassword, broker_->pki().other_ca())));
  std::string e = text_of([&] { robot.start(); });
  EXPECT_NE(e.find("TLS handshake with the MQTT broker at " + url() + " failed: certificate verify failed"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("not signed by the CA of --cafile '" + broker_->pki().other_ca() + "'"), std::string::npos) << e;
  EXPECT_EQ(e.find("within"), std::string::npos) << "waited for the start time-out: " << e;
}

TEST_F(Tls, PlainMqttOnTheTlsPortSuggestsMqtts) {
  std::string plain = "mqtt://127.0.0.1:" + std::to_string(broker_->port());
  RemoteOptions o = remote(broker_options(plain, {kUser, kPassword, "", "", ""}));
  o.start_timeout_s = 2;  // the broker just hangs up: nothing says it is for good
  RemoteRobot robot(world_, o);
  std::string e = text_of([&] { robot.start(); });
  EXPECT_NE(e.find("no connection to the MQTT broker at " + plain), std::string::npos) << e;
  EXPECT_NE(e.find("a TLS listener? it takes mqtts://"), std::string::npos) << e;
}

class TlsClientCertificate : public Tls {
 protected:
  void SetUp() override {
    require_certificate_ = true;
    Tls::SetUp();
  }
};

TEST_F(TlsClientCertificate, WithTheCertificateTheComponentsComeOnline) {
  const testing::TestPki& pki = broker_->pki();
  BrokerOptions b = broker_options(url(), {kUser, kPassword, pki.ca(), pki.client_cert(), pki.client_key()});
  ComponentNode components(world_, node(b));
  components.start();
  RemoteRobot robot(world_, remote(b));
  EXPECT_NO_THROW(robot.start());
  EXPECT_TRUE(eventually([&] { return components.connected(); }));
}

TEST_F(TlsClientCertificate, WithoutOneTheHandshakeFailsSayingWhatIsMissing) {
  RemoteRobot robot(world_, remote(login(kPassword, broker_->pki().ca())));
  std::string e = text_of([&] { robot.start(); });
  EXPECT_NE(e.find("TLS handshake with the MQTT broker at " + url() + " failed"), std::string::npos) << e;
  EXPECT_NE(e.find("the broker wants a client certificate: give --certfile and --keyfile"), std::string::npos) << e;
}

// Before any connection: the flag and the file named, an InputError (exit 2 from `midas`).
class TlsFiles : public ::testing::Test {
 protected:
  std::string check(const BrokerSettings& l, const std::string& url = "mqtts://127.0.0.1:8883") {
    try {
      broker_options(url, l);
    } catch (const InputError& e) {
      return e.format();
    }
    return "(accepted)";
  }
  std::string write(const std::string& name, const std::string& text) {
    std::string path = dir_.file(name);
    std::ofstream(path) << text;
    return path;
  }
  testing::TempDir dir_;
};

TEST_F(TlsFiles, MissingOrUnreadableCaFileNamesTheFlagAndTheFile) {
  std::string missing = dir_.file("nowhere.pem");
  std::string e = check({"", "", missing, "", ""});
  EXPECT_NE(e.find("--cafile"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot read the CA file '" + missing + "': No such file or directory"), std::string::npos) << e;

  e = check({"", "", dir_.file(""), "", ""});
  EXPECT_NE(e.find("--cafile: error: the CA file"), std::string::npos) << e;
  EXPECT_NE(e.find("is a directory"), std::string::npos) << e;

  e = check({"", "", write("notes.txt", "not a certificate\n"), "", ""});
  EXPECT_NE(e.find("--cafile: error:"), std::string::npos) << e;
  EXPECT_NE(e.find("holds no PEM certificate"), std::string::npos) << e;
}

TEST_F(TlsFiles, ClientCertificateAndKeyAreCheckedToo) {
  std::string cert = write("client.pem", "-----BEGIN CERTIFICATE-----\nMIIB\n-----END CERTIFICATE-----\n");
  std::string key = write("client.key", "-----BEGIN PRIVATE KEY-----\nMIGH\n-----END PRIVATE KEY-----\n");
  std::string encrypted = write("encrypted.key", "-----BEGIN ENCRYPTED PRIVATE KEY-----\nMIHj\n-----END ENCRYPTED PRIVATE KEY-----\n");
  EXPECT_EQ(check({"", "", "", cert, key}), "(accepted)");
  EXPECT_NE(check({"", "", "", cert, ""}).find("--certfile: error: give both --certfile and --keyfile, or neither"),
            std::string::npos);
  EXPECT_NE(check({"", "", "", "", key}).find("--keyfile: error: give both"), std::string::npos);
  std::string e = check({"", "", "", cert, encrypted});
  EXPECT_NE(e.find("--keyfile: error: the private key file '" + encrypted + "' is encrypted"), std::string::npos) << e;
  e = check({"", "", "", cert, cert});
  EXPECT_NE(e.find("--keyfile: error:"), std::string::npos) << e;
  EXPECT_NE(e.find("holds no PEM private key"), std::string::npos) << e;
  e = check({"", "", "", dir_.file("none.pem"), key});
  EXPECT_NE(e.find("--certfile: error: cannot read the certificate file"), std::string::npos) << e;
}

TEST_F(TlsFiles, LoginAndScheme) {
  EXPECT_NE(check({"", "pw", "", "", ""}).find("--password: error: a password (--password or MIDAS_BROKER_PASSWORD) needs a user name"),
            std::string::npos);
  // A CA means TLS whatever the scheme, as with Mosquitto's own clients; the port stays the URL's.
  std::string ca = write("ca.pem", "-----BEGIN CERTIFICATE-----\nMIIB\n-----END CERTIFICATE-----\n");
  BrokerOptions b = broker_options("mqtt://127.0.0.1", {"u", "p", ca, "", ""});
  EXPECT_TRUE(b.tls);
  EXPECT_EQ(b.port, 1883);
  EXPECT_EQ(b.username, "u");
  EXPECT_EQ(b.password, "p");
  EXPECT_EQ(b.cafile, ca);
  EXPECT_EQ(broker_text(b), "mqtts://127.0.0.1:1883");
  EXPECT_FALSE(broker_options("mqtt://127.0.0.1", {}).tls);
  EXPECT_EQ(broker_options("mqtt://127.0.0.1", {}).version, MqttVersion::v3_1_1);
  EXPECT_EQ(broker_options("mqtt://127.0.0.1", {"", "", "", "", "", "5"}).version, MqttVersion::v5);
  EXPECT_NE(check({"", "", "", "", "", "4"}).find("--mqtt-version: error: unknown MQTT version '4' (3.1.1 or 5)"),
            std::string::npos);
  EXPECT_EQ(broker_options("mqtts://127.0.0.1", {}).port, 8883);
}

// `midas component` and `midas run` as a user runs them, on examples/sam.
class TlsCli : public Tls {
 protected:
  std::string login_flags(const std::string& password, const std::string& cafile) const {
    return " --broker " + url() + " --cafile " + cafile + " --username " + kUser +
           (password.empty() ? "" : " --password " + password);
  }
  void start_components() {
    components_.start({MIDAS_BINARY, "component", "all", "--robot", MIDAS_SOURCE_DIR "/examples/sam", "-q", "--broker", url(), "--cafile", broker_->pki().ca(),
                       "--username", kUser, "--password", kPassword, "--topic-prefix", "midas-tls"},
                      broker_->dir().file("component.out"));
  }
  ChildProcess components_;
};

const std::string kGoal = " examples/sam --goal 'bring migralgine to the person' --topic-prefix midas-tls";

TEST_F(TlsCli, ComponentAndRunReachTheGoalThroughTlsWithThePassword) {
  start_components();
  // The password from the environment, out of the process list.
  // A generous answer time-out: under the sanitizers on a busy machine a component may answer late.
  CliRun r = midas("run" + kGoal + " --answer-timeout 30" + login_flags("", broker_->pki().ca()),
                   std::string("MIDAS_BROKER_PASSWORD=") + kPassword);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("goal reached: (position migralgine pt5)"), std::string::npos) << r.out;
}

TEST_F(TlsCli, WrongPasswordExitsNonZeroWithTheRefusal) {
  CliRun run = midas("run" + kGoal + login_flags("wrong", broker_->pki().ca()));
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_NE(run.out.find("midas run: error: the MQTT broker at " + url() + " refused the username/password (user 'robot')"),
            std::string::npos)
      << run.out;
  // `midas component` would otherwise wait for the broker until stopped (timeout: status 124).
  CliRun component = midas("component all --robot examples/sam --topic-prefix midas-tls" + login_flags("wrong", broker_->pki().ca()));
  EXPECT_EQ(component.status, 1) << component.out;
  EXPECT_NE(component.out.find("midas component: error: the MQTT broker at " + url() + " refused the username/password"),
            std::string::npos)
      << component.out;
}

TEST_F(TlsCli, ForeignCaExitsNonZeroWithTheTlsError) {
  CliRun r = midas("run" + kGoal + login_flags(kPassword, broker_->pki().other_ca()));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("midas run: error: TLS handshake with the MQTT broker at " + url() + " failed: certificate verify failed"),
            std::string::npos)
      << r.out;
  CliRun component = midas("component base --robot examples/sam" + login_flags(kPassword, broker_->pki().other_ca()));
  EXPECT_EQ(component.status, 1) << component.out;
  EXPECT_NE(component.out.find("TLS handshake with the MQTT broker at " + url() + " failed"), std::string::npos)
      << component.out;
}

TEST_F(TlsCli, MissingCaFileIsAnInputErrorNamingTheFlagAndTheFile) {
  std::string missing = broker_->dir().file("no-such-ca.pem");
  CliRun r = midas("run" + kGoal + login_flags(kPassword, missing));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--cafile: error: cannot read the CA file '" + missing + "': No such file or directory"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("plan:"), std::string::npos) << "planned before checking the options: " << r.out;
  CliRun component = midas("component all --robot examples/sam" + login_flags(kPassword, missing));
  EXPECT_EQ(component.status, 2) << component.out;
  EXPECT_NE(component.out.find("--cafile: error: cannot read the CA file"), std::string::npos) << component.out;
}

}  // namespace
}  // namespace midas::mqtt
