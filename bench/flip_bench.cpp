// Time per flip inside a grid: the (2,1)-(1,2) flip at the centre of a 10^3-hex and a 10^6-hex grid and the
// (1,2)-(2,1) flip back, each found with --at-style containment (find_flip_places around one hex) and run
// in lockstep with its canonical side (apply_flip). The goal: the time per flip does not depend on the
// mesh size. Baseline in the same run: BM_FaceShrinkAndInverse, one dual operation and its inverse at the
// same place (the flips are 6 operations each way, plus an isomorphism check per step).
#include <benchmark/benchmark.h>

#include "hexdual/flip/apply_flip.h"
#include "hexdual/flip/flip_place.h"
#include "hexdual/generate/grid.h"
#include "hexdual/ops/face_shrink.h"

namespace {

using namespace hexdual;

HexHandle centre_hex(int n) {
  const int m = n / 2;
  return HexHandle(static_cast<std::uint32_t>(m + n * (m + n * m)));
}

void BM_FaceShrinkAndInverse(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  HexMesh mesh = make_grid({.nx = n, .ny = n, .nz = n});
  const HexHandle a = centre_hex(n), b(a.index() + 1);
  QuadHandle f;
  for (QuadHandle q : mesh.topology().hex_quads(a))
    if (mesh.topology().local_face(b, q) >= 0) f = q;
  // The builder sizes every array exactly, so the first edit grows them all (one copy of the mesh): do it
  // before timing.
  f = face_shrink_inverse(mesh, face_shrink(mesh, f).created_quads[0]).created_quads[0];
  for (auto _ : state) {
    const TopologyChange shrink = face_shrink(mesh, f);
    f = face_shrink_inverse(mesh, shrink.created_quads[0]).created_quads[0];
  }
}

void BM_Flip21AndBack(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  HexMesh mesh = make_grid({.nx = n, .ny = n, .nz = n});
  HexHandle at = centre_hex(n);
  auto flip_and_back = [&] {
    const HexHandle c[] = {at};
    const FlipResult there = apply_flip(mesh, find_flip_places(mesh, "21", c).front());
    at = apply_flip(mesh, find_flip_places(mesh, "12", there.hexes).front()).hexes.front();
  };
  flip_and_back();  // warm up, as above
  for (auto _ : state) {
    const HexHandle c[] = {at};
    const FlipResult there = apply_flip(mesh, find_flip_places(mesh, "21", c).front());
    const FlipResult back = apply_flip(mesh, find_flip_places(mesh, "12", there.hexes).front());
    at = back.hexes.front();
  }
  state.counters["ns_per_flip"] =
      benchmark::Counter(2, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_FaceShrinkAndInverse)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Flip21AndBack)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
