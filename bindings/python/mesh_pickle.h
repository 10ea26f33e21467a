// Pickling a hexdual.Mesh (for multiprocessing, caches): its state as .ovm text, the lossless format, with
// what writing it back needs from the file it came from (label names, element type, file numbers).
//
// The mesh comes back as copy() followed by compact() leaves it: the same entities, positions, labels,
// names and file numbers, ids renumbered densely when entities had been deleted, and no history. Names
// travel as bytes, so that a file's names that are not UTF-8 survive as they do through read and write.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "python_mesh.h"

namespace hexdual::python {

namespace py = pybind11;

/// The state of a mesh: a tuple of plain Python objects (ints, bools, bytes, dicts, numpy arrays).
[[nodiscard]] py::tuple pickled_state(const PythonMesh& mesh);
/// The mesh such a tuple describes. Raises ValueError for anything that is not one (another tuple, or no
/// tuple at all), and ParseError for damaged mesh text.
[[nodiscard]] std::unique_ptr<PythonMesh> mesh_from_pickled_state(const py::object& state);

}  // namespace hexdual::python
