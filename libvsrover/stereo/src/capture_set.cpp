// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/capture_set.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "vsrover/config/yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/imageio/image_file.h"
#include "vsrover/report/files.h"

namespace vsr {
namespace fs = std::filesystem;
namespace {

// A distance: a positive number or .inf / inf (YAML's or plain).
double readDistance(const config::Node& n) {
  if (n.yaml().IsScalar()) {
    const std::string s = n.yaml().Scalar();
    if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "inf" || s == "+.inf" ||
        s == "infinity") {
      return std::numeric_limits<double>::infinity();
    }
  }
  const double v = n.as<double>();  // rejects NaN and -inf with the field name
  if (v <= 0.0) n.fail("must be a positive distance in metres (or .inf), got " + formatNumber(v));
  return v;
}

void checkInside(const CaptureTarget& t, Size size, const std::string& where) {
  if (t.pixel) {
    const Point2d p = *t.pixel;
    if (p.x < 0.0 || p.y < 0.0 || p.x > size.width - 1 || p.y > size.height - 1) {
      throw ConfigError(where + ": target '" + t.name + "' pixel (" + formatNumber(p.x) + ", " +
                        formatNumber(p.y) + ") is outside the " + toString(size) + " image");
    }
  }
  if (t.region) {
    const Rect& r = *t.region;
    if (r.empty() || !Rect{0, 0, size.width, size.height}.contains(r)) {
      throw ConfigError(where + ": target '" + t.name + "' region " + toString(r) +
                        " is empty or not inside the " + toString(size) + " image");
    }
  }
}

CaptureSet loadYaml(const fs::path& file) {
  const config::Node root = config::loadFile(file);
  if (!root.isMap()) root.fail("must be a map (a capture manifest)");
  root.allowOnly({"format", "description", "image_size", "camera", "targets"});
  const std::string format = root.child("format").as<std::string>();
  if (format != kCaptureFormat) {
    root.child("format").fail("must be '" + std::string(kCaptureFormat) + "', got '" + format +
                              "'");
  }
  CaptureSet set;
  set.manifest = file;
  root.read("description", set.description);
  const config::Node sizeNode = root.child("image_size");
  const std::vector<int> size = sizeNode.as<std::vector<int>>();
  if (size.size() != 2 || size[0] <= 0 || size[1] <= 0) {
    sizeNode.fail("must be [width, height] with positive values");
  }
  set.imageSize = Size{size[0], size[1]};
  if (root.has("camera")) {
    const config::Node c = root.child("camera");
    c.allowOnly({"baseline_m", "hfov_deg", "vfov_deg"});
    CaptureCamera cam;
    c.read("baseline_m", cam.baselineM);
    c.read("hfov_deg", cam.hfovDeg);
    c.read("vfov_deg", cam.vfovDeg);
    set.camera = cam;
  }
  const fs::path dir = file.parent_path();
  const config::Node targets = root.child("targets");
  std::set<std::string> names;
  for (const config::Node& t : targets.elements()) {
    if (!t.isMap()) t.fail("must be a map (name, left, right, pixel or region, distance_m)");
    t.allowOnly({"name", "left", "right", "pixel", "region", "distance_m"});
    CaptureTarget target;
    target.name = t.child("name").as<std::string>();
    if (target.name.empty()) t.child("name").fail("must not be empty");
    if (!names.insert(target.name).second) {
      t.child("name").fail("repeats the target name '" + target.name + "'");
    }
    target.left = dir / t.child("left").as<std::string>();
    target.right = dir / t.child("right").as<std::string>();
    if (t.has("pixel") == t.has("region")) {
      t.fail("needs exactly one of 'pixel' ([x, y]) or 'region' ([x, y, w, h])");
    }
    if (t.has("pixel")) {
      const std::vector<double> p = t.child("pixel").as<std::vector<double>>();
      if (p.size() != 2) t.child("pixel").fail("must be [x, y]");
      target.pixel = Point2d{p[0], p[1]};
    } else {
      const std::vector<int> r = t.child("region").as<std::vector<int>>();
      if (r.size() != 4) t.child("region").fail("must be [x, y, width, height]");
      target.region = Rect{r[0], r[1], r[2], r[3]};
    }
    target.distance = readDistance(t.child("distance_m"));
    checkInside(target, set.imageSize, t.where());
    set.targets.push_back(std::move(target));
  }
  if (set.targets.empty()) targets.fail("lists no targets");
  return set;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double csvNumber(const std::string& text, const std::string& where, const std::string& field,
                 bool distance) {
  if (distance && (text == "inf" || text == ".inf" || text == "infinity")) {
    return std::numeric_limits<double>::infinity();
  }
  const std::optional<double> parsed = parseFiniteNumber(text);
  if (!parsed) {
    throw ConfigError(where + ": field '" + field + "' must be a finite number" +
                      (distance ? " (or inf)" : "") + ", got '" + formatExcerpt(text) + "'");
  }
  const double v = *parsed;
  if (distance && v <= 0.0) {
    throw ConfigError(where + ": field 'distance_m' must be a positive distance, got '" + text +
                      "'");
  }
  return v;
}

CaptureSet loadCsv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw IoError("cannot read capture manifest '" + file.string() + "'");
  CaptureSet set;
  set.manifest = file;
  const fs::path dir = file.parent_path();
  std::string line;
  int lineNo = 0;
  bool header = false;
  const std::vector<std::string> expected{"name", "left", "right", "x", "y", "distance_m"};
  std::set<std::string> names;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string where = file.string() + ":" + std::to_string(lineNo);
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCsv(line);
    if (!header) {
      if (cells != expected) {
        std::string message = where;
        message += ": the header must be 'name,left,right,x,y,distance_m', got '";
        message += line;
        message += "'";
        throw ConfigError(message);
      }
      header = true;
      continue;
    }
    if (cells.size() != expected.size()) {
      throw ConfigError(where + ": expected 6 fields (name,left,right,x,y,distance_m), got " +
                        std::to_string(cells.size()));
    }
    for (std::size_t i = 0; i < 3; ++i) {
      if (cells[i].empty()) throw ConfigError(where + ": field '" + expected[i] + "' is empty");
    }
    CaptureTarget t;
    t.name = cells[0];
    if (!names.insert(t.name).second) {
      throw ConfigError(where + ": repeats the target name '" + t.name + "'");
    }
    t.left = dir / cells[1];
    t.right = dir / cells[2];
    t.pixel =
        Point2d{csvNumber(cells[3], where, "x", false), csvNumber(cells[4], where, "y", false)};
    t.distance = csvNumber(cells[5], where, "distance_m", true);
    set.targets.push_back(t);
  }
  if (!header) throw ConfigError(file.string() + ": empty manifest (no header line)");
  if (set.targets.empty()) throw ConfigError(file.string() + ": lists no targets");
  set.imageSize = imageio::readGrayImage(set.targets.front().left).size();
  for (const CaptureTarget& t : set.targets) checkInside(t, set.imageSize, file.string());
  return set;
}

std::string relativeTo(const fs::path& p, const fs::path& dir) {
  const fs::path rel = p.lexically_relative(dir);
  if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  return p.generic_string();
}

}  // namespace

CaptureSet loadCaptureSet(const fs::path& dirOrManifest) {
  std::error_code ec;
  if (!fs::exists(dirOrManifest, ec)) {
    throw IoError("capture set '" + dirOrManifest.string() + "' does not exist");
  }
  fs::path file = dirOrManifest;
  if (fs::is_directory(dirOrManifest, ec)) {
    file.clear();
    for (const char* n : {"manifest.yaml", "manifest.yml", "manifest.csv"}) {
      if (fs::is_regular_file(dirOrManifest / n, ec)) {
        file = dirOrManifest / n;
        break;
      }
    }
    if (file.empty()) {
      throw IoError("capture set folder '" + dirOrManifest.string() +
                    "' has no manifest.yaml, manifest.yml or manifest.csv");
    }
  }
  const std::string ext = file.extension().string();
  return ext == ".csv" ? loadCsv(file) : loadYaml(file);
}

void saveCaptureManifest(const CaptureSet& set) {
  const fs::path dir = set.manifest.parent_path();
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kCaptureFormat;
  out << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted << set.description;
  out << YAML::Key << "image_size" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << set.imageSize.width << set.imageSize.height << YAML::EndSeq;
  if (set.camera) {
    out << YAML::Key << "camera" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "baseline_m" << YAML::Value << set.camera->baselineM;
    out << YAML::Key << "hfov_deg" << YAML::Value << set.camera->hfovDeg;
    out << YAML::Key << "vfov_deg" << YAML::Value << set.camera->vfovDeg;
    out << YAML::EndMap;
  }
  out << YAML::Key << "targets" << YAML::Value << YAML::BeginSeq;
  for (const CaptureTarget& t : set.targets) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << t.name;
    out << YAML::Key << "left" << YAML::Value << relativeTo(t.left, dir);
    out << YAML::Key << "right" << YAML::Value << relativeTo(t.right, dir);
    if (t.pixel) {
      out << YAML::Key << "pixel" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.pixel->x
          << t.pixel->y << YAML::EndSeq;
    } else if (t.region) {
      out << YAML::Key << "region" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.region->x
          << t.region->y << t.region->width << t.region->height << YAML::EndSeq;
    }
    out << YAML::Key << "distance_m" << YAML::Value;
    if (std::isinf(t.distance)) {
      out << ".inf";
    } else {
      out << t.distance;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  report::writeTextFile(set.manifest, std::string(out.c_str()) + "\n");  // atomic
}

}  // namespace vsr
