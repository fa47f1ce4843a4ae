// Reading map_server maps: the YAML's fields, P5 and P2 images, the trinary thresholds, and
// errors that name the file and the place.
#include <gtest/gtest.h>

#include "world/occupancy_map.hpp"

namespace midas::world {
namespace {

const std::string kYaml = "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";

std::string error_of(const std::string& yaml, const std::string& pgm) {
  try {
    read_occupancy_map(yaml, "m.yaml", pgm, "m.pgm");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Map, ReadsABinaryImageWithTheTrinaryThresholds) {
  // 0 = black = occupied, 254 = free, 205 = unknown (p = 0.196..: not below free_thresh).
  std::string pgm = std::string("P5\n# a comment\n3 2\n255\n") + std::string("\x00\xfe\xcd\xfe\xfe\xc8", 6);
  OccupancyGrid g = read_occupancy_map(kYaml, "m.yaml", pgm, "m.pgm");
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_DOUBLE_EQ(g.resolution_m, 0.5);
  EXPECT_DOUBLE_EQ(g.origin.at.x, -1.0);
  EXPECT_DOUBLE_EQ(g.origin.at.y, 2.0);
  EXPECT_EQ(g.occupied, (std::vector<std::uint8_t>{1, 0, 1, 0, 0, 1}));  // 200 -> p 0.216: not free
  EXPECT_TRUE(g.is_occupied(0, 0));
  EXPECT_FALSE(g.is_occupied(1, 0));
}

TEST(Map, ReadsAnAsciiImageAndNegate) {
  std::string pgm = "P2 2 2 15\n0 15\n15 7\n";
  OccupancyGrid g = read_occupancy_map(kYaml, "m.yaml", pgm, "m.pgm");
  EXPECT_EQ(g.occupied, (std::vector<std::uint8_t>{1, 0, 0, 1}));
  std::string negated = kYaml;
  negated.replace(negated.find("negate: 0"), 9, "negate: 1");
  OccupancyGrid n = read_occupancy_map(negated, "m.yaml", pgm, "m.pgm");
  EXPECT_EQ(n.occupied, (std::vector<std::uint8_t>{0, 1, 1, 1}));
}

TEST(Map, ReadsSixteenBitImages) {
  std::string pgm = std::string("P5 2 1 65535\n") + std::string("\x00\x00\xff\xff", 4);
  OccupancyGrid g = read_occupancy_map(kYaml, "m.yaml", pgm, "m.pgm");
  EXPECT_EQ(g.occupied, (std::vector<std::uint8_t>{1, 0}));
}

TEST(Map, GridGeometryFollowsTheOrigin) {
  std::string pgm = "P2 4 2 255\n254 254 254 254\n254 254 254 254\n";
  OccupancyGrid g = read_occupancy_map(kYaml, "m.yaml", pgm, "m.pgm");
  // The lower-left cell is row 1 (the image's bottom row); its corner is the origin.
  EXPECT_EQ(cell_at(g, {-0.9, 2.1}), (Cell{0, 1}));
  EXPECT_EQ(cell_at(g, {0.9, 2.9}), (Cell{3, 0}));
  EXPECT_FALSE(cell_at(g, {-1.1, 2.1}));
  EXPECT_FALSE(cell_at(g, {0, 3.1}));
  Point2 c = cell_centre(g, Cell{0, 0});
  EXPECT_DOUBLE_EQ(c.x, -0.75);
  EXPECT_DOUBLE_EQ(c.y, 2.75);
}

TEST(Map, PgmErrorsNameTheFileAndWhatIsWrong) {
  EXPECT_EQ(error_of(kYaml, "P6 1 1 255\n\x01"), "m.pgm: error: PGM: bad magic number (expected P5 or P2, a greyscale netpbm image)");
  EXPECT_EQ(error_of(kYaml, "P5 3 2 255\nabc"),
            "m.pgm: error: PGM: truncated data at byte 14: 3 x 2 pixels need 6 bytes after the header, found 3");
  EXPECT_EQ(error_of(kYaml, "P2 2 2 255\n1 2 3"), "m.pgm: error: PGM: truncated data at byte 16: found 3 of 4 pixels");
  EXPECT_EQ(error_of(kYaml, "P2 2 1 9\n1 12"), "m.pgm: error: PGM: pixel 1 (byte 11) is above the maximum grey value");
  EXPECT_EQ(error_of(kYaml, "P5 2 x 255\n"), "m.pgm: error: PGM: expected the height at byte 5, found 'x'");
  EXPECT_EQ(error_of(kYaml, "P5 0 2 255\n"), "m.pgm: error: PGM: the image is empty (0 x 2)");
  EXPECT_EQ(error_of(kYaml, "P5 2 2 70000\n"), "m.pgm: error: PGM: the maximum grey value 70000 is not in 1..65535");
  EXPECT_EQ(error_of(kYaml, "P5 100000 100000 255\n"), "m.pgm: error: PGM: the image is too large (100000 x 100000 pixels)");
  EXPECT_EQ(error_of(kYaml, "P5 2"), "m.pgm: error: PGM: the header ends before the height (byte 4)");
}

TEST(Map, YamlErrorsHaveLineAndColumn) {
  EXPECT_EQ(error_of("image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\n", "P2 1 1 255 0"),
            "m.yaml:2:13: error: 'resolution' should be a number, not 'fine'");
  EXPECT_EQ(error_of("image: m.pgm\nresolution: 0.1\norigin: [0, 0]\n", "P2 1 1 255 0"),
            "m.yaml:3:9: error: 'origin' should be [x, y, yaw]");
  EXPECT_EQ(error_of("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nmode: raw\n", "P2 1 1 255 0"),
            "m.yaml:4:7: error: 'mode' should be trinary or scale (scale is read as trinary; raw is not supported)");
  EXPECT_EQ(error_of("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegat: 1\n", "P2 1 1 255 0"),
            "m.yaml:4:1: error: unknown key 'negat' in the map file (expected image, resolution, origin, negate, "
            "occupied_thresh, free_thresh, mode)");
  EXPECT_EQ(error_of("image: [m.pgm\n", ""), "m.yaml:2:1: error: YAML: did not find expected ',' or ']' while parsing a flow sequence begun at line 1, column 8");
  // Several problems at once.
  std::string both = error_of("resolution: -1\norigin: [0, 0, 0]\n", "");
  EXPECT_NE(both.find("m.yaml:1:1: error: the map file has no 'image' (the PGM file)"), std::string::npos) << both;
  EXPECT_NE(both.find("m.yaml:1:13: error: 'resolution' should be positive (metres per cell)"), std::string::npos) << both;
}

TEST(Map, LoadsTheExampleFromItsDirectory) {
  OccupancyGrid g = load_occupancy_map(std::string(MIDAS_SOURCE_DIR) + "/examples/sam/map.yaml");
  EXPECT_EQ(g.width, 260);
  EXPECT_EQ(g.height, 180);
  EXPECT_NE(g.image.find("examples/sam/map.pgm"), std::string::npos);
  // The flat's south-west corner is (0, 0): half a metre of unknown space around it, then walls.
  EXPECT_TRUE(g.is_occupied(cell_at(g, {-0.2, -0.2})->col, cell_at(g, {-0.2, -0.2})->row));
  EXPECT_FALSE(g.is_occupied(cell_at(g, {1.0, 5.3})->col, cell_at(g, {1.0, 5.3})->row));
  try {
    load_occupancy_map(std::string(MIDAS_SOURCE_DIR) + "/tests/data/world/no-such-map.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-map.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace midas::world
