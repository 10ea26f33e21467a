// Extracting every sheet and chord of an n^3 grid (HexDual::build), and updating the dual after a
// one-hex edit (update_dual) against rebuilding it.
//
// Counters: ns_per_hex (time / hexes), dual_bytes_per_hex and dual_MB (HexDual::memory_bytes, by capacity).
// Baselines in the same run: BM_QuadEdgePass, one pass over all quads' edges (4 loads and a sum per quad),
// the least any sheet extraction does; and BM_FreshVectors, allocating and filling as many bytes as the
// built dual holds (100 per hex on a grid) in vectors of one chord's size, then freeing them: what the
// output memory alone costs as separate heap vectors (on a virtual machine, mostly page faults on fresh
// 4 KiB pages), which is why HexDual keeps its lists in a huge-page arena instead. Goal: the 100^3 build
// in at most 0.3 s of CPU.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <vector>

#include "hexdual/dual/dual_update.h"
#include "hexdual/dual/hex_dual.h"
#include "hexdual/generate/grid.h"

namespace {

const hexdual::HexMesh& grid(int n) {
  static std::map<int, hexdual::HexMesh> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    hexdual::GridOptions options;
    options.nx = options.ny = options.nz = n;
    it = cache.emplace(n, hexdual::make_grid(options)).first;
  }
  return it->second;
}

void set_per_hex(benchmark::State& state, std::size_t hexes) {
  state.counters["ns_per_hex"] = benchmark::Counter(static_cast<double>(hexes),
                                                    benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_QuadEdgePass(benchmark::State& state) {
  const hexdual::HexTopology& t = grid(static_cast<int>(state.range(0))).topology();
  for (auto _ : state) {
    std::uint64_t sum = 0;
    for (hexdual::QuadHandle q : t.quads())
      for (hexdual::EdgeHandle e : t.quad_edges(q)) sum += e.index();
    benchmark::DoNotOptimize(sum);
  }
  set_per_hex(state, t.num_hexes());
}

void BM_FreshVectors(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::size_t hexes = n * n * n;
  const std::size_t per_vector = n + 1;  // a chord's quads
  const std::size_t vectors = 100 * hexes / (per_vector * sizeof(std::uint32_t));
  for (auto _ : state) {
    std::vector<std::vector<std::uint32_t>> lists(vectors);
    for (auto& list : lists) {
      list.reserve(per_vector);
      for (std::size_t i = 0; i < per_vector; ++i) list.push_back(static_cast<std::uint32_t>(i));
    }
    benchmark::DoNotOptimize(lists.data());
  }
  set_per_hex(state, hexes);
}

void BM_HexDualBuild(benchmark::State& state) {
  const hexdual::HexTopology& t = grid(static_cast<int>(state.range(0))).topology();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const hexdual::HexDual dual = hexdual::HexDual::build(t);
    bytes = dual.memory_bytes();
    benchmark::DoNotOptimize(dual.sheets().data());
  }
  set_per_hex(state, t.num_hexes());
  state.counters["dual_bytes_per_hex"] = static_cast<double>(bytes) / static_cast<double>(t.num_hexes());
  state.counters["dual_MB"] = static_cast<double>(bytes) / 1e6;
}

// Deleting one boundary quad's hex would change the mesh between iterations; instead, the update is told
// that one corner quad changed; the dual is then refreshed (its sheets and chord re-extracted, everything
// renumbered).
void BM_UpdateDualOneQuad(benchmark::State& state) {
  const hexdual::HexTopology& t = grid(static_cast<int>(state.range(0))).topology();
  hexdual::HexDual dual = hexdual::HexDual::build(t);
  const hexdual::TopologyChange change;
  hexdual::DualUpdateHints hints;
  hints.modified_quads.push_back(hexdual::QuadHandle(0));
  for (auto _ : state) {
    hexdual::update_dual(dual, t, change, hints);
    dual.refresh(t);
    benchmark::DoNotOptimize(dual.sheets().data());
  }
}

BENCHMARK(BM_QuadEdgePass)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FreshVectors)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HexDualBuild)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UpdateDualOneQuad)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace
