// Goal to first motion (issue 14): from nothing in memory to the first command the robot
// receives, for each of a package's example requests: load the robot package, build the home
// graph (the routes planned on the map), read the request, bind, plan, translate, load the
// scenario, and the executor's first tick, which sends the first command. Each sample runs in a
// fresh child process (fork), so that nothing is warm but the program's code; the child reports
// when each stage ended, in wall-clock and CPU time since its start. Target: under 10 ms whole.
//
// Each request is timed twice: with the waypoints' routes planned in the process, and with them
// read from the route file a first run wrote (MIDAS_ROUTE_CACHE, world/route_cache.hpp).
//
//   build/bench/supervisor/bench_first_motion [RUNS] [PACKAGE_DIR]   (default 15, examples/sam)
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "robot/sim_link.hpp"
#include "supervisor/mission.hpp"

namespace {

using namespace midas;

double cpu_ms() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The stages a child reports, each as (wall ms, CPU ms) since the child began.
constexpr int kStages = 3;  // package loaded, first plan ready, first command sent
const char* const kStageNames[kStages] = {"package loaded (all files read and checked)",
                                          "plan ready (graph, request, bind, plan, translate)",
                                          "first motion (scenario loaded, first tick)"};
struct Sample {
  double wall[kStages], cpu[kStages];
};

// The observer that ends the child at the first state entered: its ON_ENTRY has sent the first
// command in that same tick.
class FirstMotion : public supervisor::MissionObserver {
 public:
  FirstMotion(Sample& s, int fd) : s_(s), fd_(fd) {}
  void mark(int stage) {
    s_.wall[stage] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count();
    s_.cpu[stage] = cpu_ms() - cpu0_;
  }
  void planned(const supervisor::MissionPlan&) override { mark(1); }
  void state_entered(std::string_view, std::string_view, supervisor::Duration) override {
    mark(2);
    ssize_t n = ::write(fd_, &s_, sizeof s_);
    ::_exit(n == static_cast<ssize_t>(sizeof s_) ? 0 : 1);
  }

 private:
  Sample& s_;
  int fd_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  double cpu0_ = cpu_ms();
};

// One sample in a fresh process; false when the child did not reach a first motion.
bool sample(const std::string& dir, const std::string& request, Sample& out) {
  int fds[2];
  if (::pipe(fds) != 0) return false;
  pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    Sample s{};
    FirstMotion observer(s, fds[1]);
    supervisor::MissionOptions o;
    o.robot = robot::simulated_robot();
    supervisor::Mission mission(dir, o);
    observer.mark(0);
    mission.run(request, observer);
    ::_exit(2);  // the mission ended without a first motion
  }
  ::close(fds[1]);
  Sample s{};
  ssize_t n = ::read(fds[0], &s, sizeof s);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (n != static_cast<ssize_t>(sizeof s) || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return false;
  out = s;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
  const std::string dir = argc > 2 ? argv[2] : std::string(MIDAS_SOURCE_DIR) + "/examples/sam";
  std::vector<std::string> requests;
  {
    supervisor::Mission m(dir, {});
    requests = m.suggested_goals();
  }
  if (requests.size() > 4) requests.resize(4);
  // The routes between the waypoints planned in each process (no route file, as at a home's first
  // run), then read from a route file (world/route_cache.hpp) that the first sample writes.
  char cache[] = "/tmp/midas-first-motion-XXXXXX";
  if (!::mkdtemp(cache)) return 1;
  struct Kind {
    const char* name;
    const char* env;
  } kinds[] = {{"routes planned", "off"}, {"routes read", cache}};
  std::printf("Goal to first motion, %s, %d fresh processes per request and kind (median ms since the process began)\n\n",
              dir.c_str(), runs);
  std::printf("| request | routes | stage | wall | CPU |\n|---|---|---|---:|---:|\n");
  for (const std::string& r : requests) {
    for (const Kind& kind : kinds) {
      ::setenv("MIDAS_ROUTE_CACHE", kind.env, 1);
      std::vector<double> wall[kStages], cpu[kStages];
      int failed = 0;
      for (int i = 0; i < runs; ++i) {
        Sample s{};
        if (!sample(dir, r, s)) {
          ++failed;
          continue;
        }
        for (int k = 0; k < kStages; ++k) wall[k].push_back(s.wall[k]), cpu[k].push_back(s.cpu[k]);
      }
      for (int k = 0; k < kStages; ++k)
        std::printf("| %s | %s | %s | %.2f | %.2f |\n", k == 0 && &kind == kinds ? r.c_str() : "",
                    k == 0 ? kind.name : "", kStageNames[k], median(wall[k]), median(cpu[k]));
      if (failed) std::printf("| | | (%d of %d runs reached no first motion) | | |\n", failed, runs);
    }
  }
  std::filesystem::remove_all(cache);
  return 0;
}
