#include "mesh_pickle.h"

#include <pybind11/numpy.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "hexdual/io/ovm.h"

namespace hexdual::python {

namespace {

// Bumped when the tuple's layout changes, so that an old pickle is refused by name rather than misread.
constexpr int state_version = 1;
constexpr std::size_t state_size = 11;

py::bytes bytes(const std::string& s) { return {s.data(), s.size()}; }

std::string string_of(const py::handle& value) {
  if (!py::isinstance<py::bytes>(value)) throw py::value_error("bytes expected");
  return value.cast<std::string>();
}

template <class Key, class Value>
py::dict bytes_dict(const std::map<Key, Value>& map) {
  py::dict d;
  for (const auto& [key, value] : map) {
    if constexpr (std::is_same_v<Key, std::string>) d[bytes(key)] = value;
    else d[py::int_(key)] = bytes(value);
  }
  return d;
}

template <class Key, class Value>
std::map<Key, Value> map_of(const py::handle& value) {
  std::map<Key, Value> map;
  for (const auto& [key, item] : value.cast<py::dict>()) {
    if constexpr (std::is_same_v<Key, std::string>) map.emplace(string_of(key), item.template cast<Value>());
    else map.emplace(key.template cast<Key>(), string_of(item));
  }
  return map;
}

py::tuple numbers_state(const FileNumbers& numbers) {
  py::array_t<std::uint64_t> list(static_cast<py::ssize_t>(numbers.numbers.size()));
  std::copy(numbers.numbers.begin(), numbers.numbers.end(), list.mutable_data());
  return py::make_tuple(bytes(numbers.noun), numbers.first, list, numbers.count, numbers.retired);
}

// `entities`: how many the mesh has, which a list of numbers must match.
FileNumbers numbers_from_state(const py::handle& state, std::size_t entities) {
  const auto fields = state.cast<py::tuple>();
  if (fields.size() != 5) throw py::value_error("file numbers: 5 fields expected");
  FileNumbers numbers;
  numbers.noun = string_of(fields[0]);
  numbers.first = fields[1].cast<std::uint64_t>();
  const auto list = fields[2].cast<py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>>();
  if (list.ndim() != 1) throw py::value_error("file numbers: a 1-D array expected");
  numbers.numbers.assign(list.data(), list.data() + list.size());
  if (!numbers.numbers.empty() && numbers.numbers.size() != entities)
    throw py::value_error("file numbers: " + std::to_string(numbers.numbers.size()) + " for " +
                          std::to_string(entities) + " entities");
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
  return py::make_tuple(state_version, bytes(std::move(text).str()), bytes(source.format), bytes_dict(source.skipped),
                        bytes_dict(source.named_labels),
                        py::make_tuple(bytes_dict(names.vertices), bytes_dict(names.quads), bytes_dict(names.hexes)),
                        bytes(source.hex_element_type), numbers_state(source.vertex_numbers),
                        numbers_state(dense.hex_numbers()), source.vertex_numbers_are_ids, source.hex_numbers_are_ids);
}

std::unique_ptr<PythonMesh> mesh_from_pickled_state(const py::object& object) {
  const auto refuse = [](const std::string& why) {
    return py::value_error("not the state of a hexdual.Mesh of this version (" + why + ")");
  };
  if (!py::isinstance<py::tuple>(object)) throw refuse("a tuple of " + std::to_string(state_size) + " expected");
  const auto state = py::reinterpret_borrow<py::tuple>(object);
  if (state.size() != state_size) throw refuse("a tuple of " + std::to_string(state_size) + " expected");
  const py::object version = state[0];
  if (!py::isinstance<py::int_>(version) || py::isinstance<py::bool_>(version) || !version.equal(py::int_(state_version)))
    throw refuse("version " + std::to_string(state_version) + " expected: pickled by another hexdual?");
  ReadResult read;
  try {
    read = read_ovm(string_of(state[1]), "pickled hexdual.Mesh");
    ReadReport& source = read.report;
    source = ReadReport();  // the findings of the original's read were dropped by its compact()
    source.format = string_of(state[2]);
    source.skipped = map_of<std::string, std::size_t>(state[3]);
    source.named_labels = map_of<std::string, int>(state[4]);
    const auto names = state[5].cast<py::tuple>();
    if (names.size() != 3) throw py::value_error("label names: 3 maps expected");
    source.label_names = {map_of<int, std::string>(names[0]), map_of<int, std::string>(names[1]),
                          map_of<int, std::string>(names[2])};
    source.hex_element_type = string_of(state[6]);
    source.vertex_numbers = numbers_from_state(state[7], read.mesh.topology().num_vertices());
    source.hex_numbers = numbers_from_state(state[8], read.mesh.topology().num_hexes());
    if (!py::isinstance<py::bool_>(state[9]) || !py::isinstance<py::bool_>(state[10]))
      throw py::value_error("bools expected");
    source.vertex_numbers_are_ids = state[9].cast<bool>();
    source.hex_numbers_are_ids = state[10].cast<bool>();
  } catch (const py::value_error& error) {
    throw refuse(error.what());
  } catch (const py::cast_error& error) {
    throw refuse(error.what());
  } catch (const py::error_already_set& error) {  // e.g. None where a dict belongs: TypeError
    if (!error.matches(PyExc_TypeError)) throw;
    throw refuse(error.what());
  }
  return std::make_unique<PythonMesh>(std::move(read.mesh), std::move(read.report));
}

}  // namespace hexdual::python
