// The composition search's costs: the canonical form of one state, and states per second when expanding.
//
// The state: side 00a after two APs (12 hexes, a pillow: not a cell complex), the kind of state the search
// meets. Baselines in the same run: BM_FindIsomorphismFixingBoundary, the exact isomorphism test the
// canonical form replaces for deduplication (a canonical form is computed once per state, then compared by
// hashing; the ratio canonical / isomorphism says what one form costs in pairwise tests), and BM_CopyState,
// the copy of the mesh every move makes (the ratio expansion per move / copy is the search's overhead over
// the bare minimum). BM_ExpandState generates every legal move (AP, FS, OC and inverses), applies each to a
// copy and canonises the result; its counter states_per_second is the search's speed.
#include <benchmark/benchmark.h>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/search/boundary_labels.h"
#include "hexdual/search/canonical_form.h"
#include "hexdual/search/moves.h"

namespace {

using namespace hexdual;

HexMesh search_state() {
  HexMesh mesh = make_bern_flip_side("00a");
  for (int i = 0; i < 2; ++i) {
    const std::vector<Move> moves = legal_moves(mesh, OperationSet::parse("ap"));
    apply_move(mesh, moves.at(moves.size() / 2));
  }
  return mesh;
}

void BM_CopyState(benchmark::State& state) {
  const HexMesh mesh = search_state();
  for (auto _ : state) {
    HexMesh copy = mesh;
    benchmark::DoNotOptimize(copy);
  }
}

void BM_FindIsomorphismFixingBoundary(benchmark::State& state) {
  const HexMesh mesh = search_state();
  const HexMesh copy = mesh;
  for (auto _ : state) benchmark::DoNotOptimize(find_isomorphism_fixing_boundary(mesh, copy, 1e-9));
}

void BM_CanonicalForm(benchmark::State& state) {
  const HexMesh mesh = search_state();
  const BoundaryLabelling labelling(mesh);
  CanonicalFormer former;
  for (auto _ : state) benchmark::DoNotOptimize(former(mesh.topology(), labelling.labels(mesh)));
}

void BM_ExpandState(benchmark::State& state) {
  const HexMesh mesh = search_state();
  const BoundaryLabelling labelling(mesh);
  const OperationSet set;
  CanonicalFormer former;
  std::size_t produced = 0;
  for (auto _ : state) {
    for (const Move& move : legal_moves(mesh, set)) {
      HexMesh next = mesh;
      apply_move(next, move);
      benchmark::DoNotOptimize(former(next.topology(), labelling.labels(next)));
      ++produced;
    }
  }
  state.counters["states_per_second"] = benchmark::Counter(static_cast<double>(produced), benchmark::Counter::kIsRate);
}

void BM_LegalMovesOnly(benchmark::State& state) {
  const HexMesh mesh = search_state();
  const OperationSet set;
  for (auto _ : state) benchmark::DoNotOptimize(legal_moves(mesh, set));
}

BENCHMARK(BM_CopyState);
BENCHMARK(BM_FindIsomorphismFixingBoundary);
BENCHMARK(BM_CanonicalForm);
BENCHMARK(BM_LegalMovesOnly);
BENCHMARK(BM_ExpandState);

}  // namespace
