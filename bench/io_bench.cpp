// Reading and writing a MEDIT .mesh and an Abaqus .inp of an n^3 grid, in memory (no disk): ns per hex and
// MB/s.
//
// BM_ReadMedit parses the text and builds every adjacency; BM_WriteMedit formats it. The baseline in the same
// run is BM_ScanText, one pass over the same bytes counting newlines: the least any reader does.
// BM_ReadAbaqus and BM_WriteAbaqus do the same for the .inp (its baseline: BM_ReadMedit).
// bench/compare_meshio.sh runs these with the time meshio takes to read the same file.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <sstream>
#include <vector>

#include "hexdual/generate/grid.h"
#include "hexdual/io/abaqus.h"
#include "hexdual/io/medit.h"

namespace {

using ReadFunction = hexdual::ReadResult (*)(std::string_view, const std::string&, const hexdual::ReadOptions&);
using WriteFunction = void (*)(std::ostream&, const hexdual::HexMesh&, const hexdual::WriteOptions&);

// The grid as the text `Write` makes of it, built once per process and format: the benchmarks share it.
template <WriteFunction Write>
const std::string& text_of_grid(int n) {
  static std::string text;
  static int built_for = -1;
  if (built_for != n) {
    hexdual::GridOptions options;
    options.nx = options.ny = options.nz = n;
    std::ostringstream out;
    Write(out, hexdual::make_grid(options), {});
    text = out.str();
    built_for = n;
  }
  return text;
}

const std::string& grid_text(int n) { return text_of_grid<hexdual::write_medit>(n); }

void set_counters(benchmark::State& state, double hexes, double bytes) {
  state.counters["ns_per_hex"] =
      benchmark::Counter(hexes, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["MB_per_s"] = benchmark::Counter(bytes / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ScanText(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string& text = grid_text(n);
  for (auto _ : state) benchmark::DoNotOptimize(std::count(text.begin(), text.end(), '\n'));
  set_counters(state, double(n) * n * n, static_cast<double>(text.size()));
}

// Reads the grid as `Write` writes it, with `Read`: the parse and every adjacency.
template <ReadFunction Read, WriteFunction Write, const char* Name>
void read_grid(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string& text = text_of_grid<Write>(n);
  for (auto _ : state) {
    hexdual::ReadResult result = Read(text, Name, {});
    benchmark::DoNotOptimize(result.mesh.topology().num_hexes());
  }
  set_counters(state, double(n) * n * n, static_cast<double>(text.size()));
}

template <WriteFunction Write>
void write_grid(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  hexdual::GridOptions options;
  options.nx = options.ny = options.nz = n;
  const hexdual::HexMesh mesh = hexdual::make_grid(options);
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream out;
    Write(out, mesh, {});
    bytes = out.str().size();
    benchmark::DoNotOptimize(bytes);
  }
  set_counters(state, double(n) * n * n, static_cast<double>(bytes));
}

constexpr char medit_name[] = "grid.mesh";
constexpr char abaqus_name[] = "grid.inp";

void BM_ReadMedit(benchmark::State& state) { read_grid<hexdual::read_medit, hexdual::write_medit, medit_name>(state); }
void BM_WriteMedit(benchmark::State& state) { write_grid<hexdual::write_medit>(state); }
void BM_ReadAbaqus(benchmark::State& state) { read_grid<hexdual::read_abaqus, hexdual::write_abaqus, abaqus_name>(state); }
void BM_WriteAbaqus(benchmark::State& state) { write_grid<hexdual::write_abaqus>(state); }

}  // namespace

BENCHMARK(BM_ScanText)->Arg(100)->Unit(benchmark::kMillisecond);
// Three single reads, and their best as the "_min" aggregate: compare_meshio.sh takes meshio's best of three
// too (the first read of a process also pays for the memory it is the first to touch).
BENCHMARK(BM_ReadMedit)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
BENCHMARK(BM_WriteMedit)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ReadAbaqus)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WriteAbaqus)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(3);
