// libFuzzer target: operation scripts (as `hexdual apply --script` reads them) on small meshes. The first
// byte picks the mesh, the rest is the script. Whatever it says, each call either applies or throws, never
// crashes or hangs; a refused call (refused by its checks or rolled back by all_or_nothing) leaves the mesh
// exactly as it was; an applied one leaves the kernel consistent (incidences both ways, no dangling entity;
// not a cell complex, which an atomic pillow leaves), and the journal's undo and redo give back the states before and after it
// exactly, right away and at the end through the whole history, as does taking back the last step; and the
// applied calls run as one script in steps give what they give one by one. A violation aborts, which
// libFuzzer reports with the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "hexdual/generate/grid.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/journal.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/ops/refine_uniformly.h"
#include "hexdual/validate/validate.h"
#include "mesh_fingerprint.h"

namespace {

using namespace hexdual;
using test::fingerprint;

// Larger meshes are not grown further (a few dicings of 1000 could otherwise ask for gigabytes).
constexpr std::size_t max_hexes = 4000;

HexMesh start_mesh(std::uint8_t choice) {
  switch (choice % 4) {
    case 0: return make_grid({.nx = 2, .ny = 2, .nz = 2});
    case 1: return make_grid({.nx = 3, .ny = 2, .nz = 2, .jitter = 0.1, .seed = 5, .label_sides = true});
    case 2: return make_grid({.nx = 1, .ny = 1, .nz = 1});
    default: {
      // An atomic pillow's state: two hexes on one set of vertices sharing 5 quads.
      HexMesh mesh = make_grid({.nx = 2, .ny = 1, .nz = 1});
      (void)apply_operation(mesh, parse_operation("ap quad@1,0.5,0.5"));
      return mesh;
    }
  }
}

// A refinement whose result would have more than max_refined_hexes (4000 hexes into 10^3 each would ask for
// gigabytes, and a few thousand hexes checked after each step under the sanitizers take seconds); counts it
// cannot take are left to refine_uniformly to refuse.
constexpr std::size_t max_refined_hexes = 1000;
bool refines_too_far(const HexMesh& mesh, const OperationCall& call) {
  if (call.name != "refine" || !call.parts || *call.parts < 2 || *call.parts > max_refine_parts) return false;
  const auto parts = static_cast<std::size_t>(*call.parts);
  return mesh.topology().num_hexes() * parts * parts * parts > max_refined_hexes;
}

[[noreturn]] void fail(const std::string& what, const std::string& call) {
  std::fprintf(stderr, "fuzz_apply_script: %s after \"%s\"\n", what.c_str(), call.c_str());
  std::abort();
}

void expect_consistent(const HexMesh& mesh, const std::string& call) {
  static const std::vector<std::string> codes{
      "dead-handle",        "edge-repeated-vertex", "quad-repeated-vertex",      "hex-repeated-vertex",
      "quad-edge-mismatch", "hex-face-mismatch",    "quad-hex-mismatch",         "upward-incidence-mismatch",
      "dangling-vertex",    "dangling-edge",        "dangling-quad"};
  const ValidationReport report = validate(mesh, {.max_findings_per_code = 1, .check_geometry = false});
  for (const std::string& code : codes)
    if (report.has(code)) fail("an inconsistent kernel (" + code + ")", call);
}

// The applied calls run again on a fresh mesh, one by one and as one run in steps (as Mesh.apply_script
// runs a script): the same state, labels included.
void expect_script_in_steps_is_lines_one_by_one(std::uint8_t choice, const std::vector<const OperationCall*>& calls) {
  if (calls.empty()) return;
  HexMesh one_by_one = start_mesh(choice);
  for (const OperationCall* call : calls) (void)apply_operation(one_by_one, *call);
  HexMesh in_steps = start_mesh(choice);
  try {
    (void)all_or_nothing_in_steps(in_steps, [&] {
      for (const OperationCall* call : calls) (void)apply_operation(in_steps, *call);
      return calls.size();
    });
  } catch (const std::exception& error) {
    fail(std::string("the script in steps refused what its lines took (") + error.what() + ")", calls.back()->text);
  }
  if (fingerprint(in_steps) != fingerprint(one_by_one)) fail("the script in steps differs from its lines one by one", calls.back()->text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::vector<OperationCall> calls;
  try {
    calls = parse_script(std::string_view(reinterpret_cast<const char*>(data) + 1, size - 1));
  } catch (const std::invalid_argument&) {
    return 0;  // a script it cannot parse is refused as a whole
  }
  HexMesh mesh = start_mesh(data[0]);
  Journal journal;
  std::vector<std::string> states{fingerprint(mesh)};  // after each applied step
  std::vector<std::string> texts{""};
  const OperationCall* last_call = nullptr;
  std::vector<const OperationCall*> applied;
  for (const OperationCall& call : calls) {
    if (mesh.topology().num_hexes() > max_hexes) break;
    if (refines_too_far(mesh, call)) continue;
    const std::string before = fingerprint(mesh);
    try {
      (void)journal.apply(mesh, call.text, [&] { return apply_operation(mesh, call); });
    } catch (const OperationError&) {
      if (fingerprint(mesh) != before) fail("a refused call changed the mesh", call.text);
      continue;
    } catch (const std::invalid_argument&) {
      if (fingerprint(mesh) != before) fail("a refused call changed the mesh", call.text);
      continue;
    }
    expect_consistent(mesh, call.text);
    const std::string after = fingerprint(mesh);
    journal.undo(mesh);
    if (fingerprint(mesh) != before) fail("undo did not give the state before back", call.text);
    expect_consistent(mesh, "undo of " + call.text);
    journal.redo(mesh);
    if (fingerprint(mesh) != after) fail("redo did not give the state after back", call.text);
    expect_consistent(mesh, "redo of " + call.text);
    states.push_back(after);
    texts.push_back(call.text);
    last_call = &call;
    applied.push_back(&call);
  }
  expect_script_in_steps_is_lines_one_by_one(data[0], applied);
  // The whole history, back and forth.
  for (std::size_t i = states.size() - 1; i > 0; --i) {
    journal.undo(mesh);
    if (fingerprint(mesh) != states[i - 1]) fail("undoing the history did not give the state before back", texts[i]);
  }
  for (std::size_t i = 1; i < states.size(); ++i) {
    journal.redo(mesh);
    if (fingerprint(mesh) != states[i]) fail("redoing the history did not give the state after back", texts[i]);
  }
  // The last step undone and applied again drops the undone one from the redo history; taking the new one
  // back gives the state before and that redo step back, which redoes the original exactly.
  if (states.size() >= 2) {
    journal.undo(mesh);
    const std::string before = states[states.size() - 2];
    bool applied = true;
    try {
      (void)journal.apply(mesh, "again", [&] { return apply_operation(mesh, *last_call); });
    } catch (const std::exception&) {
      applied = false;  // the same call on the same state, only its new handles differ: may not be refused
    }
    if (!applied) fail("the same call on the same state was refused", texts.back());
    if (journal.take_back(mesh) != 1) fail("take_back did not give back the redo step it dropped", texts.back());
    if (fingerprint(mesh) != before) fail("take_back did not give the state before back", texts.back());
    journal.redo(mesh);
    if (fingerprint(mesh) != states.back()) fail("redo after take_back did not give the state after back", texts.back());
  }
  return 0;
}
