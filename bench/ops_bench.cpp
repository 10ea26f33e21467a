// Time per dual operation, with the dual updated locally, on a 10^3-hex and a 10^6-hex grid.
//
// Each iteration applies an operation and its inverse at the centre of the grid (so the mesh does not grow)
// with an edit log attached, and brings the HexDual up to date from each log. The goal: the time per
// operation does not depend on the mesh size (the 100^3 / 10^3 ratio stays below 2). update_dual keeps
// sheet_of, chord_of and the set of sheets and chords current; HexDual::refresh (recomputing the stale
// sheets' lists and facts, O(their size), and renumbering) is not part of an operation and is timed by
// BM_FaceShrinkInverseAndRefresh. The baseline in the same run, BM_CentroidOfOneHex, is the cost of
// touching one hex of the mesh. BM_*WithoutDual time the operations alone.
#include <benchmark/benchmark.h>

#include "hexdual/dual/dual_update.h"
#include "hexdual/generate/grid.h"
#include "hexdual/mesh/edit_log.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"

namespace {

using namespace hexdual;

struct Site {
  HexMesh mesh;
  HexDual dual;
  QuadHandle centre;  // the quad between the two middle hexes
};

Site make_site(int n) {
  Site site{make_grid({.nx = n, .ny = n, .nz = n}), {}, {}};
  site.dual = HexDual::build(site.mesh.topology());
  const int m = n / 2;
  const HexHandle a(static_cast<std::uint32_t>(m + n * (m + n * m)));
  const HexHandle b(a.index() + 1);
  for (QuadHandle q : site.mesh.topology().hex_quads(a))
    if (site.mesh.topology().local_face(b, q) >= 0) site.centre = q;
  // The builder sizes every array exactly, so the first edit grows them all (amortised O(1) per entity,
  // but one copy of the whole mesh): do it before timing, so the benchmark shows the steady state.
  const TopologyChange warm = face_shrink(site.mesh, site.centre);
  site.centre = face_shrink_inverse(site.mesh, warm.created_quads[0]).created_quads[0];
  site.dual = HexDual::build(site.mesh.topology());
  return site;
}

template <class Operation>
TopologyChange logged(Site& site, Operation operation) {
  EditLog log;
  site.mesh.set_edit_log(&log);
  TopologyChange change = operation();
  site.mesh.set_edit_log(nullptr);
  update_dual(site.dual, site.mesh.topology(), log);
  return change;
}

void BM_CentroidOfOneHex(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  const HexHandle h = site.mesh.topology().quad_hexes(site.centre)[0];
  for (auto _ : state) benchmark::DoNotOptimize(site.mesh.centroid(h));
}

void BM_FaceShrinkAndInverse(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  QuadHandle f = site.centre;
  for (auto _ : state) {
    const TopologyChange shrink = logged(site, [&] { return face_shrink(site.mesh, f); });
    const TopologyChange back = logged(site, [&] { return face_shrink_inverse(site.mesh, shrink.created_quads[0]); });
    f = back.created_quads[0];
  }
  state.counters["ns_per_operation"] =
      benchmark::Counter(2, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The same without the dual: the operations alone.
void BM_FaceShrinkAndInverseWithoutDual(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  QuadHandle f = site.centre;
  for (auto _ : state) {
    const TopologyChange shrink = face_shrink(site.mesh, f);
    f = face_shrink_inverse(site.mesh, shrink.created_quads[0]).created_quads[0];
  }
  state.counters["ns_per_operation"] =
      benchmark::Counter(2, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_AtomicPillowAndInverse(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const TopologyChange pillow = logged(site, [&] { return atomic_pillow(site.mesh, site.centre); });
    logged(site, [&] { return atomic_pillow_inverse(site.mesh, pillow.created_hexes[0]); });
  }
  state.counters["ns_per_operation"] =
      benchmark::Counter(2, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// One FS and its inverse, then a refresh of the dual (the stale sheets re-extracted, all renumbered).
void BM_FaceShrinkInverseAndRefresh(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  QuadHandle f = site.centre;
  for (auto _ : state) {
    const TopologyChange shrink = logged(site, [&] { return face_shrink(site.mesh, f); });
    f = logged(site, [&] { return face_shrink_inverse(site.mesh, shrink.created_quads[0]); }).created_quads[0];
    site.dual.refresh(site.mesh.topology());
  }
}

}  // namespace

BENCHMARK(BM_CentroidOfOneHex)->Arg(10)->Arg(100);
BENCHMARK(BM_FaceShrinkAndInverse)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FaceShrinkAndInverseWithoutDual)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AtomicPillowAndInverse)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FaceShrinkInverseAndRefresh)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);
