// The parts of the hexdual Python module, one per layer of the library; module.cpp calls each in turn.
#pragma once

#include <pybind11/pybind11.h>

#include "python_mesh.h"

namespace hexdual::python {

namespace py = pybind11;

using MeshClass = py::class_<PythonMesh>;

void bind_errors(py::module_& m);
MeshClass bind_mesh(py::module_& m);                    // Mesh, reading, writing, generating
void bind_validate(py::module_& m, MeshClass& mesh);    // validate, statistics, isomorphism
void bind_geometry(py::module_& m, MeshClass& mesh);    // quality measures, smoothing
void bind_dual(py::module_& m, MeshClass& mesh);        // sheets, chords, sheet diagrams
void bind_operations(py::module_& m, MeshClass& mesh);  // AP, OC, FS and inverses, scripts
void bind_flips(py::module_& m, MeshClass& mesh);       // Bern's flips
void bind_search(py::module_& m);                       // compositions of operations

}  // namespace hexdual::python
