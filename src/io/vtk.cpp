#include "hexdual/io/vtk.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <bit>
#include <cstring>
#include <optional>
#include <ostream>

#include "text_cursor.h"
#include "vertex_lists.h"

namespace hexdual {

namespace {

using detail::iequals;
using detail::TextCursor;

constexpr int vtk_quad = 9;
constexpr int vtk_hexahedron = 12;

const char* cell_type_name(std::int64_t type) {
  switch (type) {
    case 1: return "vertex";
    case 2: return "poly_vertex";
    case 3: return "line";
    case 4: return "poly_line";
    case 5: return "triangle";
    case 6: return "triangle_strip";
    case 7: return "polygon";
    case 8: return "pixel";
    case 9: return "quad";
    case 10: return "tetra";
    case 11: return "voxel";
    case 13: return "wedge";
    case 14: return "pyramid";
    case 21: return "quadratic_edge";
    case 22: return "quadratic_triangle";
    case 23: return "quadratic_quad";
    case 24: return "quadratic_tetra";
    case 25: return "quadratic_hexahedron";
    case 26: return "quadratic_wedge";
    case 27: return "quadratic_pyramid";
    case 29: return "triquadratic_hexahedron";
    default: return "other";
  }
}

// A data type of the legacy format and how many bytes it takes in BINARY files.
struct DataType {
  std::string_view name;
  std::size_t bytes;
  bool is_real;
  bool is_signed;
};

// vtkIdType: VTK's own writer stores it as a 32-bit int (and its reader reads it so).
constexpr std::array<DataType, 18> data_types{{
    {"unsigned_char", 1, false, false},
    {"char", 1, false, true},
    {"signed_char", 1, false, true},
    {"vtkIdType", 4, false, true},
    {"unsigned_short", 2, false, false},
    {"short", 2, false, true},
    {"unsigned_int", 4, false, false},
    {"int", 4, false, true},
    {"unsigned_long", 8, false, false},
    {"long", 8, false, true},
    {"vtktypeint8", 1, false, true},
    {"vtktypeuint8", 1, false, false},
    {"vtktypeint32", 4, false, true},
    {"vtktypeuint32", 4, false, false},
    {"vtktypeint64", 8, false, true},
    {"vtktypeuint64", 8, false, false},
    {"float", 4, true, true},
    {"double", 8, true, true},
}};

// Names of cell (and point) fields whose values are labels.
bool is_label_name(std::string_view name) {
  for (std::string_view known : {"label", "labels", "material", "materials", "gmsh:physical", "CellEntityIds",
                                 "medit:ref", "ref", "region", "MaterialIds", "material_id", "attribute"})
    if (iequals(name, known)) return true;
  return false;
}

std::uint64_t big_endian_bits(const char* bytes, std::size_t size) {
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < size; ++i) bits = (bits << 8) | static_cast<unsigned char>(bytes[i]);
  return bits;
}

template <class T>
T decode_binary(const char* bytes, const DataType& type) {
  const std::uint64_t bits = big_endian_bits(bytes, type.bytes);
  if (type.is_real) {
    const double value = type.bytes == 4 ? double{std::bit_cast<float>(static_cast<std::uint32_t>(bits))}
                                         : std::bit_cast<double>(bits);
    if constexpr (std::is_floating_point_v<T>) return value;
    return static_cast<T>(value);  // only reached for integer arrays stored as reals; callers check
  }
  if (type.is_signed && type.bytes < 8) {
    const std::uint64_t sign = std::uint64_t{1} << (8 * type.bytes - 1);
    return static_cast<T>(static_cast<std::int64_t>((bits ^ sign) - sign));
  }
  return static_cast<T>(static_cast<std::int64_t>(bits));
}

enum class Attached { none, points, cells };

class VtkReader {
 public:
  VtkReader(std::string_view text, const std::string& source, const ReadOptions& options)
      : cursor_(text, source, options) {}

  ReadResult read() {
    read_header();
    while (true) {
      cursor_.skip_space();
      const std::size_t keyword_line = cursor_.line();
      const std::string_view keyword = cursor_.next_token();
      if (keyword.empty()) break;
      if (!read_section(keyword)) {
        if (!cell_types_seen_)
          cursor_.fail_at(keyword_line, "unknown VTK keyword '" + TextCursor::printable(keyword) + "'");
        report_.skipped[fmt::format("vtk data after unknown keyword '{}'", TextCursor::printable(keyword))] += 1;
        break;
      }
    }
    cursor_.finish_progress();
    return finish();
  }

 private:
  // ---- header -----------------------------------------------------------------------------------------
  void read_header() {
    const std::string_view first = cursor_.rest_of_line();
    if (!first.starts_with("# vtk DataFile Version"))
      cursor_.fail_at(1, "not a legacy VTK file: the first line must start with '# vtk DataFile Version'");
    cursor_.rest_of_line();  // the title
    const std::string_view mode = cursor_.expect_token("ASCII or BINARY");
    if (iequals(mode, "BINARY")) binary_ = true;
    else if (!iequals(mode, "ASCII")) cursor_.fail("expected ASCII or BINARY, found '" + TextCursor::printable(mode) + "'");
    expect_keyword("DATASET");
    const std::string_view dataset = cursor_.expect_token("the dataset type");
    if (!iequals(dataset, "UNSTRUCTURED_GRID"))
      cursor_.fail("only DATASET UNSTRUCTURED_GRID holds hexes, found DATASET " + TextCursor::printable(dataset));
  }

  void expect_keyword(std::string_view keyword) {
    const std::string_view token = cursor_.expect_token(keyword);
    if (!iequals(token, keyword))
      cursor_.fail("expected " + std::string(keyword) + ", found '" + TextCursor::printable(token) + "'");
  }

  // ---- sections ---------------------------------------------------------------------------------------
  bool read_section(std::string_view keyword) {
    if (iequals(keyword, "POINTS")) read_points();
    else if (iequals(keyword, "CELLS")) read_cells();
    else if (iequals(keyword, "CELL_TYPES")) read_cell_types();
    else if (iequals(keyword, "CELL_DATA")) start_data(Attached::cells);
    else if (iequals(keyword, "POINT_DATA")) start_data(Attached::points);
    else if (iequals(keyword, "FIELD")) read_field();
    else if (iequals(keyword, "METADATA")) skip_metadata();
    else if (attached_ != Attached::none) return read_attribute(keyword);
    else return false;
    return true;
  }

  void read_points() {
    if (points_seen_) cursor_.fail("a second POINTS section");
    points_seen_ = true;
    const std::size_t count = cursor_.read_count("the number of points", 1);
    const DataType& type = read_data_type();
    const std::vector<double> coordinates = read_array<double>(checked_product(count, 3), type, "point coordinates");
    points_.reserve(count);
    for (std::size_t i = 0; i < count; ++i) points_.emplace_back(coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]);
  }

  void read_cells() {
    if (cells_seen_) cursor_.fail("a second CELLS section");
    cells_seen_ = true;
    cells_line_ = cursor_.line();
    const std::size_t first = cursor_.read_count("the number of cells", 1);
    const std::size_t size = cursor_.read_count("the size of the cell list", 1);
    if (binary_) cursor_.rest_of_line();
    if (next_is_keyword("OFFSETS")) read_offsets_and_connectivity(first, size);
    else read_counted_cells(first, size);
  }

  bool next_is_keyword(std::string_view keyword) {
    if (binary_) return cursor_.starts_with(keyword);
    return iequals(cursor_.peek_token(), keyword);
  }

  // The classic layout: each cell is its point count followed by its points.
  void read_counted_cells(std::size_t count, std::size_t size) {
    IntegerSource list(*this, size, int32_type, "the cell list");
    one_cell_a_line_ = !binary_;  // until a cell starts elsewhere than on the line after the one before
    offsets_.reserve(std::min(count + 1, size + 1));
    offsets_.push_back(0);
    for (std::size_t cell = 0; cell < count; ++cell) {
      if (list.done()) fail_in_cells(fmt::format("the cell list ends in cell {} of {}", cell, count));
      const std::int64_t points = list.next();
      if (cell == 0) first_cell_line_ = cursor_.line();
      one_cell_a_line_ = one_cell_a_line_ && cursor_.line() == first_cell_line_ + cell;
      if (points < 0 || static_cast<std::uint64_t>(points) > list.left())
        fail_in_cells(fmt::format("cell {} claims {} points, more than the cell list holds", cell, points));
      for (std::int64_t k = 0; k < points; ++k) connectivity_.push_back(point_index(list.next(), cell));
      offsets_.push_back(connectivity_.size());
    }
    if (!list.done())
      fail_in_cells(fmt::format("the cell list has {} numbers, but its {} cells use {}", size, count, size - list.left()));
  }

  // The line of cell `cell`'s entry when it is known (ASCII, each cell starting on a line of its own, as
  // writers write them), else the CELLS line.
  [[nodiscard]] std::size_t line_of_cell(std::size_t cell) const {
    return one_cell_a_line_ ? first_cell_line_ + cell : cells_line_;
  }

  // The VTK 5.1 layout: OFFSETS then CONNECTIVITY arrays.
  void read_offsets_and_connectivity(std::size_t offset_count, std::size_t size) {
    if (offset_count == 0) cursor_.fail("CELLS with OFFSETS needs at least one offset");
    expect_keyword("OFFSETS");
    const DataType& offset_type = read_data_type();
    const std::vector<std::int64_t> offsets = read_array<std::int64_t>(offset_count, offset_type, "cell offsets");
    if (offsets.front() != 0) fail_in_cells("the first cell offset must be 0");
    for (std::size_t i = 1; i < offsets.size(); ++i)
      if (offsets[i] < offsets[i - 1] || static_cast<std::uint64_t>(offsets[i]) > size)
        fail_in_cells(fmt::format("cell offset {} ({}) is out of order or past the connectivity", i, offsets[i]));
    if (static_cast<std::uint64_t>(offsets.back()) != size) fail_in_cells("the last cell offset must equal the connectivity size");
    expect_keyword("CONNECTIVITY");
    const DataType& connectivity_type = read_data_type();
    IntegerSource list(*this, size, connectivity_type, "cell connectivity");
    offsets_.assign(offsets.begin(), offsets.end());
    connectivity_.reserve(size);
    for (std::size_t cell = 0; cell + 1 < offsets.size(); ++cell)
      for (auto k = offsets[cell]; k < offsets[cell + 1]; ++k) connectivity_.push_back(point_index(list.next(), cell));
  }

  // The integers of one array, from ASCII tokens (so that errors name their line) or from a binary block.
  class IntegerSource {
   public:
    IntegerSource(VtkReader& reader, std::size_t count, const DataType& type, const std::string& what)
        : reader_(reader), type_(type), what_(what), left_(count) {
      if (type.is_real) reader.cursor_.fail(what + " must have an integer type, not " + std::string(type.name));
      reader.cursor_.check_count_fits(count, reader.binary_ ? type.bytes : 2, what);
      if (reader.binary_) bytes_ = reader.cursor_.take_bytes(count * type.bytes, what);
    }
    [[nodiscard]] bool done() const { return left_ == 0; }
    [[nodiscard]] std::size_t left() const { return left_; }
    std::int64_t next() {
      --left_;
      if (!reader_.binary_) return reader_.cursor_.read_integer<std::int64_t>(what_);
      const auto value = decode_binary<std::int64_t>(bytes_.data() + at_, type_);
      at_ += type_.bytes;
      return value;
    }

   private:
    VtkReader& reader_;
    const DataType& type_;
    std::string what_;
    std::size_t left_;
    std::string_view bytes_;
    std::size_t at_ = 0;
  };

  static constexpr DataType int32_type{"int", 4, false, true};

  // In ASCII the cursor is on the offending number; in BINARY only the CELLS line is known.
  [[noreturn]] void fail_in_cells(const std::string& message) const {
    if (binary_) cursor_.fail_at(cells_line_, message);
    cursor_.fail(message);
  }

  std::uint32_t point_index(std::int64_t index, std::size_t cell) {
    if (index < 0 || index >= std::int64_t{0xffffffff} || (points_seen_ && static_cast<std::uint64_t>(index) >= points_.size()))
      fail_in_cells(fmt::format("cell {} refers to point {}, but there are {} points (VTK indices are 0-based)", cell,
                                index, points_.size()));
    return static_cast<std::uint32_t>(index);
  }

  [[nodiscard]] std::size_t num_cells() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }

  void read_cell_types() {
    if (!cells_seen_) cursor_.fail("CELL_TYPES before CELLS");
    if (cell_types_seen_) cursor_.fail("a second CELL_TYPES section");
    cell_types_seen_ = true;
    const std::size_t count = cursor_.read_count("the number of cell types", 1);
    if (count != num_cells()) cursor_.fail(fmt::format("CELL_TYPES has {} entries but CELLS has {} cells", count, num_cells()));
    if (binary_) cursor_.rest_of_line();
    cell_types_ = read_array<std::int64_t>(count, int32_type, "cell types");
  }

  // ---- point and cell data ----------------------------------------------------------------------------
  void start_data(Attached attached) {
    const std::size_t count = cursor_.read_count(attached == Attached::cells ? "CELL_DATA count" : "POINT_DATA count", 0);
    const std::size_t expected = attached == Attached::cells ? num_cells() : points_.size();
    if (count != expected)
      cursor_.fail(fmt::format("{} {} does not match the {} {}", attached == Attached::cells ? "CELL_DATA" : "POINT_DATA",
                               count, expected, attached == Attached::cells ? "cells" : "points"));
    attached_ = attached;
    attached_count_ = count;
  }

  bool read_attribute(std::string_view keyword) {
    if (iequals(keyword, "SCALARS")) read_scalars();
    else if (iequals(keyword, "VECTORS") || iequals(keyword, "NORMALS")) skip_typed_attribute(3, keyword);
    else if (iequals(keyword, "TENSORS")) skip_typed_attribute(9, keyword);
    else if (iequals(keyword, "TENSORS6")) skip_typed_attribute(6, keyword);
    else if (iequals(keyword, "GLOBAL_IDS") || iequals(keyword, "PEDIGREE_IDS")) skip_typed_attribute(1, keyword);
    else if (iequals(keyword, "TEXTURE_COORDINATES")) skip_texture_coordinates();
    else if (iequals(keyword, "COLOR_SCALARS")) skip_color_scalars();
    else if (iequals(keyword, "LOOKUP_TABLE")) skip_lookup_table();
    else return false;
    return true;
  }

  void read_scalars() {
    const std::string name(cursor_.expect_token("the SCALARS name"));
    const std::string type_name(cursor_.expect_token("the SCALARS data type"));
    const std::string_view rest = cursor_.rest_of_line();
    std::size_t components = 1;
    if (const auto digits = rest.find_first_not_of(" \t"); digits != std::string_view::npos) {
      const auto [end, error] = std::from_chars(rest.data() + digits, rest.data() + rest.size(), components);
      if (error != std::errc() || components < 1 || components > 4) cursor_.fail_at(cursor_.line() - 1, "bad SCALARS component count");
    }
    if (next_is_keyword("LOOKUP_TABLE")) {
      cursor_.next_token();
      cursor_.expect_token("the lookup table name");
      if (binary_) cursor_.rest_of_line();
    }
    const DataType& type = find_data_type(type_name);
    const std::size_t count = checked_product(attached_count_, components);
    if (components == 1 && !type.is_real && is_numbers_name(name))
      return take_numbers(read_array<std::int64_t>(count, type, "SCALARS " + name), name, "SCALARS");
    const std::vector<double> values = read_array<double>(count, type, "SCALARS " + name);
    if (!(components == 1 && is_label_name(name) && take_labels(values, name))) note_skipped("SCALARS", name);
  }

  void read_field() {
    cursor_.expect_token("the FIELD name");
    const std::size_t arrays = cursor_.read_count("the number of FIELD arrays", 1);
    if (binary_) cursor_.rest_of_line();
    for (std::size_t i = 0; i < arrays; ++i) {
      const std::string name(cursor_.expect_token("a FIELD array name"));
      const std::size_t components = cursor_.read_count("the FIELD array's component count", 0);
      const std::size_t tuples = cursor_.read_count("the FIELD array's tuple count", 0);
      if (is_string_type(cursor_.peek_token())) {
        cursor_.next_token();
        skip_strings(checked_product(components, tuples), "FIELD array " + name);
        note_skipped("FIELD array of strings", name);
      } else {
        read_field_array(name, components, tuples);
      }
      if (next_is_keyword_after_space("METADATA")) {
        cursor_.next_token();
        skip_metadata();
      }
    }
  }

  // A numeric FIELD array: the labels when it is one, else read past.
  void read_field_array(const std::string& name, std::size_t components, std::size_t tuples) {
    const DataType& type = read_data_type();
    if (components == 1 && tuples == attached_count_ && !type.is_real && is_numbers_name(name))
      return take_numbers(read_array<std::int64_t>(tuples, type, "FIELD array " + name), name, "FIELD array");
    const std::vector<double> values = read_array<double>(checked_product(components, tuples), type, "FIELD array " + name);
    if (!(components == 1 && attached_ != Attached::none && tuples == attached_count_ && is_label_name(name) &&
          take_labels(values, name)))
      note_skipped("FIELD array", name);
  }

  bool next_is_keyword_after_space(std::string_view keyword) { return iequals(cursor_.peek_token(), keyword); }

  // METADATA blocks (VTK 5.1) end at an empty line.
  void skip_metadata() {
    cursor_.rest_of_line();
    while (cursor_.remaining_bytes() > 0) {
      const std::string_view line = cursor_.rest_of_line();
      if (line.find_first_not_of(" \t") == std::string_view::npos) break;
    }
  }

  void skip_typed_attribute(std::size_t components, std::string_view keyword) {
    const std::string name(cursor_.expect_token("the attribute name"));
    const DataType& type = read_data_type();
    read_array<double>(checked_product(attached_count_, components), type, std::string(keyword) + " " + name);
    note_skipped(keyword, name);
  }

  void skip_texture_coordinates() {
    const std::string name(cursor_.expect_token("the TEXTURE_COORDINATES name"));
    const std::size_t dimension = cursor_.read_count("the texture dimension", 0);
    if (dimension < 1 || dimension > 3) cursor_.fail("bad TEXTURE_COORDINATES dimension");
    const DataType& type = read_data_type();
    read_array<double>(checked_product(attached_count_, dimension), type, "TEXTURE_COORDINATES " + name);
  }

  void skip_color_scalars() {
    cursor_.expect_token("the COLOR_SCALARS name");
    const std::size_t components = cursor_.read_count("the COLOR_SCALARS component count", 0);
    if (binary_) cursor_.rest_of_line();
    static constexpr DataType ascii_color{"float", 4, true, true};
    static constexpr DataType binary_color{"unsigned_char", 1, false, false};
    read_array<double>(checked_product(attached_count_, components), binary_ ? binary_color : ascii_color, "COLOR_SCALARS");
  }

  void skip_lookup_table() {
    cursor_.expect_token("the LOOKUP_TABLE name");
    const std::size_t size = cursor_.read_count("the LOOKUP_TABLE size", 1);
    if (binary_) cursor_.rest_of_line();
    static constexpr DataType ascii_color{"float", 4, true, true};
    static constexpr DataType binary_color{"unsigned_char", 1, false, false};
    read_array<double>(checked_product(size, 4), binary_ ? binary_color : ascii_color, "LOOKUP_TABLE");
  }

  // Takes the values as the labels of what they are attached to; false when they are not labels or the
  // first label field has already been taken. Gmsh's CellEntityIds gives -1 to elements in no physical
  // group: that is label 0 (none) here.
  bool take_labels(const std::vector<double>& values, std::string_view name) {
    const bool minus_one_is_none = name == "CellEntityIds";
    std::vector<int>& labels = attached_ == Attached::cells ? cell_labels_ : point_labels_;
    if (!labels.empty()) return false;  // the first label field wins
    std::vector<int> converted;
    converted.reserve(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double value = values[i];
      if (value != std::floor(value) || value < -2147483648.0 || value > 2147483647.0) {
        warn_labels_not_taken(name, i, value);
        return false;
      }
      converted.push_back(minus_one_is_none && value == -1.0 ? 0 : static_cast<int>(value));
    }
    labels = std::move(converted);
    return true;
  }

  // GlobalNodeId and GlobalElementId, what ParaView's Exodus reader calls the number maps (and what hexdual
  // writes the numbers of an Abaqus, Gmsh or Exodus file as): the file's own numbers for its points and
  // cells, when they are whole numbers >= 1 (0-based ids are positions, not the numbers FE files give).
  [[nodiscard]] bool is_numbers_name(std::string_view name) const {
    return (attached_ == Attached::points && name == detail::node_numbers_name) ||
           (attached_ == Attached::cells && name == detail::element_numbers_name);
  }

  void take_numbers(const std::vector<std::int64_t>& values, std::string_view name, std::string_view kind) {
    std::vector<std::uint64_t>& numbers = attached_ == Attached::cells ? cell_numbers_ : point_numbers_;
    const auto negative = std::find_if(values.begin(), values.end(), [](std::int64_t value) { return value < 1; });
    if (!numbers.empty() || negative != values.end()) {
      if (numbers.empty()) {
        Finding finding;
        finding.severity = Severity::warning;
        finding.code = "numbers-not-taken";
        finding.message = fmt::format("{} data '{}' is not taken as the file's numbers: entry {} is {} (they start at 1)",
                                      attached_ == Attached::cells ? "cell" : "point", name, negative - values.begin(),
                                      *negative);
        report_.findings.push_back(std::move(finding));
      }
      return note_skipped(kind, name);
    }
    numbers.assign(values.begin(), values.end());
  }

  // A label array with a value that is no label: read past (the labels it gives are lost), with a warning
  // that names the value, since the file most likely meant them as labels.
  void warn_labels_not_taken(std::string_view name, std::size_t index, double value) {
    const bool cells = attached_ == Attached::cells;
    Finding finding;
    finding.severity = Severity::warning;
    finding.code = "labels-not-taken";
    finding.message = fmt::format("{} data '{}' is not taken as labels: the value of {} {} is {}, not a whole number "
                                  "in the range of int",
                                  cells ? "cell" : "point", TextCursor::printable(name), cells ? "cell" : "point",
                                  index, value);
    report_.findings.push_back(std::move(finding));
  }

  // An attribute read past, in the report: "vtk cell data VECTORS 'disp'".
  void note_skipped(std::string_view kind, std::string_view name) {
    const char* where = attached_ == Attached::cells ? "cell data " : attached_ == Attached::points ? "point data " : "";
    ++report_.skipped[fmt::format("vtk {}{} '{}'", where, kind, TextCursor::printable(name))];
  }

  // ---- arrays -----------------------------------------------------------------------------------------
  static bool is_string_type(std::string_view name) { return iequals(name, "string") || iequals(name, "utf8_string"); }

  // An array of strings, as VTK's writer stores it: in ASCII one line per string; in BINARY each string
  // after a big-endian length whose top two bits say its size (11: 1 byte, 10: 2, 01: 4, 00: 8 bytes).
  void skip_strings(std::size_t count, const std::string& what) {
    cursor_.rest_of_line();
    for (std::size_t i = 0; i < count; ++i) {
      if (cursor_.remaining_bytes() == 0) cursor_.fail(what + ": the file ends inside the strings");
      if (!binary_) {
        cursor_.rest_of_line();
        continue;
      }
      const auto first = static_cast<unsigned char>(cursor_.take_bytes(1, what)[0]);
      const std::size_t size_bytes = std::array<std::size_t, 4>{8, 4, 2, 1}[first >> 6];
      std::uint64_t length = first & 0x3Fu;
      for (unsigned char byte : cursor_.take_bytes(size_bytes - 1, what)) length = length << 8 | byte;
      if (length > cursor_.remaining_bytes()) cursor_.fail(what + ": a string is longer than the rest of the file");
      cursor_.take_bytes(static_cast<std::size_t>(length), what);
    }
    if (binary_) cursor_.rest_of_line();
  }

  const DataType& find_data_type(std::string_view name) {
    for (const DataType& type : data_types)
      if (iequals(type.name, name)) return type;
    cursor_.fail("unknown VTK data type '" + TextCursor::printable(name) + "'");
  }

  // Reads a data type token; in BINARY files the data then starts after the line end.
  const DataType& read_data_type() {
    const DataType& type = find_data_type(cursor_.expect_token("a data type"));
    if (binary_) cursor_.rest_of_line();
    return type;
  }

  std::size_t checked_product(std::size_t a, std::size_t b) {
    if (b != 0 && a > cursor_.remaining_bytes() / b) cursor_.fail(fmt::format("{} x {} values are more than the rest of the file holds", a, b));
    return a * b;
  }

  template <class T>
  std::vector<T> read_array(std::size_t count, const DataType& type, const std::string& what) {
    if (!std::is_floating_point_v<T> && type.is_real) cursor_.fail(what + " must have an integer type, not " + std::string(type.name));
    std::vector<T> values;
    if (binary_) {
      cursor_.check_count_fits(count, type.bytes, what);
      const std::size_t start_line = cursor_.line(), start_byte = cursor_.position();
      const std::string_view bytes = cursor_.take_bytes(count * type.bytes, what);
      values.resize(count);
      for (std::size_t i = 0; i < count; ++i) values[i] = decode_binary<T>(bytes.data() + i * type.bytes, type);
      if constexpr (std::is_floating_point_v<T>)
        for (std::size_t i = 0; i < count; ++i)
          if (!std::isfinite(values[i]))
            throw ParseError(cursor_.source(), start_line,
                             fmt::format("{} holds a value that is not finite: binary entry {}, at byte {} of the file",
                                         what, i, start_byte + i * type.bytes));
      return values;
    }
    cursor_.check_count_fits(count, 2, what);
    values.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
      if constexpr (std::is_floating_point_v<T>) values.push_back(cursor_.read_double(what));
      else values.push_back(cursor_.template read_integer<std::int64_t>(what));
    }
    return values;
  }

  // ---- result -----------------------------------------------------------------------------------------
  ReadResult finish() {
    if (!points_seen_) cursor_.fail("no POINTS in the file");
    if (cells_seen_ && !cell_types_seen_) cursor_.fail("CELLS without CELL_TYPES");
    HexMeshSource source;
    source.points = std::move(points_);
    report_.vertex_numbers_are_ids = !point_numbers_.empty();
    report_.hex_numbers_are_ids = !cell_numbers_.empty();
    source.point_numbers = point_numbers_.empty() ? FileNumbers{"point", 0, {}} : FileNumbers{"node", 0, std::move(point_numbers_)};
    source.hex_numbers = {cell_numbers_.empty() ? "cell" : "element", 0, {}};
    source.face_numbers = source.hex_numbers;
    for (std::uint32_t index : connectivity_)
      if (index >= source.points.size())
        cursor_.fail_at(cells_line_, fmt::format("a cell refers to point {}, but there are {} points", index, source.points.size()));
    for (std::size_t cell = 0; cell < num_cells(); ++cell) {
      const std::int64_t type = cell_types_[cell];
      if (type == vtk_hexahedron) take_hex(cell, source);
      else if (type == vtk_quad) take_quad(cell, source);
      else report_.skipped[fmt::format("vtk cell type {} ({})", type, cell_type_name(type))] += 1;
    }
    source.point_labels = std::move(point_labels_);
    report_.format = "vtk";
    return detail::build_read_result(std::move(source), std::move(report_), cursor_.source());
  }

  // The corners of a cell that must have `count` of them, else the file is broken.
  template <std::size_t count>
  std::array<std::uint32_t, count> corners_of(std::size_t cell, std::string_view type_name, int type) const {
    if (offsets_[cell + 1] - offsets_[cell] != count)
      cursor_.fail_at(line_of_cell(cell), fmt::format("cell {} is a {} (type {}) with {} points instead of {}", cell, type_name,
                                               type, offsets_[cell + 1] - offsets_[cell], count));
    std::array<std::uint32_t, count> corners;
    std::copy_n(connectivity_.begin() + static_cast<std::ptrdiff_t>(offsets_[cell]), count, corners.begin());
    return corners;
  }

  void take_hex(std::size_t cell, HexMeshSource& source) const {
    source.hexes.push_back(corners_of<8>(cell, "hexahedron", vtk_hexahedron));
    source.hex_numbers.numbers.push_back(cell_number(cell));
    if (!cell_labels_.empty()) source.hex_labels.push_back(cell_labels_[cell]);
  }

  // A quad is a labelled face (a boundary condition, a named surface) when the cell label array gives it a
  // label; without one there is nothing to keep, and it is reported as skipped.
  void take_quad(std::size_t cell, HexMeshSource& source) {
    const auto corners = corners_of<4>(cell, "quad", vtk_quad);
    const int label = cell_labels_.empty() ? 0 : cell_labels_[cell];
    if (label == 0) {
      report_.skipped[fmt::format("vtk cell type {} ({})", vtk_quad, cell_type_name(vtk_quad))] += 1;
      return;
    }
    source.faces.push_back(corners);
    source.face_labels.push_back(label);
    source.face_numbers.numbers.push_back(cell_number(cell));
  }

  // The file's number of a cell: its GlobalElementId, else its position among all cells.
  [[nodiscard]] std::uint64_t cell_number(std::size_t cell) const { return cell_numbers_.empty() ? cell : cell_numbers_[cell]; }

  TextCursor cursor_;
  ReadReport report_;
  bool binary_ = false;
  bool points_seen_ = false;
  bool cells_seen_ = false;
  bool cell_types_seen_ = false;
  std::size_t cells_line_ = 0;
  std::size_t first_cell_line_ = 0;  // ASCII: the line of the first cell of CELLS
  bool one_cell_a_line_ = false;
  std::vector<Vec3> points_;
  std::vector<std::size_t> offsets_;
  std::vector<std::uint32_t> connectivity_;
  std::vector<std::int64_t> cell_types_;
  std::vector<int> cell_labels_;
  std::vector<int> point_labels_;
  std::vector<std::uint64_t> cell_numbers_;   // GlobalElementId, if the file has it
  std::vector<std::uint64_t> point_numbers_;  // GlobalNodeId, if the file has it
  Attached attached_ = Attached::none;
  std::size_t attached_count_ = 0;
};

// ---- writing ------------------------------------------------------------------------------------------

void append_big_endian(fmt::memory_buffer& buffer, std::uint64_t bits, std::size_t bytes) {
  for (std::size_t i = 0; i < bytes; ++i) buffer.push_back(static_cast<char>((bits >> (8 * (bytes - 1 - i))) & 0xff));
}

void append_int32(fmt::memory_buffer& buffer, std::int64_t value) {
  append_big_endian(buffer, static_cast<std::uint32_t>(static_cast<std::int32_t>(value)), 4);
}

void append_double(fmt::memory_buffer& buffer, double value) { append_big_endian(buffer, std::bit_cast<std::uint64_t>(value), 8); }

bool any_nonzero(const std::vector<int>& labels) {
  return std::any_of(labels.begin(), labels.end(), [](int label) { return label != 0; });
}

}  // namespace

ReadResult read_vtk(std::string_view text, const std::string& source, const ReadOptions& options) {
  return VtkReader(text, source, options).read();
}

void write_vtk(std::ostream& out, const HexMesh& mesh, const WriteOptions& options) {
  detail::write_vtk_lists(out, detail::export_vertex_lists(mesh, "legacy VTK .vtk", options), options);
}

namespace detail {

void write_vtk_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options) {
  const bool binary = options.binary;
  const WriteProgress progress(options, lists.points.size() + lists.hexes.size());
  fmt::memory_buffer buffer;
  auto to = std::back_inserter(buffer);
  fmt::format_to(to, "# vtk DataFile Version 3.0\nhexdual\n{}\nDATASET UNSTRUCTURED_GRID\n", binary ? "BINARY" : "ASCII");
  fmt::format_to(to, "POINTS {} double\n", lists.points.size());
  for (std::size_t i = 0; i < lists.points.size(); ++i) {
    const Vec3& p = lists.points[i];
    if (binary) {
      for (int k = 0; k < 3; ++k) append_double(buffer, p[k]);
    } else {
      fmt::format_to(to, "{} {} {}\n", p.x(), p.y(), p.z());
    }
    flush_buffer(out, buffer, flush_threshold);
    progress.item(i);
  }
  if (binary) buffer.push_back('\n');
  // Labelled quads (boundary faces) are quad cells after the hexes; the label array covers both.
  const std::size_t cells = lists.hexes.size() + lists.faces.size();
  fmt::format_to(to, "CELLS {} {}\n", cells, 9 * lists.hexes.size() + 5 * lists.faces.size());
  auto write_cell = [&](const auto& corners) {
    if (binary) {
      append_int32(buffer, static_cast<std::int64_t>(corners.size()));
      for (std::uint32_t corner : corners) append_int32(buffer, corner);
    } else {
      fmt::format_to(to, "{} {}\n", corners.size(), fmt::join(corners, " "));
    }
    flush_buffer(out, buffer, flush_threshold);
  };
  for (std::size_t i = 0; i < lists.hexes.size(); ++i) {
    write_cell(lists.hexes[i]);
    progress.item(lists.points.size() + i);
  }
  for (const auto& face : lists.faces) write_cell(face);
  if (binary) buffer.push_back('\n');
  // One array from the values of `parts` in turn (hexes', then faces').
  auto write_ints = [&](const auto&... parts) {
    auto write_part = [&](const auto& values) {
      for (const auto value : values) {
        if (binary) append_int32(buffer, value);
        else fmt::format_to(to, "{}\n", value);
        flush_buffer(out, buffer, flush_threshold);
      }
    };
    (write_part(parts), ...);
    if (binary) buffer.push_back('\n');
  };
  fmt::format_to(to, "CELL_TYPES {}\n", cells);
  write_ints(std::vector<int>(lists.hexes.size(), vtk_hexahedron), std::vector<int>(lists.faces.size(), vtk_quad));
  // The file's numbers, as "int" when they fit (what every reader knows), else as vtktypeint64 (not "long",
  // whose size is the platform's).
  auto write_numbers = [&](std::string_view name, const std::vector<std::uint64_t>& numbers) {
    const detail::IntegerType type = detail::integer_type_for(numbers);
    if (type == detail::IntegerType::none) return;
    const bool wide = type == detail::IntegerType::int64;
    fmt::format_to(to, "SCALARS {} {} 1\nLOOKUP_TABLE default\n", name, wide ? "vtktypeint64" : "int");
    for (const std::uint64_t number : numbers) {
      if (binary) append_big_endian(buffer, number, wide ? 8 : 4);
      else fmt::format_to(to, "{}\n", number);
      flush_buffer(out, buffer, flush_threshold);
    }
    if (binary) buffer.push_back('\n');
  };
  fmt::format_to(to, "CELL_DATA {}\nSCALARS label int 1\nLOOKUP_TABLE default\n", cells);
  write_ints(lists.hex_labels, lists.face_labels);
  const std::vector<std::uint64_t> cell_numbers = detail::cell_numbers_to_write(lists);
  if (!cell_numbers.empty()) write_numbers(detail::element_numbers_name, cell_numbers);
  const std::vector<std::uint64_t> point_numbers = detail::point_numbers_to_write(lists);
  if (any_nonzero(lists.point_labels) || !point_numbers.empty())
    fmt::format_to(to, "POINT_DATA {}\n", lists.points.size());
  if (any_nonzero(lists.point_labels)) {
    fmt::format_to(to, "SCALARS label int 1\nLOOKUP_TABLE default\n");
    write_ints(lists.point_labels);
  }
  if (!point_numbers.empty()) write_numbers(detail::node_numbers_name, point_numbers);
  flush_buffer(out, buffer);
  progress.finish();
}

}  // namespace detail

}  // namespace hexdual
