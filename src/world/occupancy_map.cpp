#include "world/occupancy_map.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <set>


#include "common/files.hpp"
#include "common/yaml_reader.hpp"

namespace midas::world {
namespace {

// Larger images are refused rather than allocated: a flat at 5 cm per cell is a few hundred
// cells a side, and a corrupt header must not ask for gigabytes.
constexpr long long kMaxCells = 1LL << 26;

[[noreturn]] void pgm_error(const std::string& file, const std::string& message) {
  throw InputError(Diagnostic{SourceLocation{file, 0, 0}, "PGM: " + message});
}

bool is_space(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// Reads the header's numbers: whitespace and '#' comments between them, as netpbm allows.
class PgmHeader {
 public:
  PgmHeader(std::string_view bytes, const std::string& file) : b_(bytes), file_(file) {}

  long long number(const char* what) {
    skip();
    if (pos_ >= b_.size()) pgm_error(file_, std::string("the header ends before the ") + what + " (byte " + std::to_string(pos_) + ")");
    if (b_[pos_] < '0' || b_[pos_] > '9')
      pgm_error(file_, std::string("expected the ") + what + " at byte " + std::to_string(pos_) + ", found '" +
                           printable(b_[pos_]) + "'");
    long long v = 0;
    while (pos_ < b_.size() && b_[pos_] >= '0' && b_[pos_] <= '9') {
      v = v * 10 + (b_[pos_] - '0');
      if (v > 1'000'000'000) pgm_error(file_, std::string("the ") + what + " is too large");
      ++pos_;
    }
    return v;
  }
  void skip() {
    while (pos_ < b_.size()) {
      if (is_space(static_cast<unsigned char>(b_[pos_]))) {
        ++pos_;
      } else if (b_[pos_] == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }
  std::size_t& pos() { return pos_; }
  static std::string printable(char c) {
    unsigned char u = static_cast<unsigned char>(c);
    if (u >= 32 && u < 127) return std::string(1, c);
    static const char* hex = "0123456789abcdef";
    return std::string("\\x") + hex[u >> 4] + hex[u & 15];
  }

 private:
  std::string_view b_;
  const std::string& file_;
  std::size_t pos_ = 2;
};

struct MapYaml {
  std::string image;
  double resolution = 0;
  Pose2 origin;
  MapThresholds thresholds;
};

MapYaml read_map_yaml(std::string_view text, const std::string& file) {
  YamlReader yaml(text, file);  // the YAML helper: a syntax error throws here
  const yaml::Node& root = yaml.root();
  auto report = [&](const yaml::Node& n, std::string m) { yaml.report(n, std::move(m)); };
  if (!root.is_map()) yaml.fail(yaml.at(root), "a map file is a YAML mapping (image, resolution, origin, ...)");
  yaml.keys(root, {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"}, "the map file");
  auto number = [&](const yaml::Node& n, const char* field, double& out) {
    if (!n.is_scalar()) {
      report(n, std::string("'") + field + "' should be a number");
      return false;
    }
    std::optional<double> v = n.number();
    if (!v) {
      report(n, std::string("'") + field + "' should be a number, not '" + n.scalar() + "'");
      return false;
    }
    out = *v;
    if (!std::isfinite(out)) {
      report(n, std::string("'") + field + "' should be a finite number");
      return false;
    }
    return true;
  };
  MapYaml m;
  if (const yaml::Node& n = root["image"]) {
    if (!n.is_scalar() || n.scalar().empty()) report(n, "'image' should name the PGM file");
    else m.image = n.scalar();
  } else {
    yaml.report(SourceLocation{file, 1, 1}, "the map file has no 'image' (the PGM file)");
  }
  if (const yaml::Node& n = root["resolution"]) {
    if (number(n, "resolution", m.resolution) && !(m.resolution > 0)) report(n, "'resolution' should be positive (metres per cell)");
  } else {
    yaml.report(SourceLocation{file, 1, 1}, "the map file has no 'resolution' (metres per cell)");
  }
  if (const yaml::Node& n = root["origin"]) {
    if (!n.is_sequence() || n.size() != 3) {
      report(n, "'origin' should be [x, y, yaw]");
    } else {
      number(n[0], "origin", m.origin.at.x);
      number(n[1], "origin", m.origin.at.y);
      number(n[2], "origin", m.origin.theta);
    }
  } else {
    yaml.report(SourceLocation{file, 1, 1}, "the map file has no 'origin' ([x, y, yaw] of the lower-left cell)");
  }
  if (const yaml::Node& n = root["negate"]) {
    double v = 0;
    if (n.is_scalar() && (n.scalar() == "true" || n.scalar() == "false")) m.thresholds.negate = n.scalar() == "true";
    else if (number(n, "negate", v)) {
      if (v != 0 && v != 1) report(n, "'negate' should be 0 or 1");
      m.thresholds.negate = v == 1;
    }
  }
  if (const yaml::Node& n = root["occupied_thresh"]) number(n, "occupied_thresh", m.thresholds.occupied);
  if (const yaml::Node& n = root["free_thresh"]) number(n, "free_thresh", m.thresholds.free);
  if (root["occupied_thresh"] || root["free_thresh"]) {
    if (m.thresholds.free < 0 || m.thresholds.occupied > 1 || m.thresholds.free > m.thresholds.occupied)
      report(root["free_thresh"] ? root["free_thresh"] : root["occupied_thresh"],
             "the thresholds should satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  }
  if (const yaml::Node& n = root["mode"]) {
    // scale differs from trinary only in the costs of cells between the thresholds, which the
    // base treats as blocked either way; raw has no thresholds at all.
    if (!n.is_scalar() || (n.scalar() != "trinary" && n.scalar() != "scale"))
      report(n, "'mode' should be trinary or scale (scale is read as trinary; raw is not supported)");
  }
  yaml.finish();
  return m;
}

OccupancyGrid make_grid(const MapYaml& m, std::string_view pgm_bytes, const std::string& pgm_file) {
  PgmImage image = read_pgm(pgm_bytes, pgm_file);
  OccupancyGrid g;
  g.image = pgm_file;
  g.resolution_m = m.resolution;
  g.origin = m.origin;
  g.width = image.width;
  g.height = image.height;
  g.occupied = blocked_cells(image, m.thresholds);
  return g;
}

}  // namespace

PgmImage read_pgm(std::string_view b, const std::string& file) {
  if (b.size() < 2 || b[0] != 'P' || (b[1] != '5' && b[1] != '2'))
    pgm_error(file, "bad magic number (expected P5 or P2, a greyscale netpbm image)");
  bool binary = b[1] == '5';
  PgmHeader h(b, file);
  PgmImage img;
  long long w = h.number("width"), hh = h.number("height"), maxval = h.number("maximum grey value");
  if (w <= 0 || hh <= 0) pgm_error(file, "the image is empty (" + std::to_string(w) + " x " + std::to_string(hh) + ")");
  if (w * hh > kMaxCells) pgm_error(file, "the image is too large (" + std::to_string(w) + " x " + std::to_string(hh) + " pixels)");
  if (maxval < 1 || maxval > 65535) pgm_error(file, "the maximum grey value " + std::to_string(maxval) + " is not in 1..65535");
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(hh);
  img.maxval = static_cast<int>(maxval);
  std::size_t n = static_cast<std::size_t>(w * hh);
  std::size_t& pos = h.pos();
  if (binary) {
    if (pos >= b.size() || !is_space(static_cast<unsigned char>(b[pos])))
      pgm_error(file, "expected one whitespace byte after the header at byte " + std::to_string(pos));
    ++pos;
    std::size_t bytes_per = maxval > 255 ? 2 : 1;
    std::size_t need = n * bytes_per;
    if (b.size() - pos < need)
      pgm_error(file, "truncated data at byte " + std::to_string(b.size()) + ": " + std::to_string(w) + " x " +
                          std::to_string(hh) + " pixels need " + std::to_string(need) + " bytes after the header, found " +
                          std::to_string(b.size() - pos));
    img.pixels.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      int v = static_cast<unsigned char>(b[pos + i * bytes_per]);
      if (bytes_per == 2) v = v * 256 + static_cast<unsigned char>(b[pos + i * 2 + 1]);
      if (v > maxval) pgm_error(file, "pixel " + std::to_string(i) + " (byte " + std::to_string(pos + i * bytes_per) +
                                          ") is above the maximum grey value");
      img.pixels[i] = v;
    }
  } else {
    // Each ASCII pixel takes a digit and a separator: a short file is refused before allocating.
    if ((b.size() - pos) / 2 + 1 < n) {
      std::size_t found = 0;
      for (std::size_t i = 0; i < n; ++i) {
        h.skip();
        if (pos >= b.size()) break;
        h.number("pixel value");
        ++found;
      }
      pgm_error(file, "truncated data at byte " + std::to_string(pos) + ": found " + std::to_string(found) + " of " +
                          std::to_string(n) + " pixels");
    }
    img.pixels.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      h.skip();
      if (pos >= b.size())
        pgm_error(file, "truncated data at byte " + std::to_string(pos) + ": found " + std::to_string(i) + " of " +
                            std::to_string(n) + " pixels");
      std::size_t start = pos;
      long long v = h.number("pixel value");
      if (v > maxval) pgm_error(file, "pixel " + std::to_string(i) + " (byte " + std::to_string(start) + ") is above the maximum grey value");
      img.pixels[i] = static_cast<int>(v);
    }
  }
  return img;
}

std::vector<std::uint8_t> blocked_cells(const PgmImage& image, const MapThresholds& t) {
  std::vector<std::uint8_t> out(image.pixels.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    double v = static_cast<double>(image.pixels[i]) / image.maxval;
    double p = t.negate ? v : 1.0 - v;
    out[i] = p < t.free ? 0 : 1;  // occupied or unknown: the base keeps out
  }
  return out;
}

OccupancyGrid read_occupancy_map(std::string_view yaml_text, const std::string& yaml_file, std::string_view pgm_bytes,
                                 const std::string& pgm_file) {
  return make_grid(read_map_yaml(yaml_text, yaml_file), pgm_bytes, pgm_file);
}

OccupancyGrid load_occupancy_map(const std::string& path) {
  std::string text = read_file(path);
  MapYaml m = read_map_yaml(text, path);
  std::filesystem::path image(m.image);
  if (image.is_relative()) image = std::filesystem::path(path).parent_path() / image;
  std::string pgm_path = image.lexically_normal().string();
  std::string bytes = read_file(pgm_path);
  return make_grid(m, bytes, pgm_path);
}

Point2 to_grid(const OccupancyGrid& map, Point2 p) {
  double dx = p.x - map.origin.at.x, dy = p.y - map.origin.at.y;
  double c = std::cos(map.origin.theta), s = std::sin(map.origin.theta);
  double u = c * dx + s * dy, v = -s * dx + c * dy;
  return Point2{u / map.resolution_m, map.height - v / map.resolution_m};
}

std::optional<Cell> cell_at(const OccupancyGrid& map, Point2 p) {
  Point2 g = to_grid(map, p);
  if (!(g.x >= 0 && g.y >= 0 && g.x < map.width && g.y < map.height)) return std::nullopt;
  return Cell{static_cast<int>(g.x), static_cast<int>(g.y)};
}

Point2 cell_centre(const OccupancyGrid& map, Cell cell) {
  double u = (cell.col + 0.5) * map.resolution_m, v = (map.height - cell.row - 0.5) * map.resolution_m;
  double c = std::cos(map.origin.theta), s = std::sin(map.origin.theta);
  return Point2{map.origin.at.x + c * u - s * v, map.origin.at.y + s * u + c * v};
}

bool inside(const Polygon& area, Point2 p) {
  bool in = false;
  const auto& v = area.vertices;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y) && p.x < (v[j].x - v[i].x) * (p.y - v[i].y) / (v[j].y - v[i].y) + v[i].x)
      in = !in;
  }
  return in;
}

std::vector<std::size_t> cells_inside(const OccupancyGrid& map, const Polygon& area) {
  std::vector<std::size_t> out;
  if (area.vertices.size() < 3 || map.width <= 0 || map.height <= 0) return out;
  double lo_c = std::numeric_limits<double>::max(), hi_c = std::numeric_limits<double>::lowest();
  double lo_r = lo_c, hi_r = hi_c;
  for (Point2 v : area.vertices) {
    Point2 g = to_grid(map, v);
    lo_c = std::min(lo_c, g.x), hi_c = std::max(hi_c, g.x);
    lo_r = std::min(lo_r, g.y), hi_r = std::max(hi_r, g.y);
  }
  auto clamp_to = [](double v, int n) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(n - 1))); };
  int c0 = clamp_to(std::floor(lo_c), map.width), c1 = clamp_to(std::ceil(hi_c), map.width);
  int r0 = clamp_to(std::floor(lo_r), map.height), r1 = clamp_to(std::ceil(hi_r), map.height);
  if (hi_c < 0 || hi_r < 0 || lo_c > map.width || lo_r > map.height) return out;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c)
      if (inside(area, cell_centre(map, Cell{c, r}))) out.push_back(static_cast<std::size_t>(r) * map.width + c);
  return out;
}

}  // namespace midas::world
