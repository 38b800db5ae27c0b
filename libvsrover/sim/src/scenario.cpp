// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/scenario.h"

#include <cmath>
#include <string>
#include <vector>

#include "vsrover/config/yaml.h"
#include "vsrover/core/error.h"

namespace vsr::sim {
namespace {

using config::Node;

std::string num(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// Re-throws a range error as a ConfigError located at \p n.
template <class F>
void validated(const Node& n, F&& validate) {
  try {
    validate();
  } catch (const InvalidArgument& e) {
    throw ConfigError(n.where() + ": in '" + (n.path().empty() ? std::string("<root>") : n.path()) +
                      "': " + e.what());
  }
}

// A list of exactly `count` numbers.
std::vector<double> numbers(const Node& n, std::size_t count) {
  std::vector<double> v = n.as<std::vector<double>>();
  if (v.size() != count) {
    n.fail("must be a list of " + std::to_string(count) + " numbers, got " +
           std::to_string(v.size()));
  }
  return v;
}

void readPair(const Node& n, std::string_view key, double& a, double& b) {
  if (!n.has(key)) return;
  const std::vector<double> v = numbers(n.child(key), 2);
  a = v[0];
  b = v[1];
}

void readSeed(const Node& n, std::string_view key, std::uint64_t& seed) {
  if (!n.has(key)) return;
  const Node c = n.child(key);
  const int v = c.as<int>();
  if (v < 0) c.fail("must be >= 0, got " + std::to_string(v));
  seed = static_cast<std::uint64_t>(v);
}

void readTexture(const Node& n, TextureSpec& t, const DataPath& path) {
  n.allowOnly({"file", "procedural", "size", "mean", "contrast", "scale", "octaves", "seed",
               "seamless", "highpass"});
  if (!n.isMap()) n.fail("must be a map (e.g. {file: gravel.png} or {procedural: fbm})");
  if (n.has("file") && n.has("procedural")) n.fail("has both 'file' and 'procedural'");
  n.read("file", t.file);
  if (n.has("procedural")) {
    t.file.clear();
    n.read("procedural", t.procedural);
  }
  n.read("size", t.size);
  n.read("mean", t.mean);
  n.read("contrast", t.contrast);
  n.read("scale", t.scale);
  n.read("octaves", t.octaves);
  readSeed(n, "seed", t.seed);
  n.read("seamless", t.seamless);
  n.read("highpass", t.highpass);
  validated(n, [&] { t.validate(); });
  if (!t.file.empty()) {
    try {
      (void)path.find(t.file);
    } catch (const IoError& e) {
      n.child("file").fail(std::string("names a texture that cannot be found: ") + e.what());
    }
  }
}

void readMaterial(const Node& n, Material& m, const DataPath& path, bool ground, WorldSpec* world) {
  if (ground) {
    n.allowOnly({"texture", "texel_m", "albedo", "albedo_variation", "albedo_wavelength"});
    n.read("albedo_variation", world->albedoVariation);
    n.read("albedo_wavelength", world->albedoWavelength);
  } else {
    n.allowOnly({"texture", "texel_m", "albedo"});
  }
  if (n.has("texture")) readTexture(n.child("texture"), m.texture, path);
  n.read("texel_m", m.texelSize);
  n.read("albedo", m.albedo);
  validated(n, [&] { m.validate(); });
}

void readTerrain(const Node& n, TerrainOptions& t) {
  n.allowOnly({"origin", "size", "spacing", "rolling", "ramps", "rocks", "random_rocks"});
  readPair(n, "origin", t.originX, t.originY);
  readPair(n, "size", t.sizeX, t.sizeY);
  n.read("spacing", t.spacing);
  if (n.has("rolling")) {
    for (const Node& e : n.child("rolling").elements()) {
      e.allowOnly({"amplitude", "wavelength"});
      TerrainComponent c;
      c.type = TerrainComponent::Type::kRolling;
      e.read("amplitude", c.amplitude);
      e.read("wavelength", c.wavelength);
      validated(e, [&] { c.validate(); });
      t.components.push_back(c);
    }
  }
  if (n.has("ramps")) {
    for (const Node& e : n.child("ramps").elements()) {
      e.allowOnly({"angle_deg", "direction_deg", "start", "length", "blend"});
      TerrainComponent c;
      c.type = TerrainComponent::Type::kRamp;
      e.read("angle_deg", c.angleDeg);
      e.read("direction_deg", c.directionDeg);
      e.read("start", c.start);
      e.read("length", c.length);
      e.read("blend", c.blend);
      validated(e, [&] { c.validate(); });
      t.components.push_back(c);
    }
  }
  if (n.has("rocks")) {
    for (const Node& e : n.child("rocks").elements()) {
      e.allowOnly({"x", "y", "height", "radius"});
      Rock r;
      r.x = e.child("x").as<double>();
      r.y = e.child("y").as<double>();
      e.read("height", r.height);
      e.read("radius", r.radius);
      if (!(r.height > 0.0 && r.radius > 0.0)) e.fail("height and radius must be > 0");
      t.rocks.push_back(r);
    }
  }
  if (n.has("random_rocks")) {
    const Node r = n.child("random_rocks");
    r.allowOnly({"density", "height", "radius", "keep_clear"});
    RandomRocks& rr = t.randomRocks;
    r.read("density", rr.density);
    readPair(r, "height", rr.minHeight, rr.maxHeight);
    readPair(r, "radius", rr.minRadius, rr.maxRadius);
    if (r.has("keep_clear")) {
      for (const Node& e : r.child("keep_clear").elements()) {
        e.allowOnly({"x", "y", "radius"});
        ClearDisc d;
        e.read("x", d.x);
        e.read("y", d.y);
        e.read("radius", d.radius);
        rr.keepClear.push_back(d);
      }
    }
    validated(r, [&] { rr.validate(); });
  }
  validated(n, [&] { t.validate(); });
}

void readFeature(const Node& n, FeatureSpec& f, const DataPath& path) {
  n.allowOnly({"name", "shape", "position", "z", "yaw_deg", "tilt_deg", "size", "relief",
               "relief_scale", "texture", "texel_m", "albedo", "distractor"});
  f.name = n.child("name").as<std::string>();
  const Node shape = n.child("shape");
  const std::string s = shape.as<std::string>();
  if (s == "patch") {
    f.shape = FeatureSpec::Shape::kPatch;
  } else if (s == "box") {
    f.shape = FeatureSpec::Shape::kBox;
  } else if (s == "dome") {
    f.shape = FeatureSpec::Shape::kDome;
  } else {
    shape.fail("must be one of patch, box, dome, got '" + s + "'");
  }
  const std::vector<double> pos = numbers(n.child("position"), 2);
  f.x = pos[0];
  f.y = pos[1];
  n.read("z", f.z);
  n.read("yaw_deg", f.yawDeg);
  n.read("tilt_deg", f.tiltDeg);
  if (f.shape == FeatureSpec::Shape::kPatch) {
    const std::vector<double> size = numbers(n.child("size"), 2);  // width, height
    f.width = size[0];
    f.height = size[1];
  } else {
    const std::vector<double> size = numbers(n.child("size"), 3);  // depth, width, height
    f.depth = size[0];
    f.width = size[1];
    f.height = size[2];
  }
  n.read("relief", f.relief);
  n.read("relief_scale", f.reliefScale);
  if (n.has("texture")) readTexture(n.child("texture"), f.texture, path);
  n.read("texel_m", f.texelSize);
  n.read("albedo", f.albedo);
  n.read("distractor", f.distractor);
  validated(n, [&] { f.validate(); });
}

void readRover(const Node& n, SimulatorOptions& o) {
  n.allowOnly({"start", "max_speed", "max_turn_rate", "max_wheel_speed", "max_accel",
               "max_turn_accel", "latency_s", "turn_slip", "track", "axle_spacing",
               "wheel_radius"});
  if (n.has("start")) {
    const Node s = n.child("start");
    s.allowOnly({"x", "y", "yaw_deg"});
    s.read("x", o.start.x);
    s.read("y", o.start.y);
    s.read("yaw_deg", o.start.yawDeg);
  }
  DriveOptions& d = o.drive;
  n.read("max_speed", d.maxSpeed);
  n.read("max_turn_rate", d.maxTurnRate);
  n.read("max_wheel_speed", d.maxWheelSpeed);
  n.read("max_accel", d.maxAccel);
  n.read("max_turn_accel", d.maxTurnAccel);
  n.read("latency_s", d.latency);
  n.read("turn_slip", d.turnSlip);
  n.read("track", d.track);
  n.read("axle_spacing", d.axleSpacing);
  n.read("wheel_radius", d.wheelRadius);
  validated(n, [&] { d.validate(); });
}

void readHead(const Node& n, SimulatorOptions& o) {
  n.allowOnly({"pan_deg", "tilt_deg", "fixate_target", "mast", "pan_range_deg", "tilt_range_deg",
               "max_rate_deg_s", "resolution_arcmin", "latency_s"});
  n.read("pan_deg", o.start.panDeg);
  n.read("tilt_deg", o.start.tiltDeg);
  n.read("fixate_target", o.start.fixateTarget);
  PanTiltOptions& h = o.head;
  if (n.has("mast")) {
    const std::vector<double> m = numbers(n.child("mast"), 3);
    h.mastX = m[0];
    h.mastY = m[1];
    h.mastZ = m[2];
  }
  readPair(n, "pan_range_deg", h.panMinDeg, h.panMaxDeg);
  readPair(n, "tilt_range_deg", h.tiltMinDeg, h.tiltMaxDeg);
  n.read("max_rate_deg_s", h.maxRateDegS);
  n.read("resolution_arcmin", h.resolutionArcmin);
  n.read("latency_s", h.latency);
  validated(n, [&] { h.validate(); });
}

void readCameras(const Node& n, StereoOptions& c) {
  n.allowOnly({"width", "height", "hfov_deg", "vfov_deg", "baseline", "forward_offset", "up_offset",
               "noise_sigma", "right_roll_deg", "right_vertical_deg"});
  n.read("width", c.width);
  n.read("height", c.height);
  n.read("hfov_deg", c.hfovDeg);
  n.read("vfov_deg", c.vfovDeg);
  n.read("baseline", c.baseline);
  n.read("forward_offset", c.forwardOffset);
  n.read("up_offset", c.upOffset);
  n.read("noise_sigma", c.noiseSigma);
  n.read("right_roll_deg", c.rightRollDeg);
  n.read("right_vertical_deg", c.rightVerticalDeg);
  validated(n, [&] { c.validate(); });
}

void readLighting(const Node& n, LightingOptions& l) {
  n.allowOnly({"gain", "offset", "gain_drift_per_min", "offset_drift_per_min", "gain_jitter",
               "right_gain", "right_offset"});
  n.read("gain", l.gain);
  n.read("offset", l.offset);
  n.read("gain_drift_per_min", l.gainDriftPerMin);
  n.read("offset_drift_per_min", l.offsetDriftPerMin);
  n.read("gain_jitter", l.gainJitter);
  n.read("right_gain", l.rightGain);
  n.read("right_offset", l.rightOffset);
  validated(n, [&] { l.validate(); });
}

void readLight(const Node& n, SceneLight& l) {
  n.allowOnly({"sun_azimuth_deg", "sun_elevation_deg", "ambient", "sky_horizon", "sky_zenith"});
  n.read("sun_azimuth_deg", l.sunAzimuthDeg);
  n.read("sun_elevation_deg", l.sunElevationDeg);
  n.read("ambient", l.ambient);
  n.read("sky_horizon", l.skyHorizon);
  n.read("sky_zenith", l.skyZenith);
  validated(n, [&] { l.validate(); });
}

void readRender(const Node& n, RenderOptions& r) {
  n.allowOnly({"filter", "trilinear_band", "lod_bias", "max_anisotropy", "near_clip",
               "terrain_cell_ratio", "terrain_error_px", "rock_min_px", "kernel"});
  if (n.has("filter")) {
    const Node f = n.child("filter");
    const std::string s = f.as<std::string>();
    if (s == "trilinear") {
      r.filter = RenderOptions::Filter::kTrilinear;
    } else if (s == "bilinear") {
      r.filter = RenderOptions::Filter::kBilinear;
    } else if (s == "nearest") {
      r.filter = RenderOptions::Filter::kNearest;
    } else {
      f.fail("must be one of trilinear, bilinear, nearest, got '" + s + "'");
    }
  }
  if (n.has("kernel")) {
    const Node k = n.child("kernel");
    const std::string s = k.as<std::string>();
    if (s == "auto") {
      r.kernel = RasterKernel::kAuto;
    } else if (s == "scalar") {
      r.kernel = RasterKernel::kScalar;
    } else if (s == "avx2") {
      r.kernel = RasterKernel::kAvx2;
    } else if (s == "avx512") {
      r.kernel = RasterKernel::kAvx512;
    } else {
      k.fail("must be one of auto, scalar, avx2, avx512, got '" + s + "'");
    }
  }
  n.read("trilinear_band", r.trilinearBand);
  n.read("lod_bias", r.lodBias);
  n.read("max_anisotropy", r.maxAnisotropy);
  n.read("near_clip", r.nearClip);
  n.read("terrain_cell_ratio", r.terrainCellRatio);
  n.read("terrain_error_px", r.terrainErrorPixels);
  n.read("rock_min_px", r.rockMinPixels);
  validated(n, [&] { r.validate(); });
}

void readRoute(const Node& n, RouteSpec& r) {
  n.allowOnly({"speed", "stop_distance", "control_rate_hz", "max_time_s", "pan_offset_deg"});
  n.read("speed", r.speed);
  n.read("stop_distance", r.stopDistance);
  n.read("control_rate_hz", r.controlRate);
  n.read("max_time_s", r.maxTime);
  n.read("pan_offset_deg", r.panOffsetDeg);
  validated(n, [&] { r.validate(); });
}

Scenario parseNode(const Node& root, const std::filesystem::path& baseDir) {
  root.allowOnly({"name", "description", "paper", "seed", "terrain", "ground", "rock_material",
                  "light", "features", "target", "rover", "head", "cameras", "lighting", "render",
                  "route"});
  if (!root.isMap()) root.fail("must be a map of scenario sections");
  Scenario s;
  s.dataPath = DataPath::standard(baseDir);
  s.name = root.child("name").as<std::string>();
  if (s.name.empty()) root.child("name").fail("must not be empty");
  root.read("description", s.description);
  root.read("paper", s.paper);
  readSeed(root, "seed", s.seed);
  if (root.has("terrain")) readTerrain(root.child("terrain"), s.world.terrain);
  if (root.has("ground"))
    readMaterial(root.child("ground"), s.world.ground, s.dataPath, true, &s.world);
  if (root.has("rock_material")) {
    readMaterial(root.child("rock_material"), s.world.rock, s.dataPath, false, nullptr);
  }
  if (root.has("light")) readLight(root.child("light"), s.world.light);
  if (root.has("features")) {
    for (const Node& e : root.child("features").elements()) {
      FeatureSpec f;
      readFeature(e, f, s.dataPath);
      for (const FeatureSpec& g : s.world.features) {
        if (g.name == f.name) e.child("name").fail("'" + f.name + "' is used by two features");
      }
      s.world.features.push_back(f);
    }
  }
  const Node target = root.child("target");
  target.allowOnly({"feature", "point"});
  s.target.feature = target.child("feature").as<std::string>();
  bool found = false;
  for (const FeatureSpec& f : s.world.features) found = found || f.name == s.target.feature;
  if (!found)
    target.child("feature").fail("names no feature of this scenario: '" + s.target.feature + "'");
  if (target.has("point")) {
    const std::vector<double> p = numbers(target.child("point"), 2);
    s.target.y = p[0];
    s.target.z = p[1];
  }
  if (root.has("rover")) readRover(root.child("rover"), s.sim);
  if (root.has("head")) readHead(root.child("head"), s.sim);
  if (root.has("cameras")) readCameras(root.child("cameras"), s.sim.cameras);
  if (root.has("lighting")) readLighting(root.child("lighting"), s.sim.lighting);
  if (root.has("render")) readRender(root.child("render"), s.sim.render);
  if (root.has("route")) readRoute(root.child("route"), s.route);
  validated(root, [&] { s.validate(); });
  return s;
}

}  // namespace

void RouteSpec::validate() const {
  if (!(speed > 0.0 && speed <= 10.0))
    throw InvalidArgument("route speed " + num(speed) + " m/s must be in (0, 10]");
  if (!(stopDistance >= 0.0))
    throw InvalidArgument("route stop_distance " + num(stopDistance) + " m must be >= 0");
  if (!(controlRate >= 0.1 && controlRate <= 100.0)) {
    throw InvalidArgument("route control_rate_hz " + num(controlRate) + " must be in [0.1, 100]");
  }
  if (!(maxTime > 0.0 && maxTime <= 1e6))
    throw InvalidArgument("route max_time_s " + num(maxTime) + " must be in (0, 1e6]");
  if (!(std::abs(panOffsetDeg) <= 80.0)) {
    throw InvalidArgument("route pan_offset_deg " + num(panOffsetDeg) + " must be in [-80, 80]");
  }
}

void Scenario::validate() const {
  if (name.empty()) throw InvalidArgument("scenario name must not be empty");
  world.validate();
  sim.validate();
  route.validate();
  bool found = false;
  for (const FeatureSpec& f : world.features) found = found || f.name == target.feature;
  if (!found)
    throw InvalidArgument("target feature '" + target.feature +
                          "' is not a feature of the scenario");
}

Scenario loadScenario(const std::filesystem::path& file) {
  const Node root = config::loadFile(file);
  Scenario s = parseNode(root, file.parent_path());
  s.file = file;
  return s;
}

Scenario parseScenario(const std::string& text, const std::string& source,
                       const std::filesystem::path& baseDir) {
  return parseNode(config::parse(text, source), baseDir);
}

}  // namespace vsr::sim
