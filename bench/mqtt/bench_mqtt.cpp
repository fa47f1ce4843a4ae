// Round trips through a real MQTT broker on loopback: a command and its reply (RemoteRobot::send
// up to the component's acceptance), and one tick of the shared clock answered by 1 and by 5
// components. Starts its own Mosquitto on a free port (or uses --broker URL) and serves the
// components from this process, each on its own connection as `midas component` does. With its
// own broker, also the time to resume after a broker restart: from the signal (SIGTERM, as a
// service manager stops it, or SIGKILL) until the next tick is answered by all 5 components, the
// broker started again at once on the same port.
//
// Last, the SAM mission in process and through the broker, with and without ticking idle time.
//
//   build/bench/mqtt/bench_mqtt [--count N] [--restarts N] [--missions N] [--broker mqtt://HOST:PORT]
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "../../tests/support/sam_robot.hpp"
#include "mqtt/component_node.hpp"
#include "mqtt/mqtt_link.hpp"
#include "mqtt/remote_robot.hpp"
#include "robot/sim_link.hpp"
#include "supervisor/mission.hpp"
#include "world/world_file.hpp"

namespace {

using namespace midas;
using Clock = std::chrono::steady_clock;

world::World small_world() {
  world::World w;
  w.file = "bench";
  w.map.resolution_m = 0.1;
  w.map.width = 40;
  w.map.height = 10;
  w.map.occupied.assign(400, 0);
  w.robot.start = "pt1";
  w.robot.heading = "abm";
  w.waypoints.push_back({"pt1", {{1.0, 0.5}, 0.0}, "", {}});
  w.waypoints.push_back({"pt2", {{3.0, 0.5}, 0.0}, "", {}});
  w.robot.arm.poses.push_back({"rest", {"ptr3", "rotr3", {0.2, 0, 0.4}, {}}, {}});
  w.robot.arm.poses.push_back({"transport", {"ptrt", "rotrt", {0.25, 0, 0.5}, {}}, {}});
  w.robot.arm.poses.push_back({"drop", {"ptrd", "rotrd", {0.55, 0, 0.3}, {}}, {}});
  w.robot.arm.poses.push_back({"hand_over", {"ptrh", "rotrh", {0.5, 0.1, 0.9}, {}}, {}});
  w.robot.arm.start = "rest";
  w.robot.arm.person_takes = "hand_over";
  return w;
}

int free_port() {
  int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(s);
  return ntohs(a.sin_port);
}

struct Row {
  std::string what;
  std::vector<double> us;
};

void print(const std::vector<Row>& rows) {
  std::printf("%-44s %8s %10s %10s %10s\n", "round trip through the broker (loopback)", "count", "median us", "p99 us",
              "max us");
  for (Row r : rows) {
    std::sort(r.us.begin(), r.us.end());
    auto at = [&](double q) { return r.us[std::min(r.us.size() - 1, static_cast<std::size_t>(q * r.us.size()))]; };
    std::printf("%-44s %8zu %10.1f %10.1f %10.1f\n", r.what.c_str(), r.us.size(), at(0.5), at(0.99), r.us.back());
  }
}

double micros(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

pid_t start_broker(const std::string& conf, int port) {
  pid_t pid = ::fork();
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    std::freopen("/dev/null", "w", stderr);
    ::execl("/usr/sbin/mosquitto", "mosquitto", "-c", conf.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Until it listens.
  for (int i = 0; i < 1000; ++i) {
    int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    bool up = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    ::close(s);
    if (up) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pid;
}

// The SAM mission ("bring migralgine to the person" in examples/sam, 9,188 ticks of 10 ms) in
// process and through the broker, its components served from this process by one node: the
// wall clock of each run (seconds) and the ticks the components were sent.
void print_missions(const std::string& url, int runs) {
  const std::string sam = std::string(MIDAS_SOURCE_DIR) + "/examples/sam";
  world::World w = world::load_world(sam + "/world.yaml");
  struct Way {
    std::string what;
    int kind;  // 0 in process, 1 through the broker, 2 through the broker in lock step
    std::vector<double> s;
    std::uint64_t ticks = 0;
  };
  std::vector<Way> ways = {{"in process", 0, {}}, {"through the broker (ticks for the busy only)", 1, {}},
                           {"through the broker, lock step (every tick)", 2, {}}};
  for (Way& way : ways) {
    for (int i = 0; i < runs; ++i) {
      std::unique_ptr<mqtt::ComponentNode> node;
      supervisor::MissionOptions o;
      if (way.kind == 0) {
        o.robot = robot::simulated_robot();
      } else {
        mqtt::NodeOptions no;
        no.robot = midas::testing::sam_robot();
        no.broker = mqtt::parse_broker_url(url);
        no.prefix = "bench-mission";
        no.probe_s = 0.2;
        node = std::make_unique<mqtt::ComponentNode>(w, no);
        node->start();
        while (!node->serving()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        mqtt::RemoteOptions ro;
        ro.broker = no.broker;
        ro.prefix = "bench-mission";
        ro.skip_idle = way.kind == 1;
        o.robot = mqtt::robot_behind_broker(ro);
      }
      supervisor::Mission mission(sam, o);
      supervisor::MissionObserver quiet;
      supervisor::MissionReport r = mission.run("bring migralgine to the person", quiet);
      if (r.outcome != supervisor::MissionOutcome::GoalReached)
        std::fprintf(stderr, "bench_mqtt: the mission %s did not reach its goal: %s\n", way.what.c_str(), r.cause.c_str());
      way.s.push_back(r.wall_seconds);
      if (node) {
        way.ticks = node->stats().ticks;
        node->stop();
      }
    }
  }
  std::printf("\n%-44s %8s %10s %10s %10s %8s\n", "the SAM mission (wall clock)", "runs", "median s", "min s", "max s",
              "ticks");
  for (Way& way : ways) {
    std::sort(way.s.begin(), way.s.end());
    std::printf("%-44s %8zu %10.3f %10.3f %10.3f %8llu\n", way.what.c_str(), way.s.size(), way.s[way.s.size() / 2],
                way.s.front(), way.s.back(), static_cast<unsigned long long>(way.ticks));
  }
}

}  // namespace

int main(int argc, char** argv) {
  int count = 2000;
  int restarts = 5;
  int missions = 3;
  std::string url;
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string a = argv[i];
    if (a == "--count") count = std::max(10, std::atoi(argv[i + 1]));
    else if (a == "--restarts") restarts = std::max(0, std::atoi(argv[i + 1]));
    else if (a == "--broker") url = argv[i + 1];
    else if (a == "--missions") missions = std::max(0, std::atoi(argv[i + 1]));
  }
  pid_t broker = -1;
  int port = 0;
  std::filesystem::path dir;
  std::string conf;
  if (url.empty()) {
    if (::access("/usr/sbin/mosquitto", X_OK) != 0) {
      std::fprintf(stderr, "bench_mqtt: no /usr/sbin/mosquitto (scripts/setup installs it), and no --broker given\n");
      return 1;
    }
    port = free_port();
    dir = std::filesystem::temp_directory_path() / ("midas-bench-mqtt-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    conf = (dir / "mosquitto.conf").string();
    std::ofstream(conf) << "listener " << port << " 127.0.0.1\npersistence false\nset_tcp_nodelay true\nallow_anonymous true\n";
    broker = start_broker(conf, port);
    url = "mqtt://127.0.0.1:" + std::to_string(port);
  }

  world::World w = small_world();
  std::vector<Row> rows;
  {
    mqtt::NodeOptions no;
    no.robot = midas::testing::sam_robot();
    no.broker = mqtt::parse_broker_url(url);
    no.prefix = "bench1";
    no.components = {"display"};
    mqtt::ComponentNode node(w, no);
    node.start();
    mqtt::RemoteOptions ro;
    ro.robot = midas::testing::sam_robot();
    ro.broker = no.broker;
    ro.prefix = "bench1";
    ro.components = {"display"};
    ro.skip_idle = false;  // every tick a round trip: what is measured here
    mqtt::RemoteRobot robot(w, ro);
    robot.start();
    Row cmd{"command -> reply (display.show)", {}};
    Row tick{"tick -> answer, 1 component", {}};
    for (int i = 0; i < count; ++i) {
      auto t0 = Clock::now();
      robot.send("display", "show", {{"text", std::string("hello")}, {"type", std::string("NORMAL")}});
      auto t1 = Clock::now();
      robot.advance(std::chrono::milliseconds(10 * (i + 1)));
      auto t2 = Clock::now();
      cmd.us.push_back(micros(t1 - t0));
      tick.us.push_back(micros(t2 - t1));
    }
    rows.push_back(cmd);
    rows.push_back(tick);
    node.stop();
  }
  {
    mqtt::NodeOptions no;
    no.robot = midas::testing::sam_robot();
    no.broker = mqtt::parse_broker_url(url);
    no.prefix = "bench5";
    mqtt::ComponentNode node(w, no);
    node.start();
    mqtt::RemoteOptions ro;
    ro.robot = midas::testing::sam_robot();
    ro.broker = no.broker;
    ro.prefix = "bench5";
    ro.skip_idle = false;
    mqtt::RemoteRobot robot(w, ro);
    robot.start();
    Row tick{"tick -> answers, 5 components", {}};
    for (int i = 0; i < count; ++i) {
      auto t0 = Clock::now();
      robot.advance(std::chrono::milliseconds(10 * (i + 1)));
      tick.us.push_back(micros(Clock::now() - t0));
    }
    rows.push_back(tick);
    // A broker restart between two ticks: the signal, the broker started again, the next tick.
    std::vector<Row> resumes = {{"resume after a broker restart, SIGTERM", {}}, {"resume after a broker restart, SIGKILL", {}}};
    for (int i = 0; broker > 0 && i < restarts; ++i)
      for (int k = 0; k < 2; ++k) {
        auto t0 = Clock::now();
        ::kill(broker, k == 0 ? SIGTERM : SIGKILL);
        ::waitpid(broker, nullptr, 0);
        broker = start_broker(conf, port);
        robot.advance(std::chrono::milliseconds(10 * (count + 2 * i + k + 1)));
        resumes[static_cast<std::size_t>(k)].us.push_back(micros(Clock::now() - t0));
      }
    if (!robot.dead_components().empty() || robot.link_lost())
      std::fprintf(stderr, "bench_mqtt: a restart was taken for a death or a lost link\n");
    if (broker > 0 && restarts > 0) rows.insert(rows.end(), resumes.begin(), resumes.end());
    node.stop();
  }
  print(rows);
  if (missions > 0) print_missions(url, missions);
  if (broker > 0) {
    ::kill(broker, SIGTERM);
    ::waitpid(broker, nullptr, 0);
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  return 0;
}
