// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-bench sim: speed of the simulator. The goal: a 12 m traverse at the paper's
// 7 cm/s and a 10 Hz control rate, rendering both 640x480 cameras every cycle, simulates at
// least 20x faster than real time on one core. Baseline in the same run: ViSP's
// vpImageSimulator rendering the same five textured planes as our renderer.
#include <cmath>
#include <ctime>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <visp3/core/vpImage.h>
#include <visp3/robot/vpImageSimulator.h>

#include <benchmark/benchmark.h>

#include "bench.h"

#include "vsrover/core/data_path.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/sim/truth_driver.h"

namespace vsr::bench {
namespace {

const char* kTraverse = "scenarios/vegetation_12m.yaml";

// CPU time of this thread (s): the "one core" the goal speaks of, whatever else the machine runs.
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

sim::Scenario traverseScenario() {
  return sim::loadScenario(DataPath::standard().find(kTraverse));
}

// The whole 12.3 m traverse: truth-guided driver, stereo frame every 0.1 s.
void traverse(benchmark::State& state, sim::RasterKernel kernel) {
  sim::Scenario s = traverseScenario();
  s.sim.render.kernel = kernel;
  double simulated = 0.0;
  double cpu = 0.0;
  long frames = 0;
  for (auto _ : state) {
    sim::Simulator simulator(s);
    const double cpu0 = threadCpuSeconds();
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
    cpu += threadCpuSeconds() - cpu0;
  }
  state.counters["simulated_s"] = simulated / static_cast<double>(state.iterations());
  state.counters["cpu_s"] = cpu / static_cast<double>(state.iterations());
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
    corners.push_back({Eigen::Vector3d(13, 6, 0), Eigen::Vector3d(13, -6, 0),
                       Eigen::Vector3d(1, -6, 0), Eigen::Vector3d(1, 6, 0)});
    const double xs[4] = {3.0, 5.0, 7.0, 9.0};
    const double ys[4] = {0.6, -0.7, 0.9, -0.4};
    for (int i = 0; i < 4; ++i) {
      corners.push_back(
          {Eigen::Vector3d(xs[i], ys[i] + 0.75, 1.5), Eigen::Vector3d(xs[i], ys[i] - 0.75, 1.5),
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
    const double R[3][3] = {
        {0, -std::sin(t), std::cos(t)}, {-1, 0, 0}, {0, -std::cos(t), -std::sin(t)}};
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
    vpImage<unsigned char> I(static_cast<unsigned>(tex.height()),
                             static_cast<unsigned>(tex.width()));
    std::copy(tex.data(), tex.data() + tex.size().area(), I.bitmap);
    vpColVector X[4];
    for (int k = 0; k < 4; ++k) {
      X[k].resize(3);
      for (unsigned d = 0; d < 3; ++d)
        X[k][d] = scene.corners[i][static_cast<std::size_t>(k)][static_cast<long>(d)];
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
  benchmark::RegisterBenchmark("sim/traverse_12m_stereo_640x480_10hz/auto",
                               [](benchmark::State& s) { traverse(s, sim::RasterKernel::kAuto); })
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  for (const sim::RasterKernel k :
       {sim::RasterKernel::kScalar, sim::RasterKernel::kAvx2, sim::RasterKernel::kAvx512}) {
    if (!sim::rasterKernelAvailable(k)) continue;
    benchmark::RegisterBenchmark(
        ("sim/stereo_frame_640x480/" + std::string(sim::rasterKernelName(k))).c_str(),
        [k](benchmark::State& s) { stereoFrame(s, k); })
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("sim/physics_step_0.1s", &physicsStep)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("sim/five_planes_640x480/ours", &fivePlanesOurs)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("sim/five_planes_640x480/vpImageSimulator", &fivePlanesVisp)
      ->Unit(benchmark::kMicrosecond);
}

const std::string kTraverseBench = "sim/traverse_12m_stereo_640x480_10hz/auto/iterations:1";

// Simulated seconds per second of CPU time on one core (the goal), and per wall second (what a
// loaded machine gives; the world is built before the clocks start).
double cpuRatio(const Results& r) {
  return r.counter(kTraverseBench, "simulated_s") / r.counter(kTraverseBench, "cpu_s");
}
double wallRatio(const Results& r) {
  return r.counter(kTraverseBench, "simulated_s") / (r.ns(kTraverseBench) * 1e-9);
}
double msPerCycle(const Results& r) {
  return r.counter(kTraverseBench, "cpu_s") * 1e3 / r.counter(kTraverseBench, "frames");
}

const bool registered = addSubcommand(Subcommand{
    "sim",
    "simulator: 12 m traverse vs real time, stereo frame cost, renderer vs vpImageSimulator",
    [] { registerAll(); },
    {
        Ratio{"simulated s per CPU s, 12 m traverse, stereo @ 10 Hz", &cpuRatio, 20.0, false, "x"},
        Ratio{"simulated s per wall s, same run", &wallRatio, 20.0, false, "x"},
        Ratio{"CPU ms per control cycle (stereo pair + step)", &msPerCycle, 1e9, true, " ms"},
        speedup("five planes: ours vs vpImageSimulator (bilinear)",
                "sim/five_planes_640x480/vpImageSimulator", "sim/five_planes_640x480/ours", 5.0),
        speedup("stereo frame: AVX2 vs scalar kernel", "sim/stereo_frame_640x480/scalar",
                "sim/stereo_frame_640x480/avx2", 1.0),
        speedup("stereo frame: AVX-512 vs AVX2 kernel", "sim/stereo_frame_640x480/avx2",
                "sim/stereo_frame_640x480/avx512", 1.0),
    },
    [] {
      const sim::RasterKernel best =
          sim::rasterKernelAvailable(sim::RasterKernel::kAvx512) ? sim::RasterKernel::kAvx512
          : sim::rasterKernelAvailable(sim::RasterKernel::kAvx2) ? sim::RasterKernel::kAvx2
                                                                 : sim::RasterKernel::kScalar;
      return std::vector<std::string>{std::string("span kernel in use: ") +
                                      sim::rasterKernelName(best) + "; traverse scenario data/" +
                                      kTraverse + " (truth-guided driver)"};
    }});

}  // namespace
}  // namespace vsr::bench
