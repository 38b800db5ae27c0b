// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/scenario.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "vsrover/config/fields.h"
#include "vsrover/config/yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::sim {
namespace {

using config::Node;

using config::custom;
using config::field;
using config::Fields;
using config::listOf;
using config::oneOf;
using config::required;
using config::section;
using config::spread;

// A seed: an integer >= 0 (only read).
struct SeedCodec {
  void read(const Node& n, std::uint64_t& seed) const {
    const int v = n.as<int>();
    if (v < 0) n.fail("must be >= 0, got " + std::to_string(v));
    seed = static_cast<std::uint64_t>(v);
  }
};

const Fields<TextureSpec>& textureFields() {
  static const Fields<TextureSpec> table{
      field("file", &TextureSpec::file),
      custom<TextureSpec>("procedural",
                          [](const Node& n, TextureSpec& t) {
                            t.file.clear();
                            t.procedural = n.as<std::string>();
                          }),
      field("size", &TextureSpec::size),
      field("mean", &TextureSpec::mean),
      field("contrast", &TextureSpec::contrast),
      field("scale", &TextureSpec::scale),
      field("octaves", &TextureSpec::octaves),
      field("seed", &TextureSpec::seed, SeedCodec{}),
      field("seamless", &TextureSpec::seamless),
      field("highpass", &TextureSpec::highpass),
  };
  return table;
}

// A texture is a file or a procedural texture, never neither (an empty section) nor both. Whether
// the file exists is checked once the scenario's data path is known (checkTextures).
struct TextureCodec {
  void read(const Node& n, TextureSpec& t) const {
    if (n.isNull()) n.fail("must be a map (e.g. {file: gravel.png} or {procedural: fbm})");
    if (n.has("file") && n.has("procedural")) n.fail("has both 'file' and 'procedural'");
    textureFields().read(n, t);
  }
};

const Fields<Material>& materialFields() {
  static const Fields<Material> table{
      field("texture", &Material::texture, TextureCodec{}),
      field("texel_m", &Material::texelSize),
      field("albedo", &Material::albedo),
  };
  return table;
}

// The `ground` section: the ground material and the world's slow albedo variation.
const Fields<WorldSpec>& groundFields() {
  static const Fields<WorldSpec> table =
      materialFields().at(&WorldSpec::ground) +
      Fields<WorldSpec>({field("albedo_variation", &WorldSpec::albedoVariation),
                         field("albedo_wavelength", &WorldSpec::albedoWavelength)},
                        nullptr);
  return table;
}

const Fields<TerrainComponent>& rollingFields() {
  static const Fields<TerrainComponent> table{
      field("amplitude", &TerrainComponent::amplitude),
      field("wavelength", &TerrainComponent::wavelength),
  };
  return table;
}

const Fields<TerrainComponent>& rampFields() {
  static const Fields<TerrainComponent> table{
      field("angle_deg", &TerrainComponent::angleDeg),
      field("direction_deg", &TerrainComponent::directionDeg),
      field("start", &TerrainComponent::start),
      field("length", &TerrainComponent::length),
      field("blend", &TerrainComponent::blend),
  };
  return table;
}

// Rolling terms and ramps are listed apart but summed in one list of components.
std::function<void(const Node&, TerrainOptions&)> components(
    TerrainComponent::Type type, const Fields<TerrainComponent>& table) {
  return [type, &table](const Node& n, TerrainOptions& t) {
    for (const Node& e : n.elements()) {
      TerrainComponent c;
      c.type = type;
      table.read(e, c);
      t.components.push_back(c);
    }
  };
}

const Fields<Rock>& rockFields() {
  static const Fields<Rock> table{
      required(field("x", &Rock::x)),
      required(field("y", &Rock::y)),
      field("height", &Rock::height),
      field("radius", &Rock::radius),
  };
  return table;
}

struct RockCodec {
  void read(const Node& n, Rock& r) const {
    rockFields().read(n, r);
    if (!(r.height > 0.0 && r.radius > 0.0)) n.fail("height and radius must be > 0");
  }
};

const Fields<TerrainOptions>& terrainFields() {
  static const Fields<TerrainOptions> table{
      spread("origin", "[x, y]", &TerrainOptions::originX, &TerrainOptions::originY),
      spread("size", "[x, y]", &TerrainOptions::sizeX, &TerrainOptions::sizeY),
      field("spacing", &TerrainOptions::spacing),
      custom<TerrainOptions>("rolling",
                             components(TerrainComponent::Type::kRolling, rollingFields())),
      custom<TerrainOptions>("ramps", components(TerrainComponent::Type::kRamp, rampFields())),
      field("rocks", &TerrainOptions::rocks, listOf(RockCodec{})),
      field("random_rocks", &TerrainOptions::randomRocks,
            Fields<RandomRocks>{
                field("density", &RandomRocks::density),
                spread("height", "[min, max]", &RandomRocks::minHeight, &RandomRocks::maxHeight),
                spread("radius", "[min, max]", &RandomRocks::minRadius, &RandomRocks::maxRadius),
                field("keep_clear", &RandomRocks::keepClear,
                      listOf(Fields<ClearDisc>{
                          field("x", &ClearDisc::x),
                          field("y", &ClearDisc::y),
                          field("radius", &ClearDisc::radius),
                      })),
            }),
  };
  return table;
}

// A patch is [width, height]; a box or dome [depth, width, height].
void readFeatureSize(const Node& n, FeatureSpec& f) {
  if (f.shape == FeatureSpec::Shape::kPatch) {
    const std::vector<double> size = config::fixedList<double>(n, 2, "[width, height]");
    f.width = size[0];
    f.height = size[1];
  } else {
    const std::vector<double> size = config::fixedList<double>(n, 3, "[depth, width, height]");
    f.depth = size[0];
    f.width = size[1];
    f.height = size[2];
  }
}

const Fields<FeatureSpec>& featureFields() {
  using Shape = FeatureSpec::Shape;
  static const Fields<FeatureSpec> table{
      required(field("name", &FeatureSpec::name)),
      required(field(
          "shape", &FeatureSpec::shape,
          oneOf<Shape>({{"patch", Shape::kPatch}, {"box", Shape::kBox}, {"dome", Shape::kDome}}))),
      required(spread("position", "[x, y]", &FeatureSpec::x, &FeatureSpec::y)),
      field("z", &FeatureSpec::z),
      field("yaw_deg", &FeatureSpec::yawDeg),
      field("tilt_deg", &FeatureSpec::tiltDeg),
      required(custom<FeatureSpec>("size", readFeatureSize)),  // after shape
      field("relief", &FeatureSpec::relief),
      field("relief_scale", &FeatureSpec::reliefScale),
      field("texture", &FeatureSpec::texture, TextureCodec{}),
      field("texel_m", &FeatureSpec::texelSize),
      field("albedo", &FeatureSpec::albedo),
      field("distractor", &FeatureSpec::distractor),
  };
  return table;
}

void readFeatures(const Node& n, WorldSpec& w) {
  for (const Node& e : n.elements()) {
    FeatureSpec f;
    featureFields().read(e, f);
    for (const FeatureSpec& g : w.features) {
      if (g.name == f.name) e.child("name").fail("'" + f.name + "' is used by two features");
    }
    w.features.push_back(f);
  }
}

const Fields<WorldSpec>& worldFields() {
  static const Fields<WorldSpec> table(
      {
          field("terrain", &WorldSpec::terrain, terrainFields()),
          section("ground", groundFields()),
          field("rock_material", &WorldSpec::rock, materialFields()),
          field("light", &WorldSpec::light,
                Fields<SceneLight>{
                    field("sun_azimuth_deg", &SceneLight::sunAzimuthDeg),
                    field("sun_elevation_deg", &SceneLight::sunElevationDeg),
                    field("ambient", &SceneLight::ambient),
                    field("sky_horizon", &SceneLight::skyHorizon),
                    field("sky_zenith", &SceneLight::skyZenith),
                }),
          custom<WorldSpec>("features", readFeatures),
      },
      nullptr);  // the whole world is validated with the scenario
  return table;
}

const Fields<DriveOptions>& driveFields() {
  static const Fields<DriveOptions> table{
      field("max_speed", &DriveOptions::maxSpeed),
      field("max_turn_rate", &DriveOptions::maxTurnRate),
      field("max_wheel_speed", &DriveOptions::maxWheelSpeed),
      field("max_accel", &DriveOptions::maxAccel),
      field("max_turn_accel", &DriveOptions::maxTurnAccel),
      field("latency_s", &DriveOptions::latency),
      field("turn_slip", &DriveOptions::turnSlip),
      field("track", &DriveOptions::track),
      field("axle_spacing", &DriveOptions::axleSpacing),
      field("wheel_radius", &DriveOptions::wheelRadius),
  };
  return table;
}

// The `rover` section: the start position and the drive base.
const Fields<SimulatorOptions>& roverFields() {
  static const Fields<StartPose> start{
      field("x", &StartPose::x),
      field("y", &StartPose::y),
      field("yaw_deg", &StartPose::yawDeg),
  };
  static const Fields<SimulatorOptions> table =
      Fields<SimulatorOptions>({field("start", &SimulatorOptions::start, start)}, nullptr) +
      driveFields().at(&SimulatorOptions::drive);
  return table;
}

const Fields<PanTiltOptions>& panTiltFields() {
  static const Fields<PanTiltOptions> table{
      spread("mast", "[x, y, z]", &PanTiltOptions::mastX, &PanTiltOptions::mastY,
             &PanTiltOptions::mastZ),
      spread("pan_range_deg", "[min, max]", &PanTiltOptions::panMinDeg, &PanTiltOptions::panMaxDeg),
      spread("tilt_range_deg", "[min, max]", &PanTiltOptions::tiltMinDeg,
             &PanTiltOptions::tiltMaxDeg),
      field("max_rate_deg_s", &PanTiltOptions::maxRateDegS),
      field("resolution_arcmin", &PanTiltOptions::resolutionArcmin),
      field("latency_s", &PanTiltOptions::latency),
  };
  return table;
}

// The `head` section: the head's start angles and the pan-tilt unit.
const Fields<SimulatorOptions>& headFields() {
  static const Fields<StartPose> start(
      {
          field("pan_deg", &StartPose::panDeg),
          field("tilt_deg", &StartPose::tiltDeg),
          field("fixate_target", &StartPose::fixateTarget),
      },
      nullptr);
  static const Fields<SimulatorOptions> table =
      start.at(&SimulatorOptions::start) + panTiltFields().at(&SimulatorOptions::head);
  return table;
}

const Fields<RenderOptions>& renderFields() {
  using Filter = RenderOptions::Filter;
  static const Fields<RenderOptions> table{
      field("filter", &RenderOptions::filter,
            oneOf<Filter>({{"trilinear", Filter::kTrilinear},
                           {"bilinear", Filter::kBilinear},
                           {"nearest", Filter::kNearest}})),
      field("trilinear_band", &RenderOptions::trilinearBand),
      field("lod_bias", &RenderOptions::lodBias),
      field("max_anisotropy", &RenderOptions::maxAnisotropy),
      field("near_clip", &RenderOptions::nearClip),
      field("terrain_cell_ratio", &RenderOptions::terrainCellRatio),
      field("terrain_error_px", &RenderOptions::terrainErrorPixels),
      field("rock_min_px", &RenderOptions::rockMinPixels),
      field("kernel", &RenderOptions::kernel,
            oneOf<RasterKernel>({{"auto", RasterKernel::kAuto},
                                 {"scalar", RasterKernel::kScalar},
                                 {"avx2", RasterKernel::kAvx2},
                                 {"avx512", RasterKernel::kAvx512}})),
  };
  return table;
}

const Fields<SimulatorOptions>& simulatorFields() {
  static const Fields<SimulatorOptions> table(
      {
          section("rover", roverFields()),
          section("head", headFields()),
          field("cameras", &SimulatorOptions::cameras,
                Fields<StereoOptions>{
                    field("width", &StereoOptions::width),
                    field("height", &StereoOptions::height),
                    field("hfov_deg", &StereoOptions::hfovDeg),
                    field("vfov_deg", &StereoOptions::vfovDeg),
                    field("baseline", &StereoOptions::baseline),
                    field("forward_offset", &StereoOptions::forwardOffset),
                    field("up_offset", &StereoOptions::upOffset),
                    field("noise_sigma", &StereoOptions::noiseSigma),
                    field("right_roll_deg", &StereoOptions::rightRollDeg),
                    field("right_vertical_deg", &StereoOptions::rightVerticalDeg),
                }),
          field("lighting", &SimulatorOptions::lighting,
                Fields<LightingOptions>{
                    field("gain", &LightingOptions::gain),
                    field("offset", &LightingOptions::offset),
                    field("gain_drift_per_min", &LightingOptions::gainDriftPerMin),
                    field("offset_drift_per_min", &LightingOptions::offsetDriftPerMin),
                    field("gain_jitter", &LightingOptions::gainJitter),
                    field("right_gain", &LightingOptions::rightGain),
                    field("right_offset", &LightingOptions::rightOffset),
                }),
          field("render", &SimulatorOptions::render, renderFields()),
      },
      nullptr);  // validated with the scenario
  return table;
}

const Fields<RouteSpec>& routeFields() {
  static const Fields<RouteSpec> table{
      field("speed", &RouteSpec::speed),
      field("stop_distance", &RouteSpec::stopDistance),
      field("control_rate_hz", &RouteSpec::controlRate),
      field("max_time_s", &RouteSpec::maxTime),
      field("pan_offset_deg", &RouteSpec::panOffsetDeg),
  };
  return table;
}

// The target names a feature listed before it.
void readTarget(const Node& n, Scenario& s) {
  static const Fields<TargetSpec> table(
      {
          required(field("feature", &TargetSpec::feature)),
          spread("point", "[y, z]", &TargetSpec::y, &TargetSpec::z),
      },
      nullptr);
  table.read(n, s.target);
  bool found = false;
  for (const FeatureSpec& f : s.world.features) found = found || f.name == s.target.feature;
  if (!found) {
    n.child("feature").fail("names no feature of this scenario: '" + s.target.feature + "'");
  }
}

void readName(const Node& n, Scenario& s) {
  s.name = n.as<std::string>();
  if (s.name.empty()) n.fail("must not be empty");
}

// The root: its keys in document order; the world's and the simulator's sections are read onto
// those members.
const Fields<Scenario>& scenarioFields() {
  static const Fields<Scenario> table =
      Fields<Scenario>(
          {
              required(custom<Scenario>("name", readName)),
              field("description", &Scenario::description),
              field("paper", &Scenario::paper),
              field("seed", &Scenario::seed, SeedCodec{}),
          },
          nullptr) +
      worldFields().at(&Scenario::world) +
      Fields<Scenario>({required(custom<Scenario>("target", readTarget))}, nullptr) +
      simulatorFields().at(&Scenario::sim) +
      Fields<Scenario>({field("route", &Scenario::route, routeFields())}, nullptr);
  return table;
}

// A texture file must be found on the scenario's data path (error at its `file` key).
void checkTexture(const Node& owner, const TextureSpec& t, const DataPath& path) {
  if (!owner.has("texture") || !owner.child("texture").has("file") || t.file.empty()) return;
  try {
    (void)path.find(t.file);
  } catch (const IoError& e) {
    owner.child("texture").child("file").fail(
        std::string("names a texture that cannot be found: ") + e.what());
  }
}

void checkTextures(const Node& root, const Scenario& s) {
  if (root.has("ground")) checkTexture(root.child("ground"), s.world.ground.texture, s.dataPath);
  if (root.has("rock_material")) {
    checkTexture(root.child("rock_material"), s.world.rock.texture, s.dataPath);
  }
  if (root.has("features")) {
    const std::vector<Node> features = root.child("features").elements();
    for (std::size_t i = 0; i < features.size(); ++i) {
      checkTexture(features[i], s.world.features[i].texture, s.dataPath);
    }
  }
}

Scenario parseNode(const Node& root, const std::filesystem::path& baseDir) {
  if (root.isNull()) root.fail("must be a map of scenario sections");
  Scenario s;
  s.dataPath = DataPath::standard(baseDir);
  scenarioFields().read(root, s);
  checkTextures(root, s);
  config::validated(root, [&] { s.validate(); });
  return s;
}

}  // namespace

void RouteSpec::validate() const {
  if (!(speed > 0.0 && speed <= 10.0))
    throw InvalidArgument("route speed " + formatNumber(speed) + " m/s must be in (0, 10]");
  if (!(stopDistance >= 0.0))
    throw InvalidArgument("route stop_distance " + formatNumber(stopDistance) + " m must be >= 0");
  if (!(controlRate >= 0.1 && controlRate <= 100.0)) {
    throw InvalidArgument("route control_rate_hz " + formatNumber(controlRate) +
                          " must be in [0.1, 100]");
  }
  if (!(maxTime > 0.0 && maxTime <= 1e6))
    throw InvalidArgument("route max_time_s " + formatNumber(maxTime) + " must be in (0, 1e6]");
  if (!(std::abs(panOffsetDeg) <= 80.0)) {
    throw InvalidArgument("route pan_offset_deg " + formatNumber(panOffsetDeg) +
                          " must be in [-80, 80]");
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
