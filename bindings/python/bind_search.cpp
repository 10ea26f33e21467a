// The search for compositions: the shortest sequence of dual operations that turns one mesh into another
// with the same boundary.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "bindings.h"
#include "convert.h"
#include "hexdual/search/composition_search.h"

namespace hexdual::python {

void bind_search(py::module_& m) {
  m.def(
      "find_composition",
      [](const PythonMesh& a, const PythonMesh& b, const std::string& operations, int max_depth, double tolerance,
         std::size_t max_states, const std::function<void(double)>& progress) {
        // The search reads both meshes while it calls `progress`, which must not change them.
        const PythonMesh::Busy busy_a(a, "find_composition");
        std::optional<PythonMesh::Busy> busy_b;
        if (&b != &a) busy_b.emplace(b, "find_composition");
        if (max_depth < 0 || max_depth > 64) throw py::value_error("find_composition: max_depth must be in 0..64");
        if (!std::isfinite(tolerance) || tolerance < 0) throw py::value_error("find_composition: tolerance must be finite and >= 0");
        CompositionSearchOptions options;
        options.operations = OperationSet::parse(operations);
        options.max_depth = max_depth;
        options.tolerance = tolerance;
        options.max_states = max_states;
        options.progress = [report = interruptible(progress)](const SearchProgress& p) { report(p.fraction); };
        const CompositionResult result = find_composition(a.mesh(), b.mesh(), options);
        py::dict d;
        d["found"] = result.found;
        std::vector<std::string> moves;
        for (const Move& move : result.moves) moves.push_back(script_line(move));
        d["moves"] = moves;
        d["exhausted_depth"] = result.exhausted_depth;
        d["states"] = result.forward_states + result.backward_states;
        d["moves_applied"] = result.moves_applied;
        d["seconds"] = result.seconds;
        return d;
      },
      py::arg("a"), py::arg("b"), py::arg("operations") = "ap,fs,oc", py::arg("max_depth") = 8,
      py::arg("tolerance") = 1e-9, py::arg("max_states") = 3'000'000, py::arg("progress") = nullptr,
      R"doc(The shortest sequence of dual operations (of `operations`: ap, fs, oc, oc-patch) that turns a into
a mesh isomorphic to b with the boundary fixed, by a search from both ends. Returns a dict: found, moves (script
lines that a.apply_script() replays when there are any), exhausted_depth (no sequence of this many or fewer exists, when not found),
states, moves_applied, seconds.)doc");
}

}  // namespace hexdual::python
