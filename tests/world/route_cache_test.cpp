// The waypoints' routes kept between runs: read back exactly as planned, found again only for the
// same geometry, and planned anew whenever the file is missing, damaged or not writable.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "world/route_cache.hpp"
#include "world/world_file.hpp"

namespace midas::world {
namespace {

namespace fs = std::filesystem;
const std::string kSource = MIDAS_SOURCE_DIR;

const World& apartment() {
  static const World w = load_world(kSource + "/examples/sam/world.yaml");
  return w;
}

void expect_same(const Connectivity& a, const Connectivity& b) {
  ASSERT_EQ(a.paths.size(), b.paths.size());
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    const Connection &x = a.paths[i], &y = b.paths[i];
    EXPECT_EQ(x.from, y.from);
    EXPECT_EQ(x.to, y.to);
    EXPECT_EQ(x.length_m, y.length_m) << x.from << " " << x.to;  // exactly: doubles round-trip
    EXPECT_EQ(x.drive_time_s, y.drive_time_s);
    EXPECT_EQ(x.route, y.route);
    EXPECT_EQ(x.doors, y.doors);
  }
  EXPECT_EQ(a.via, b.via);
  EXPECT_EQ(a.unreachable, b.unreachable);
  EXPECT_EQ(a.many_doors, b.many_doors);
}

class RouteCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("midas-route-cache-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
  }
  void TearDown() override {
    std::error_code ec;  // a test may have left it unwritable, or made none
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  std::string dir_;
};

TEST_F(RouteCacheTest, WhatIsReadBackIsWhatWasPlanned) {
  const World& w = apartment();
  RoutePlanner planner(w);
  const Connectivity planned = connect_waypoints(w, planner, std::set<std::string>{});
  RouteCache cache(dir_ + "/nested");  // made when first written
  const std::uint64_t key = route_fingerprint(w, {});
  EXPECT_FALSE(cache.read(key, w));
  expect_same(cache.connect(w, planner, {}), planned);
  ASSERT_TRUE(fs::exists(cache.file_for(key)));
  std::optional<Connectivity> kept = cache.read(key, w);
  ASSERT_TRUE(kept);
  expect_same(*kept, planned);
  expect_same(cache.connect(w, planner, {}), planned);
  // Closed doors are another geometry, with a file of their own.
  std::set<std::string> shut{"living-door"};
  EXPECT_NE(route_fingerprint(w, shut), key);
  expect_same(cache.connect(w, planner, shut), connect_waypoints(w, planner, shut));
  EXPECT_TRUE(fs::exists(cache.file_for(route_fingerprint(w, shut))));
}

TEST_F(RouteCacheTest, AnyChangeOfTheGeometryIsAnotherFingerprint) {
  const World& w = apartment();
  const std::uint64_t key = route_fingerprint(w, {});
  EXPECT_EQ(route_fingerprint(w, {}), key);
  auto changed = [&](auto&& change) {
    World v = w;
    change(v);
    return route_fingerprint(v, {});
  };
  EXPECT_NE(changed([](World& v) { v.map.occupied[1234] ^= 1; }), key);
  EXPECT_NE(changed([](World& v) { v.map.resolution_m *= 1.01; }), key);
  EXPECT_NE(changed([](World& v) { v.map.origin.at.x += 0.01; }), key);
  EXPECT_NE(changed([](World& v) { v.robot.radius_m += 0.01; }), key);
  EXPECT_NE(changed([](World& v) { v.robot.speed_m_s *= 2; }), key);
  EXPECT_NE(changed([](World& v) { v.via_radius_m += 0.1; }), key);
  EXPECT_NE(changed([](World& v) { v.waypoints[3].pose.at.y += 0.05; }), key);
  EXPECT_NE(changed([](World& v) { v.waypoints[3].name = "elsewhere"; }), key);
  EXPECT_NE(changed([](World& v) { v.doors[0].area.vertices[0].x += 0.05; }), key);
  EXPECT_NE(changed([](World& v) { v.doors.pop_back(); }), key);
  EXPECT_NE(changed([](World& v) { v.forbidden.push_back(ForbiddenZone{"rug", v.doors[0].area, {}}); }), key);
  // What does not change a route keeps the file: a label, a door's state (the closed set is
  // given), an item.
  EXPECT_EQ(changed([](World& v) { v.items.clear(); }), key);
  EXPECT_EQ(changed([](World& v) { v.doors[0].open = !v.doors[0].open; }), key);
}

TEST_F(RouteCacheTest, ADamagedOrForeignFileIsPlannedAnewAndReplaced) {
  const World& w = apartment();
  RoutePlanner planner(w);
  RouteCache cache(dir_);
  const std::uint64_t key = route_fingerprint(w, {});
  const Connectivity planned = cache.connect(w, planner, {});
  const std::string file = cache.file_for(key);
  std::string good;
  {
    std::ifstream in(file);
    good.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto with = [&](const std::string& text) {
    std::ofstream(file, std::ios::trunc) << text;
    EXPECT_FALSE(cache.read(key, w)) << text.substr(0, 80);
    expect_same(cache.connect(w, planner, {}), planned);
    EXPECT_TRUE(cache.read(key, w)) << "the file was not rewritten";
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  };
  with("");
  with("garbage");
  with(good.substr(0, good.size() / 2));                                   // cut short
  with(replaced("\"midas_routes\":1", "\"midas_routes\":99"));             // another version
  with(replaced("\"fingerprint\":\"", "\"fingerprint\":\"0"));            // another geometry's
  with(replaced("\"from\":\"pt1\"", "\"from\":\"nowhere\""));              // no such waypoint
  with(replaced("\"drive_time_s\":", "\"drive_time_s\":-"));              // a negative time
  with(replaced("\"route\":[[", "\"route\":[[\"x\","));                   // not a point
  // A directory where the file should be: read nothing, plan, write nothing, crash nowhere.
  fs::remove(file);
  fs::create_directory(file);
  EXPECT_FALSE(cache.read(key, w));
  expect_same(cache.connect(w, planner, {}), planned);
}

TEST_F(RouteCacheTest, AnUnwritableOrMissingDirectoryOnlyCostsThePlanning) {
  const World& w = apartment();
  RoutePlanner planner(w);
  const Connectivity planned = connect_waypoints(w, planner, std::set<std::string>{});
  fs::create_directories(dir_);
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  RouteCache cache(dir_ + "/sub");
  expect_same(cache.connect(w, planner, {}), planned);
  if (::geteuid() != 0) EXPECT_FALSE(fs::exists(cache.file_for(route_fingerprint(w, {}))));  // root writes anyway
  expect_same(RouteCache().connect(w, planner, {}), planned);  // no directory at all
  EXPECT_FALSE(RouteCache().write(1, planned));
}

// Sets or (nullptr) unsets a variable for the scope, then puts it back as it was.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* v = std::getenv(name)) had_ = true, old_ = v;
    value ? ::setenv(name, value, 1) : ::unsetenv(name);
  }
  ~ScopedEnv() { had_ ? ::setenv(name_, old_.c_str(), 1) : ::unsetenv(name_); }

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

TEST(RouteCacheEnvironment, TheDirectoryFromTheEnvironment) {
  {
    ScopedEnv cache("MIDAS_ROUTE_CACHE", "/tmp/somewhere");
    EXPECT_EQ(RouteCache::from_environment().directory(), "/tmp/somewhere");
  }
  {
    ScopedEnv cache("MIDAS_ROUTE_CACHE", "off");
    EXPECT_EQ(RouteCache::from_environment().directory(), "");
  }
  ScopedEnv cache("MIDAS_ROUTE_CACHE", nullptr);
  {
    ScopedEnv xdg("XDG_CACHE_HOME", "/tmp/xdg");
    EXPECT_EQ(RouteCache::from_environment().directory(), "/tmp/xdg/midas");
  }
  ScopedEnv xdg("XDG_CACHE_HOME", nullptr);
  {
    ScopedEnv home("HOME", "/home/someone");
    EXPECT_EQ(RouteCache::from_environment().directory(), "/home/someone/.cache/midas");
  }
  ScopedEnv home("HOME", nullptr);
  EXPECT_EQ(RouteCache::from_environment().directory(), "");
}

}  // namespace
}  // namespace midas::world
