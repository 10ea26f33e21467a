// Smoothing a region of about 100 hexes: the goal is at most 10 ms per smooth_region call.
//
// The region: a face shrink next to the boundary of a 10^3 grid (between hexes (0,4,4) and (1,4,4)) grown
// by the default 2 rings: 104 hexes, 52 free vertices, the 4 flat ring hexes to untangle. Each iteration
// puts the free vertices back where the face shrink left them and smooths. The baseline in the same run,
// BM_FoldoverEnergyOfRegion, is one evaluation of the foldover-free energy over the region's 936 frames
// through the public foldover_frame_energy (the unit the optimiser spends); BM_SmoothRegion reports its time
// as ratio_to_energy_evaluation (measured in the same process) and the minimum scaled Jacobian it reaches.
// BM_SmoothRegion allows 4 passes (SmoothOptions::max_passes); BM_SmoothRegionOnePass smooths the same
// region with 1: the region reaches the target in one pass, so 4 allowed passes must cost the same
// (ratio_to_one_pass, both timed in this process).
#include <benchmark/benchmark.h>

#include <chrono>

#include "hexdual/generate/grid.h"
#include "hexdual/geometry/hex_jacobian.h"
#include "hexdual/geometry/smooth.h"
#include "hexdual/ops/face_shrink.h"

namespace {

using namespace hexdual;

struct Site {
  HexMesh mesh;
  SmoothingRegion region;
  std::vector<Vec3> start;  // positions of the free vertices after the face shrink
};

Site make_site() {
  Site site{make_grid({.nx = 10, .ny = 10, .nz = 10}), {}, {}};
  const HexHandle a(0 + 10 * (4 + 10 * 4));
  const HexHandle b(a.index() + 1);
  QuadHandle between;
  for (QuadHandle q : site.mesh.topology().hex_quads(a))
    if (site.mesh.topology().local_face(b, q) >= 0) between = q;
  const TopologyChange change = face_shrink(site.mesh, between);
  site.region = region_of_change(site.mesh, change);
  for (VertexHandle v : site.region.free_vertices) site.start.push_back(site.mesh.position(v));
  return site;
}

double energy_of_region(const HexMesh& mesh, const SmoothingRegion& region) {
  double total = 0.0;
  Eigen::Matrix3d e, gradient;
  for (HexHandle h : region.hexes) {
    const std::array<Vec3, 8> corners = mesh.hex_corners(h);
    double mean_edge = 0.0;
    for (int c = 0; c < 8; ++c)
      for (const Vec3& v : corner_edge_vectors(corners, c)) mean_edge += v.norm() / 24.0;
    for (int f = 0; f < 9; ++f) {
      const std::array<Vec3, 3> columns = f < 8 ? corner_edge_vectors(corners, f) : principal_axes(corners);
      for (int k = 0; k < 3; ++k) e.col(k) = columns[k];
      total += foldover_frame_energy(e, 1.0 / mean_edge, 1e-10, 0.5, gradient);
    }
  }
  return total;
}

void BM_FoldoverEnergyOfRegion(benchmark::State& state) {
  const Site site = make_site();
  for (auto _ : state) benchmark::DoNotOptimize(energy_of_region(site.mesh, site.region));
  state.counters["region_hexes"] = static_cast<double>(site.region.hexes.size());
}

// Puts the free vertices back where the face shrink left them, then times one smooth_region call (seconds).
double time_one_call(Site& site, const SmoothOptions& options, SmoothResult& result) {
  for (std::size_t i = 0; i < site.start.size(); ++i) site.mesh.set_position(site.region.free_vertices[i], site.start[i]);
  const auto start = std::chrono::steady_clock::now();
  result = smooth_region(site.mesh, site.region, options);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_SmoothRegionOnePass(benchmark::State& state) {
  Site site = make_site();
  SmoothOptions one_pass;
  one_pass.max_passes = 1;
  SmoothResult result;
  for (auto _ : state) benchmark::DoNotOptimize(time_one_call(site, one_pass, result));
  state.counters["passes"] = result.passes;
  state.counters["evaluations"] = result.evaluations;
  state.counters["min_scaled_jacobian"] = result.after.min_scaled_jacobian;
}

void BM_SmoothRegion(benchmark::State& state) {
  Site site = make_site();
  // The baseline, timed here too so that the ratio comes from one process.
  const auto t0 = std::chrono::steady_clock::now();
  constexpr int evaluations = 200;
  double sink = 0.0;
  for (int i = 0; i < evaluations; ++i) sink += energy_of_region(site.mesh, site.region);
  benchmark::DoNotOptimize(sink);
  const double evaluation_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / evaluations;
  // And one pass, interleaved in rounds with the 4 allowed passes below so that load changes hit both.
  SmoothOptions one_pass;
  one_pass.max_passes = 1;
  SmoothOptions passes;
  passes.max_passes = 4;
  SmoothResult result;
  double one_pass_seconds = 0.0;
  int one_pass_calls = 0;
  double smoothing_seconds = 0.0;
  for (auto _ : state) {
    smoothing_seconds += time_one_call(site, passes, result);
    state.PauseTiming();
    SmoothResult unused;
    one_pass_seconds += time_one_call(site, one_pass, unused);
    ++one_pass_calls;
    state.ResumeTiming();
  }
  const double per_call = smoothing_seconds / static_cast<double>(state.iterations());
  state.counters["region_hexes"] = static_cast<double>(site.region.hexes.size());
  state.counters["ms_per_region"] = 1e3 * per_call;
  state.counters["ratio_to_energy_evaluation"] = per_call / evaluation_seconds;
  state.counters["ratio_to_one_pass"] = per_call / (one_pass_seconds / one_pass_calls);
  state.counters["passes"] = result.passes;
  state.counters["evaluations"] = result.evaluations;
  state.counters["min_scaled_jacobian"] = result.after.min_scaled_jacobian;
}

BENCHMARK(BM_FoldoverEnergyOfRegion)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SmoothRegionOnePass)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothRegion)->Unit(benchmark::kMillisecond);

}  // namespace
