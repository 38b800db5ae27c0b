// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-bench sim: speed of the simulator. The goal (issue 5): a 12 m traverse at the paper's
// 7 cm/s and a 10 Hz control rate, rendering both 640x480 cameras every cycle, simulates at
// least 20x faster than real time on one core. Baseline in the same run: ViSP's
// vpImageSimulator rendering the same five textured planes as our renderer.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>
#include <visp3/core/vpImage.h>
#include <visp3/robot/vpImageSimulator.h>

#include "bench.h"
#include "vsrover/core/data_path.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/sim/truth_driver.h"

namespace vsr::bench {
namespace {

const char* kTraverse = "scenarios/vegetation_12m.yaml";

sim::Scenario traverseScenario() { return sim::loadScenario(DataPath::standard().find(kTraverse)); }

// The whole 12.3 m traverse: truth-guided driver, stereo frame every 0.1 s.
void traverse(benchmark::State& state, sim::RasterKernel kernel) {
  sim::Scenario s = traverseScenario();
  s.sim.render.kernel = kernel;
  double simulated = 0.0;
  long frames = 0;
  for (auto _ : state) {
    sim::Simulator simulator(s);
    sim::TruthDriver driver(s.route);
    sim::StereoFrame frame;
    const double dt = 1.0 / s.route.controlRate;
    while (driver.update(simulator) && simulator.time() < s.route.maxTime) {
      simulator.renderStereo(frame);
      benchmark::DoNotOptimize(frame.left.data());
      simulator.step(dt);
      ++frames;
    }
    simulated += simulator.time();
  }
  state.counters["simulated_s"] = simulated / static_cast<double>(state.iterations());
  state.counters["frames"] = static_cast<double>(frames) / static_cast<double>(state.iterations());
}

// One stereo frame at the traverse's start (the target 14 m away, the horizon in view).
void stereoFrame(benchmark::State& state, sim::RasterKernel kernel) {
  sim::Scenario s = traverseScenario();
  s.sim.render.kernel = kernel;
  sim::Simulator simulator(s);
  sim::StereoFrame frame;
  for (auto _ : state) {
    simulator.renderStereo(frame);
    benchmark::DoNotOptimize(frame.left.data());
  }
}

void physicsStep(benchmark::State& state) {
  sim::Simulator simulator(traverseScenario());
  simulator.setDriveCommand(0.07, 0.02);
  for (auto _ : state) {
    simulator.step(0.1);
    benchmark::DoNotOptimize(simulator.time());
  }
}

// Five textured planes (a ground plane and four boards at 3 to 9 m), one 640x480 camera.
struct FivePlanes {
  sim::WorldSpec world;
  sim::CameraIntrinsics cam = sim::CameraIntrinsics::fromFov(640, 480, 28.0, 26.0);
  vpHomogeneousMatrix cMw;
  std::vector<std::array<Eigen::Vector3d, 4>> corners;  // TL, TR, BR, BL (world)
  std::vector<std::string> files;

  FivePlanes() {
    world.terrain.originX = -200.0;  // a terrain out of sight: only the planes are drawn
    world.terrain.sizeX = 2.0;
    world.terrain.sizeY = 2.0;
    world.terrain.spacing = 1.0;
    const char* tex[5] = {"gravel.png", "brick.png", "moon.png", "grass.png", "gravel.png"};
    // Ground plane 12 x 12 m from x = 1 m, and four 1.5 m boards.
    corners.push_back({Eigen::Vector3d(13, 6, 0), Eigen::Vector3d(13, -6, 0), Eigen::Vector3d(1, -6, 0),
                       Eigen::Vector3d(1, 6, 0)});
    const double xs[4] = {3.0, 5.0, 7.0, 9.0};
    const double ys[4] = {0.6, -0.7, 0.9, -0.4};
    for (int i = 0; i < 4; ++i) {
      corners.push_back({Eigen::Vector3d(xs[i], ys[i] + 0.75, 1.5), Eigen::Vector3d(xs[i], ys[i] - 0.75, 1.5),
                         Eigen::Vector3d(xs[i], ys[i] - 0.75, 0.0), Eigen::Vector3d(xs[i], ys[i] + 0.75, 0.0)});
    }
    for (int i = 0; i < 5; ++i) {
      files.emplace_back(tex[i]);
      const auto& c = corners[static_cast<std::size_t>(i)];
      sim::FeatureSpec f;
      f.name = "plane" + std::to_string(i);
      f.shape = sim::FeatureSpec::Shape::kPatch;
      const Eigen::Vector3d centre = (c[0] + c[2]) / 2;
      f.x = centre.x();
      f.y = centre.y();
      f.width = (c[1] - c[0]).norm();
      f.height = (c[3] - c[0]).norm();
      f.texture.file = tex[i];
      f.texelSize = f.width / 512.0;
      f.yawDeg = 180.0;
      if (i == 0) {  // the ground: a patch laid flat (tilted back 90 degrees) from x = 1 to 13 m
        f.x = 1.0;
        f.y = 0.0;
        f.tiltDeg = 90.0;
      } else {
        f.x = c[0].x();
      }
      world.features.push_back(f);
    }
    // Camera 1.5 m up at the origin looking along +x, 10 degrees down.
    vpHomogeneousMatrix wMc;
    const double t = 10.0 * std::numbers::pi / 180.0;
    const double R[3][3] = {{0, -std::sin(t), std::cos(t)}, {-1, 0, 0}, {0, -std::cos(t), -std::sin(t)}};
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned c = 0; c < 3; ++c) wMc[r][c] = R[r][c];
    }
    wMc[2][3] = 1.5;
    cMw = wMc.inverse();
  }
};

void fivePlanesOurs(benchmark::State& state) {
  const FivePlanes scene;
  const sim::World world(scene.world, DataPath::standard(), 1);
  sim::Renderer renderer(world);
  sim::RenderTarget target;
  for (auto _ : state) {
    renderer.render(scene.cMw, scene.cam, target);
    benchmark::DoNotOptimize(target.colorData());
  }
}

void fivePlanesVisp(benchmark::State& state) {
  const FivePlanes scene;
  const DataPath path = DataPath::standard();
  std::vector<vpImageSimulator> planes(5);
  for (std::size_t i = 0; i < 5; ++i) {
    const GrayImage tex = sim::makeTextureImage(scene.world.features[i].texture, path);
    vpImage<unsigned char> I(static_cast<unsigned>(tex.height()), static_cast<unsigned>(tex.width()));
    std::copy(tex.data(), tex.data() + tex.size().area(), I.bitmap);
    vpColVector X[4];
    for (int k = 0; k < 4; ++k) {
      X[k].resize(3);
      for (unsigned d = 0; d < 3; ++d) X[k][d] = scene.corners[i][static_cast<std::size_t>(k)][static_cast<long>(d)];
    }
    planes[i].setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
    planes[i].init(I, X);
  }
  const vpCameraParameters cam = scene.cam.visp();
  vpImage<unsigned char> out(480, 640, 0);
  vpMatrix zbuffer(480, 640);
  for (auto _ : state) {
    out = 0;
    zbuffer = -1.0;
    for (vpImageSimulator& p : planes) {
      p.setCameraPosition(scene.cMw);
      p.getImage(out, cam, zbuffer);
    }
    benchmark::DoNotOptimize(out.bitmap);
  }
}

void registerAll() {
  const bool avx2 = sim::rasterKernelAvailable(sim::RasterKernel::kAvx2);
  benchmark::RegisterBenchmark("sim/traverse_12m_stereo_640x480_10hz/auto",
                               [](benchmark::State& s) { traverse(s, sim::RasterKernel::kAuto); })
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  benchmark::RegisterBenchmark("sim/stereo_frame_640x480/scalar",
                               [](benchmark::State& s) { stereoFrame(s, sim::RasterKernel::kScalar); })
      ->Unit(benchmark::kMicrosecond);
  if (avx2) {
    benchmark::RegisterBenchmark("sim/stereo_frame_640x480/avx2",
                                 [](benchmark::State& s) { stereoFrame(s, sim::RasterKernel::kAvx2); })
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("sim/physics_step_0.1s", &physicsStep)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("sim/five_planes_640x480/ours", &fivePlanesOurs)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("sim/five_planes_640x480/vpImageSimulator", &fivePlanesVisp)
      ->Unit(benchmark::kMicrosecond);
}

const std::string kTraverseBench = "sim/traverse_12m_stereo_640x480_10hz/auto/iterations:1";

double realTimeRatio(const Results& r) {
  return r.counter(kTraverseBench, "simulated_s") / (r.ns(kTraverseBench) * 1e-9);
}
double msPerFrame(const Results& r) {
  return r.ns(kTraverseBench) * 1e-6 / r.counter(kTraverseBench, "frames");
}

const bool registered = addSubcommand(Subcommand{
    "sim",
    "simulator: 12 m traverse vs real time, stereo frame cost, renderer vs vpImageSimulator",
    [] { registerAll(); },
    {
        Ratio{"simulated s per wall s, 12 m traverse, stereo @ 10 Hz", &realTimeRatio, 20.0, false, "x"},
        Ratio{"wall ms per control cycle (stereo frame + step), traverse", &msPerFrame, 1e9, true, " ms"},
        speedup("five planes: ours vs vpImageSimulator (bilinear)", "sim/five_planes_640x480/vpImageSimulator",
                "sim/five_planes_640x480/ours", 5.0),
        speedup("stereo frame: AVX2 vs scalar kernel", "sim/stereo_frame_640x480/scalar",
                "sim/stereo_frame_640x480/avx2", 1.0),
    },
    [] {
      return std::vector<std::string>{
          std::string("span kernel in use: ") +
          (sim::rasterKernelAvailable(sim::RasterKernel::kAvx2) ? "avx2" : "scalar") +
          "; traverse scenario data/" + kTraverse + " (truth-guided driver)"};
    }});

}  // namespace
}  // namespace vsr::bench
