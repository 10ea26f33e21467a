// Time per dual operation, with the dual updated locally, on a 10^3-hex and a 10^6-hex grid.
//
// Each iteration applies an operation and its inverse at the centre of the grid (so the mesh does not grow)
// with an edit log attached, and brings the HexDual up to date from each log. The goal: the time per
// operation does not depend on the mesh size (the 100^3 / 10^3 ratio stays below 2). update_dual keeps
// sheet_of, chord_of and the set of sheets and chords current; HexDual::refresh (recomputing the stale
// sheets' lists and facts, O(their size), and renumbering) is not part of an operation and is timed by
// BM_FaceShrinkInverseAndRefresh. The baseline in the same run, BM_CentroidOfOneHex, is the cost of
// touching one hex of the mesh. BM_*WithoutDual time the operations alone. BM_AtomicPillowAndInverseOn-
// ALabelledBoundary runs on a grid whose sides carry boundary-condition labels, which each operation carries.
// BM_PillowOfTwoHexesAndUndo times the pillow of a set (ops/pillow.h) and the undo of its log, without the dual;
// BM_DiceSheetAndUndo the dicing of a layer (ops/dice_sheet.h), per hex of the layer, BM_ExtractSheetCheck the
// checks of its extraction (ops/extract_sheet.h). BM_RefineUniformly
// refines an n^3 grid by 2 (ops/refine_uniformly.h), per hex of the result; its baseline in the same run,
// BM_GridOfTheRefinedSize, builds the (2n)^3 grid it equals with make_grid.
//
// Open-collapse: an OC1 in a grid joins two sheets and cuts two chords (each into halves that join the
// other's), so the OC3 undoing it splits a sheet of O(n^2) edges, which no local update can avoid walking
// (BM_OpenCollapseSplittingAndInverse shows that cost;
// walked_per_operation counts what the searches read, and BM_SheetBreadthFirstSearch is the cost per entity of
// a plain search through the same topology calls). BM_OpenCollapseAndInverse and
// BM_OpenCollapsePatchAndInverse run beside an earlier OC of the same kind (two hexes away, done before
// timing), which already joined the same sheets and cut the same chords: there no sheet or chord splits for
// good, and the update is local (dual/dual_update.h).
#include <benchmark/benchmark.h>

#include "hexdual/dual/dual_update.h"
#include "hexdual/generate/grid.h"
#include "hexdual/mesh/edit_log.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/dice_sheet.h"
#include "hexdual/ops/extract_sheet.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/open_collapse.h"
#include "hexdual/ops/pillow.h"
#include "hexdual/ops/refine_uniformly.h"

#include <stdexcept>

namespace {

using namespace hexdual;

struct Site {
  HexMesh mesh;
  HexDual dual;
  QuadHandle centre;  // the quad between the two middle hexes
  std::size_t walked = 0;  // entities the dual updates' searches read (DualUpdateReport)
  std::size_t walked_by_first = 0;  // of which by the first operation of each pair
};

Site make_site(int n, bool label_sides = false) {
  Site site{make_grid({.nx = n, .ny = n, .nz = n, .label_sides = label_sides}), {}, {}};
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
  const DualUpdateReport report = update_dual(site.dual, site.mesh.topology(), log);
  site.walked += report.edges_walked + report.quads_walked;
  return change;
}

// Each iteration applies an operation and its inverse: report ns per operation.
void count_two_operations_per_iteration(benchmark::State& state) {
  state.counters["ns_per_operation"] =
      benchmark::Counter(2, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The same, and how many entities the dual updates' searches read per operation (0 when all settled locally).
void count_two_operations_per_iteration(benchmark::State& state, const Site& site) {
  count_two_operations_per_iteration(state);
  state.counters["walked_per_operation"] =
      benchmark::Counter(static_cast<double>(site.walked) / 2, benchmark::Counter::kAvgIterations);
  if (site.walked_by_first > 0)
    state.counters["walked_by_first"] =
        benchmark::Counter(static_cast<double>(site.walked_by_first), benchmark::Counter::kAvgIterations);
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
  count_two_operations_per_iteration(state);
}

// The same without the dual: the operations alone.
void BM_FaceShrinkAndInverseWithoutDual(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  QuadHandle f = site.centre;
  for (auto _ : state) {
    const TopologyChange shrink = face_shrink(site.mesh, f);
    f = face_shrink_inverse(site.mesh, shrink.created_quads[0]).created_quads[0];
  }
  count_two_operations_per_iteration(state);
}

void BM_AtomicPillowAndInverse(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const TopologyChange pillow = logged(site, [&] { return atomic_pillow(site.mesh, site.centre); });
    logged(site, [&] { return atomic_pillow_inverse(site.mesh, pillow.created_hexes[0]); });
  }
  count_two_operations_per_iteration(state);
}

// The same on a labelled boundary quad (the middle of the top of a grid whose sides carry boundary-condition
// labels): each operation also carries the label (carry_quad_labels).
void BM_AtomicPillowAndInverseOnALabelledBoundary(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Site site = make_site(n, true);
  const int m = n / 2;
  const HexHandle top(static_cast<std::uint32_t>(m + n * (m + n * (n - 1))));
  QuadHandle boundary;
  for (QuadHandle q : site.mesh.topology().hex_quads(top))
    if (site.mesh.topology().is_boundary(q)) boundary = q;
  for (auto _ : state) {
    const TopologyChange pillow = logged(site, [&] { return atomic_pillow(site.mesh, boundary); });
    const TopologyChange back = logged(site, [&] { return atomic_pillow_inverse(site.mesh, pillow.created_hexes[0]); });
    for (QuadHandle q : site.mesh.topology().hex_quads(top))
      if (site.mesh.topology().is_boundary(q)) boundary = q;
    benchmark::DoNotOptimize(back.lost_quad_labels.size());
  }
  count_two_operations_per_iteration(state);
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

// ---- Open-collapse ------------------------------------------------------------------------------------------

// Vertex (i, j, k) of an n^3 grid (the warm-up in make_site leaves the grid's vertex handles as they were).
VertexHandle grid_vertex(int n, int i, int j, int k) {
  return VertexHandle(static_cast<std::uint32_t>(i + (n + 1) * (j + (n + 1) * k)));
}

EdgeHandle edge_between(const HexTopology& t, VertexHandle a, VertexHandle b) {
  for (EdgeHandle e : t.edges_at_vertex(a))
    if (t.edge_vertices(e)[0] == b || t.edge_vertices(e)[1] == b) return e;
  throw std::logic_error("ops_bench: no edge");
}

// The quad opposite q around an edge on 4 quads.
QuadHandle opposite_around(const HexTopology& t, EdgeHandle e, QuadHandle q) {
  const EdgeStar star = t.edge_star(e);
  for (std::size_t p = 0; p < star.quads.size() && star.quads.size() == 4; ++p)
    if (star.quads[p] == q) return star.quads[(p + 2) % 4];
  throw std::logic_error("ops_bench: no opposite quad");
}

// The quad OC created that shares `shared` edges with q.
QuadHandle created_sharing(const HexTopology& t, const TopologyChange& change, QuadHandle q, int shared) {
  for (QuadHandle r : change.created_quads) {
    if (!t.is_alive(r) || r == q) continue;
    int count = 0;
    for (EdgeHandle e : t.quad_edges(q)) count += t.local_edge(r, e) >= 0;
    if (count == shared) return r;
  }
  throw std::logic_error("ops_bench: no copy");
}

// The two-quad OC around the edge ab = (i,m,m)-(i,m+1,m) in the plane x = i: OC1 keeps the quad below ab
// (z < m) and merges the quad opposite it; the OC3 on the kept quad and its copy undoes it. Both the kept
// quad and ab keep their handles through the pair.
struct TwoQuadSite {
  EdgeHandle ab;
  QuadHandle below;
};
TwoQuadSite two_quad_site(const HexMesh& mesh, int n, int i) {
  const int m = n / 2;
  const HexTopology& t = mesh.topology();
  const EdgeHandle ab = edge_between(t, grid_vertex(n, i, m, m), grid_vertex(n, i, m + 1, m));
  const VertexHandle lower = grid_vertex(n, i, m, m - 1);
  for (QuadHandle q : t.quads_at_edge(ab)) {
    const auto cycle = t.quad_vertices(q);
    if (std::find(cycle.begin(), cycle.end(), lower) != cycle.end()) return {ab, q};
  }
  throw std::logic_error("ops_bench: no quad below");
}
template <class Update>
void open_collapse_and_inverse(Site& site, const TwoQuadSite& oc, Update update) {
  const HexTopology& t = site.mesh.topology();
  const QuadHandle above = opposite_around(t, oc.ab, oc.below);
  const std::size_t before = site.walked;
  const TopologyChange oc1 = update([&] { return open_collapse(site.mesh, oc.below, above); });
  site.walked_by_first += site.walked - before;
  const QuadHandle twin = created_sharing(t, oc1, oc.below, 3);
  update([&] { return open_collapse(site.mesh, oc.below, twin); });
}

const auto unlogged = [](auto op) { return op(); };

void BM_OpenCollapseAndInverse(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Site site = make_site(n);
  const TwoQuadSite earlier = two_quad_site(site.mesh, n, n / 2);
  open_collapse(site.mesh, earlier.below, opposite_around(site.mesh.topology(), earlier.ab, earlier.below));  // stays
  const TwoQuadSite oc = two_quad_site(site.mesh, n, n / 2 + 2);
  open_collapse_and_inverse(site, oc, unlogged);  // warm-up
  site.dual = HexDual::build(site.mesh.topology());
  for (auto _ : state) open_collapse_and_inverse(site, oc, [&](auto op) { return logged(site, op); });
  count_two_operations_per_iteration(state, site);
}

// The same without the dual: the operations alone.
void BM_OpenCollapseAndInverseWithoutDual(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Site site = make_site(n);
  const TwoQuadSite earlier = two_quad_site(site.mesh, n, n / 2);
  open_collapse(site.mesh, earlier.below, opposite_around(site.mesh.topology(), earlier.ab, earlier.below));
  const TwoQuadSite oc = two_quad_site(site.mesh, n, n / 2 + 2);
  for (auto _ : state) open_collapse_and_inverse(site, oc, unlogged);
  count_two_operations_per_iteration(state);
}

// The same on a grid without the earlier OC: the OC3 splits a sheet of (n+1)^2 edges in two.
void BM_OpenCollapseSplittingAndInverse(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Site site = make_site(n);
  const TwoQuadSite oc = two_quad_site(site.mesh, n, n / 2 + 2);
  for (auto _ : state) open_collapse_and_inverse(site, oc, [&](auto op) { return logged(site, op); });
  count_two_operations_per_iteration(state, site);
}

// Figure 14's patch in the plane x = i around k = (i,m,m): A = {bkji, jkfg} (y < m), B = {bcdk, kdef}
// (y > m), the path b-k-f; the inverse is the patch OC with A kept and A's copies merged. A's quads and the
// path's edges bk and kf keep their handles; B's quads are found again across them.
struct PatchSite {
  EdgeHandle bk, kf;
  QuadHandle bkji, jkfg;
  VertexHandle b, i, j, g, f;
};
PatchSite patch_site(const HexMesh& mesh, int n, int x) {
  const int m = n / 2;
  const HexTopology& t = mesh.topology();
  const auto at = [&](int dy, int dz) { return grid_vertex(n, x, m + dy, m + dz); };
  PatchSite p{edge_between(t, at(0, -1), at(0, 0)), edge_between(t, at(0, 0), at(0, 1)), {}, {},
              at(0, -1), at(-1, -1), at(-1, 0), at(-1, 1), at(0, 1)};
  const auto on_side = [&](EdgeHandle e, VertexHandle v) {
    for (QuadHandle q : t.quads_at_edge(e)) {
      const auto cycle = t.quad_vertices(q);
      if (std::find(cycle.begin(), cycle.end(), v) != cycle.end()) return q;
    }
    throw std::logic_error("ops_bench: no patch quad");
  };
  p.bkji = on_side(p.bk, p.j);
  p.jkfg = on_side(p.kf, p.j);
  return p;
}
OpenCollapsePatch forward_patch(const HexTopology& t, const PatchSite& p) {
  return {{p.bkji, p.jkfg}, {opposite_around(t, p.bk, p.bkji), opposite_around(t, p.kf, p.jkfg)}, {}, {}};
}

template <class Update>
void patch_and_inverse(Site& site, const PatchSite& p, Update update) {
  const HexTopology& t = site.mesh.topology();
  const OpenCollapsePatch patch = forward_patch(t, p);
  const TopologyChange change = update([&] { return open_collapse_patch(site.mesh, patch); });
  // A's copies: the created quads that share A's rim (b, i, j and j, g, f) with A's quads.
  const auto copy_of = [&](QuadHandle kept, std::array<VertexHandle, 3> rim) {
    for (QuadHandle q : change.created_quads) {
      if (!t.is_alive(q) || q == kept) continue;
      const auto cycle = t.quad_vertices(q);
      if (std::all_of(rim.begin(), rim.end(), [&](VertexHandle v) { return std::find(cycle.begin(), cycle.end(), v) != cycle.end(); }))
        return q;
    }
    throw std::logic_error("ops_bench: no copy");
  };
  const OpenCollapsePatch inverse{{p.bkji, p.jkfg}, {copy_of(p.bkji, {p.b, p.i, p.j}), copy_of(p.jkfg, {p.j, p.g, p.f})}, {}, {}};
  update([&] { return open_collapse_patch(site.mesh, inverse); });
}

void BM_OpenCollapsePatchAndInverse(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Site site = make_site(n);
  open_collapse_patch(site.mesh, forward_patch(site.mesh.topology(), patch_site(site.mesh, n, n / 2)));  // stays
  const PatchSite p = patch_site(site.mesh, n, n / 2 + 2);
  patch_and_inverse(site, p, unlogged);  // warm-up
  site.dual = HexDual::build(site.mesh.topology());
  for (auto _ : state) patch_and_inverse(site, p, [&](auto op) { return logged(site, op); });
  count_two_operations_per_iteration(state, site);
}

// The reference for a real split's cost per entity: a plain breadth-first search over one sheet of the grid
// (an (n+1)^2-edge layer, the size of each piece BM_OpenCollapseSplittingAndInverse splits off), reading the
// same links through the same HexTopology calls as update_dual's search, with a visited array allocated once.
// A pillow of the two middle hexes (a new sheet of 10 hexes around them), then undone from its edit log:
// the pillow has no inverse operation, and undo_edits costs the size of the edit, as the pillow does.
void BM_PillowOfTwoHexesAndUndo(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  const auto hexes = site.mesh.topology().quad_hexes(site.centre);
  const HexHandle pair[] = {hexes[0], hexes[1]};
  const HexTopology::Capacities capacities = site.mesh.topology().capacities();
  for (auto _ : state) {
    EditLog log;
    site.mesh.set_edit_log(&log);
    benchmark::DoNotOptimize(pillow(site.mesh, pair));
    site.mesh.set_edit_log(nullptr);
    undo_edits(site.mesh, log);
    site.mesh.release_deleted_tail(capacities);
  }
  count_two_operations_per_iteration(state);
}

// Dicing the sheet through the centre quad's first edge, an n^2-hex layer, into 2, then undoing its log:
// the cost is the sheet's size, so the figure to compare between sizes is the time per hex of the sheet.
void BM_DiceSheetAndUndo(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  const EdgeHandle edge = site.mesh.topology().quad_edges(site.centre)[0];
  const HexTopology::Capacities capacities = site.mesh.topology().capacities();
  const auto layer = static_cast<double>(state.range(0) * state.range(0));
  for (auto _ : state) {
    EditLog log;
    site.mesh.set_edit_log(&log);
    benchmark::DoNotOptimize(dice_sheet(site.mesh, edge, 2));
    site.mesh.set_edit_log(nullptr);
    undo_edits(site.mesh, log);
    site.mesh.release_deleted_tail(capacities);
  }
  state.counters["ns_per_sheet_hex"] =
      benchmark::Counter(layer, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Planning the extraction of the sheet through the centre quad's first edge, an n^2-hex layer
// (check_extract_sheet: every check extract_sheet makes before it changes anything), per hex of the sheet.
void BM_ExtractSheetCheck(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  const EdgeHandle edge = site.mesh.topology().quad_edges(site.centre)[0];
  for (auto _ : state) check_extract_sheet(site.mesh, edge);
  state.counters["ns_per_sheet_hex"] = benchmark::Counter(static_cast<double>(state.range(0) * state.range(0)),
                                                          benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Every hex of an n^3 grid into 8 (the copy it refines is made outside the timing).
void BM_RefineUniformly(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const HexMesh grid = make_grid({.nx = n, .ny = n, .nz = n});
  for (auto _ : state) {
    state.PauseTiming();
    HexMesh mesh = grid;
    state.ResumeTiming();
    benchmark::DoNotOptimize(refine_uniformly(mesh, 2));
    state.PauseTiming();
    mesh = HexMesh();  // freed outside the timing
    state.ResumeTiming();
  }
  state.counters["ns_per_result_hex"] =
      benchmark::Counter(8.0 * n * n * n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The baseline: the (2n)^3 grid the refinement equals, built by make_grid.
void BM_GridOfTheRefinedSize(benchmark::State& state) {
  const int n = 2 * static_cast<int>(state.range(0));
  for (auto _ : state) {
    HexMesh mesh = make_grid({.nx = n, .ny = n, .nz = n});
    benchmark::DoNotOptimize(mesh.topology().num_hexes());
    state.PauseTiming();
    mesh = HexMesh();
    state.ResumeTiming();
  }
  state.counters["ns_per_result_hex"] =
      benchmark::Counter(1.0 * n * n * n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_SheetBreadthFirstSearch(benchmark::State& state) {
  Site site = make_site(static_cast<int>(state.range(0)));
  const HexTopology& t = site.mesh.topology();
  const EdgeHandle start = t.quad_edges(site.centre)[0];
  std::vector<char> seen(t.edge_capacity(), 0);
  std::vector<EdgeHandle> queue;
  std::size_t edges = 0;
  for (auto _ : state) {
    queue.assign(1, start);
    seen[start.index()] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head)
      for (QuadHandle q : t.quads_at_edge(queue[head])) {
        const EdgeHandle next = t.quad_edges(q)[(t.local_edge(q, queue[head]) + 2) % 4];
        if (!seen[next.index()]) {
          seen[next.index()] = 1;
          queue.push_back(next);
        }
      }
    for (EdgeHandle e : queue) seen[e.index()] = 0;
    edges = queue.size();
  }
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["ns_per_edge"] = benchmark::Counter(static_cast<double>(edges),
                                                     benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_CentroidOfOneHex)->Arg(10)->Arg(100);
BENCHMARK(BM_FaceShrinkAndInverse)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FaceShrinkAndInverseWithoutDual)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AtomicPillowAndInverse)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AtomicPillowAndInverseOnALabelledBoundary)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenCollapseAndInverse)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenCollapseAndInverseWithoutDual)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenCollapsePatchAndInverse)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenCollapseSplittingAndInverse)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PillowOfTwoHexesAndUndo)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DiceSheetAndUndo)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ExtractSheetCheck)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RefineUniformly)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridOfTheRefinedSize)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SheetBreadthFirstSearch)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FaceShrinkInverseAndRefresh)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);
