// Building the full topology of an n^3 grid from vertex lists, and the memory it holds per hex.
//
// Counters: ns_per_hex (time / hexes), topology_bytes_per_hex (the kernel with every adjacency) and
// mesh_bytes_per_hex (kernel + positions + labels), both by capacity.
// Baselines in the same run: BM_CopyHexLists, copying the input corner lists (into memory already paged
// in), the least any builder does; BM_FreshMemory, writing as many bytes of fresh memory (huge pages
// asked for, as the kernel's arrays do) as the built mesh holds: what the output alone costs.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/topology/huge_pages.h"

namespace {

hexdual::HexMeshSource grid_source(int n) {
  hexdual::HexMeshSource source;
  const auto id = [n](int i, int j, int k) { return static_cast<std::uint32_t>(i + (n + 1) * (j + (n + 1) * k)); };
  source.points.reserve(static_cast<std::size_t>(n + 1) * (n + 1) * (n + 1));
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) source.points.emplace_back(i, j, k);
  source.hexes.reserve(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        source.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                                id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return source;
}

void BM_CopyHexLists(benchmark::State& state) {
  const hexdual::HexMeshSource source = grid_source(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto copy = source.hexes;
    benchmark::DoNotOptimize(copy.data());
  }
  state.counters["ns_per_hex"] = benchmark::Counter(
      static_cast<double>(source.hexes.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_FreshMemory(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::size_t hexes = n * n * n;
  const std::size_t words = 271 * hexes / sizeof(std::uint32_t);  // mesh_bytes_per_hex of the built grid
  for (auto _ : state) {
    std::vector<std::uint32_t> memory;
    hexdual::reserve_with_huge_pages(memory, words);
    memory.assign(words, 1);
    benchmark::DoNotOptimize(memory.data());
  }
  state.counters["ns_per_hex"] = benchmark::Counter(
      static_cast<double>(hexes), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_BuildGridTopology(benchmark::State& state) {
  const hexdual::HexMeshSource source = grid_source(static_cast<int>(state.range(0)));
  std::size_t mesh_bytes = 0;
  std::size_t topology_bytes = 0;
  for (auto _ : state) {
    hexdual::BuildResult built = hexdual::build_hex_mesh(source);
    mesh_bytes = built.mesh.memory_bytes();
    topology_bytes = built.mesh.topology().memory_bytes();
    benchmark::DoNotOptimize(mesh_bytes);
  }
  const double hexes = static_cast<double>(source.hexes.size());
  state.counters["ns_per_hex"] =
      benchmark::Counter(hexes, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["topology_bytes_per_hex"] = static_cast<double>(topology_bytes) / hexes;
  state.counters["mesh_bytes_per_hex"] = static_cast<double>(mesh_bytes) / hexes;
}

}  // namespace

BENCHMARK(BM_CopyHexLists)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FreshMemory)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildGridTopology)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);
