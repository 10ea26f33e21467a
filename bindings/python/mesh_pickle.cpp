#include "mesh_pickle.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <utility>

#include "hexdual/io/ovm.h"

namespace hexdual::python {

namespace {

// Bumped when the tuple's layout changes, so that an old pickle is refused by name rather than misread.
constexpr int state_version = 1;
constexpr py::ssize_t state_size = 11;

py::tuple numbers_state(const FileNumbers& numbers) {
  py::array_t<std::uint64_t> list(static_cast<py::ssize_t>(numbers.numbers.size()));
  std::copy(numbers.numbers.begin(), numbers.numbers.end(), list.mutable_data());
  return py::make_tuple(numbers.noun, numbers.first, list, numbers.count, numbers.retired);
}

FileNumbers numbers_from_state(const py::handle& state) {
  const auto fields = state.cast<py::tuple>();
  if (fields.size() != 5) throw py::value_error("file numbers: 5 fields expected");
  FileNumbers numbers;
  numbers.noun = fields[0].cast<std::string>();
  numbers.first = fields[1].cast<std::uint64_t>();
  const auto list = fields[2].cast<py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>>();
  if (list.ndim() != 1) throw py::value_error("file numbers: a 1-D array expected");
  numbers.numbers.assign(list.data(), list.data() + list.size());
  numbers.count = fields[3].cast<std::size_t>();
  numbers.retired = fields[4].cast<std::uint64_t>();
  return numbers;
}

}  // namespace

py::tuple pickled_state(const PythonMesh& mesh) {
  // Dense first: .ovm numbers the live entities 0, 1, ..., and the file numbers must follow them.
  PythonMesh dense(mesh);
  dense.compact();
  std::ostringstream text;
  write_ovm(text, dense.mesh());
  const ReadReport& source = dense.source();
  const LabelNames& names = source.label_names;
  return py::make_tuple(state_version, py::bytes(std::move(text).str()), source.format, source.skipped,
                        source.named_labels, py::make_tuple(names.vertices, names.quads, names.hexes),
                        source.hex_element_type, numbers_state(source.vertex_numbers),
                        numbers_state(dense.hex_numbers()), source.vertex_numbers_are_ids,
                        source.hex_numbers_are_ids);
}

std::unique_ptr<PythonMesh> mesh_from_pickled_state(const py::tuple& state) {
  if (state.size() != state_size || !py::isinstance<py::int_>(state[0]) || state[0].cast<int>() != state_version)
    throw py::value_error("not the state of a hexdual.Mesh of this version (pickled by another hexdual?)");
  ReadReport source;
  try {
    source.format = state[2].cast<std::string>();
    source.skipped = state[3].cast<std::map<std::string, std::size_t>>();
    source.named_labels = state[4].cast<std::map<std::string, int>>();
    const auto names = state[5].cast<py::tuple>();
    if (names.size() != 3) throw py::value_error("label names: 3 maps expected");
    source.label_names = {names[0].cast<std::map<int, std::string>>(), names[1].cast<std::map<int, std::string>>(),
                          names[2].cast<std::map<int, std::string>>()};
    source.hex_element_type = state[6].cast<std::string>();
    source.vertex_numbers = numbers_from_state(state[7]);
    source.hex_numbers = numbers_from_state(state[8]);
    source.vertex_numbers_are_ids = state[9].cast<bool>();
    source.hex_numbers_are_ids = state[10].cast<bool>();
  } catch (const py::cast_error& error) {
    throw py::value_error(std::string("not the state of a hexdual.Mesh: ") + error.what());
  }
  const auto text = state[1].cast<py::bytes>().cast<std::string>();
  ReadResult read = read_ovm(text, "pickled hexdual.Mesh");
  // The findings of the read that made the original were dropped with its first edit or by compact().
  return std::make_unique<PythonMesh>(std::move(read.mesh), std::move(source));
}

}  // namespace hexdual::python
