#include "hexdual/io/exodus.h"

#include <fmt/format.h>
#include <netcdf.h>
#include <netcdf_mem.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cstdint>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <system_error>
#include <unordered_map>
#include <vector>

#include "hexdual/io/file_error.h"
#include "hexdual/io/write_file_atomically.h"
#include "netcdf_lock.h"
#include "vertex_lists.h"

namespace hexdual {

std::mutex& detail::netcdf_lock() {
  static std::mutex lock;
  return lock;
}

namespace {

using detail::netcdf_lock;

// The corners of the 6 sides of an Exodus hex (0-based; Exodus numbers sides 1..6 and nodes 1..8), each in
// the order the Exodus II element conventions list them, outward. SEACAS's element-type documentation:
// side 1 = nodes 1 2 6 5, 2 = 2 3 7 6, 3 = 3 4 8 7, 4 = 1 5 8 4, 5 = 1 4 3 2, 6 = 5 6 7 8.
constexpr std::array<std::array<int, 4>, 6> exodus_hex_sides{{
    {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {0, 4, 7, 3}, {0, 3, 2, 1}, {4, 5, 6, 7}}};

// deflate, the netCDF-4 compression filter, cannot expand data more than about 1032 times; a variable
// that would decompress to more than that many times the file is not backed by data in it.
constexpr std::size_t netcdf4_expansion_bound = 1032;

constexpr std::size_t max_text_attribute = 4096;

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

bool is_integer_type(nc_type type) {
  switch (type) {
    case NC_BYTE: case NC_UBYTE: case NC_SHORT: case NC_USHORT: case NC_INT: case NC_UINT: case NC_INT64:
    case NC_UINT64: return true;
    default: return false;
  }
}

std::size_t type_size(nc_type type) {
  switch (type) {
    case NC_BYTE: case NC_UBYTE: case NC_CHAR: return 1;
    case NC_SHORT: case NC_USHORT: return 2;
    case NC_INT: case NC_UINT: case NC_FLOAT: return 4;
    case NC_INT64: case NC_UINT64: case NC_DOUBLE: return 8;
    default: return 8;
  }
}

const char* type_name(nc_type type) {
  switch (type) {
    case NC_BYTE: return "byte";
    case NC_UBYTE: return "ubyte";
    case NC_CHAR: return "char";
    case NC_SHORT: return "short";
    case NC_USHORT: return "ushort";
    case NC_INT: return "int";
    case NC_UINT: return "uint";
    case NC_INT64: return "int64";
    case NC_UINT64: return "uint64";
    case NC_FLOAT: return "float";
    case NC_DOUBLE: return "double";
    case NC_STRING: return "string";
    default: return "a user-defined type";
  }
}

// The first bytes of every file libnetcdf reads here: classic "CDF\1", 64-bit offset "CDF\2", CDF-5
// "CDF\5", and HDF5's signature (at offset 0; HDF5 also allows it at 512, 1024, ..., which Exodus files
// never use).
bool has_netcdf_signature(std::string_view bytes) {
  if (bytes.size() >= 4 && bytes.substr(0, 3) == "CDF" && (bytes[3] == 1 || bytes[3] == 2 || bytes[3] == 5)) return true;
  return bytes.size() >= 8 && bytes.substr(0, 8) == std::string_view("\x89HDF\r\n\x1a\n", 8);
}


// ---- the classic netCDF header, checked before libnetcdf sees it ---------------------------------------
//
// libnetcdf 4.9's classic-format parser trusts the header's counts and names: fuzzing finds inputs that
// crash it (a dimension count of 3 billion in a 2 KB file: a segfault in NC_hashmapadd) or loop in it for
// ever. So the header of a classic, 64-bit-offset or CDF-5 file is parsed here first, by the format's
// grammar (the netCDF "File Format Specification"), and refused unless every count is backed by the bytes
// that follow, every name is 1..256 bytes and unique in its list, every type and dimension id is valid, at
// most one dimension is the record dimension and only as a variable's first, and every variable's data
// lies inside the file. Only then is it handed to libnetcdf.
class ClassicHeader {
 public:
  explicit ClassicHeader(std::string_view bytes) : bytes_(bytes) {}

  // An empty string when the header is sound, else what is wrong.
  std::string check() {
    try {
      parse();
    } catch (const Refusal& refusal) {
      return refusal.what;
    }
    return {};
  }

 private:
  struct Refusal {
    std::string what;
  };
  [[noreturn]] static void refuse(const std::string& what) { throw Refusal{what}; }

  std::uint64_t take(std::size_t width, const char* what) {
    if (bytes_.size() - at_ < width) refuse(fmt::format("the netCDF header ends inside {} (at byte {})", what, at_));
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < width; ++i) value = (value << 8U) | static_cast<unsigned char>(bytes_[at_ + i]);
    at_ += width;
    return value;
  }
  std::uint64_t count(const char* what) {
    const std::uint64_t value = take(cdf5_ ? 8 : 4, what);
    if (!cdf5_ && value > 0x7fffffffu) refuse(fmt::format("the netCDF header has a negative {} (at byte {})", what, at_ - 4));
    return value;
  }
  // A list of `minimum`-byte-or-larger entries cannot have more entries than the bytes left can hold.
  std::uint64_t list_length(std::uint32_t tag, const char* what, std::size_t minimum) {
    const std::uint64_t found = take(4, what);
    const std::uint64_t n = count(what);
    if (found == 0 && n == 0) return 0;
    if (found != tag) refuse(fmt::format("the netCDF header has no {} where one must be (at byte {})", what, at_));
    if (n > (bytes_.size() - at_) / minimum)
      refuse(fmt::format("the netCDF header claims {} entries in its {}, more than the file can hold", n, what));
    return n;
  }
  std::string name(const char* what) {
    const std::uint64_t length = count(what);
    if (length == 0 || length > NC_MAX_NAME) refuse(fmt::format("a {} in the netCDF header is {} bytes long", what, length));
    if (bytes_.size() - at_ < length) refuse(fmt::format("the netCDF header ends inside a {}", what));
    std::string text(bytes_.substr(at_, length));
    if (text.find('\0') != std::string::npos) refuse(fmt::format("a {} in the netCDF header holds a NUL byte", what));
    skip_padded(length, what);
    return text;
  }
  void skip_padded(std::uint64_t length, const char* what) {
    const std::uint64_t padded = (length + 3) / 4 * 4;
    if (length > bytes_.size() || bytes_.size() - at_ < padded) refuse(fmt::format("the netCDF header ends inside {}", what));
    at_ += static_cast<std::size_t>(padded);
  }
  std::size_t type_bytes(std::uint64_t type) const {
    switch (type) {
      case NC_BYTE: case NC_CHAR: return 1;
      case NC_SHORT: return 2;
      case NC_INT: case NC_FLOAT: return 4;
      case NC_DOUBLE: return 8;
      case NC_UBYTE: return cdf5_ ? 1 : 0;
      case NC_USHORT: return cdf5_ ? 2 : 0;
      case NC_UINT: return cdf5_ ? 4 : 0;
      case NC_INT64: case NC_UINT64: return cdf5_ ? 8 : 0;
      default: return 0;
    }
  }
  void attributes(const char* owner) {
    const std::uint64_t n = list_length(0x0C, "attribute list", 12);
    std::vector<std::string> seen;
    for (std::uint64_t i = 0; i < n; ++i) {
      std::string attribute = name("attribute name");
      const std::uint64_t type = take(4, "an attribute type");
      const std::size_t size = type_bytes(type);
      if (size == 0) refuse(fmt::format("attribute {} of {} has no valid netCDF type ({})", attribute, owner, type));
      const std::uint64_t values = count("an attribute length");
      if (values > (bytes_.size() - at_) / size) refuse(fmt::format("attribute {} of {} is longer than the file", attribute, owner));
      skip_padded(values * size, "an attribute's values");
      seen.push_back(std::move(attribute));
    }
    unique(seen, "attribute");
  }
  static void unique(std::vector<std::string> names, const char* what) {
    std::sort(names.begin(), names.end());
    const auto twice = std::adjacent_find(names.begin(), names.end());
    if (twice != names.end()) refuse(fmt::format("two {}s in the netCDF header are named {}", what, *twice));
  }

  void parse() {
    if (bytes_.size() < 8 || bytes_.substr(0, 3) != "CDF") refuse("the netCDF header is cut short");
    const int version = bytes_[3];
    cdf5_ = version == 5;
    at_ = 4;
    const std::size_t offset_width = version == 1 ? 4 : 8;
    const std::uint64_t records = take(cdf5_ ? 8 : 4, "the number of records");
    if (records == (cdf5_ ? ~std::uint64_t{0} : 0xffffffffu)) refuse("a streaming netCDF file (record count unknown) is not supported");
    if (!cdf5_ && records > 0x7fffffffu) refuse("the netCDF header has a negative record count");

    const std::uint64_t num_dims = list_length(0x0A, "dimension list", 12);
    std::vector<std::uint64_t> lengths;
    std::vector<std::string> dim_names;
    int record_dim = -1;
    for (std::uint64_t i = 0; i < num_dims; ++i) {
      dim_names.push_back(name("dimension name"));
      lengths.push_back(count("a dimension length"));
      if (lengths.back() == 0) {
        if (record_dim >= 0) refuse("the netCDF header has two record (unlimited) dimensions");
        record_dim = static_cast<int>(i);
      }
    }
    unique(dim_names, "dimension");
    attributes("the file");

    const std::uint64_t num_vars = list_length(0x0B, "variable list", 20);
    std::vector<std::string> var_names;
    for (std::uint64_t v = 0; v < num_vars; ++v) {
      std::string var = name("variable name");
      const std::uint64_t rank = count("a variable's rank");
      if (rank > NC_MAX_VAR_DIMS) refuse(fmt::format("variable {} has {} dimensions", var, rank));
      bool record = false;
      std::uint64_t values = 1;
      bool overflow = false;
      for (std::uint64_t d = 0; d < rank; ++d) {
        const std::uint64_t dim = count("a dimension id");
        if (dim >= lengths.size()) refuse(fmt::format("variable {} names dimension id {}, which does not exist", var, dim));
        if (static_cast<int>(dim) == record_dim) {
          if (d != 0) refuse(fmt::format("variable {} has the record dimension in place {}, not first", var, d + 1));
          record = true;
          continue;
        }
        if (lengths[dim] != 0 && values > UINT64_MAX / lengths[dim]) overflow = true;
        else values *= lengths[dim];
      }
      attributes(("variable " + var).c_str());
      const std::uint64_t type = take(4, "a variable type");
      const std::size_t size = type_bytes(type);
      if (size == 0) refuse(fmt::format("variable {} has no valid netCDF type ({})", var, type));
      count("a variable size");
      const std::uint64_t begin = take(offset_width, "a variable offset");
      if (overflow || values > UINT64_MAX / size) refuse(fmt::format("variable {} is impossibly large", var));
      const std::uint64_t data = values * size;  // one record's worth for a record variable
      if (begin > bytes_.size() || (!record && data > bytes_.size() - begin) ||
          (record && records > 0 && data > bytes_.size() - begin))
        refuse(fmt::format("variable {} lies beyond the end of the file ({} bytes at byte {} of {})", var, data, begin,
                           bytes_.size()));
      if (record && records > 0 && data > 0 && records > (bytes_.size() - begin) / data + 1)
        refuse(fmt::format("variable {} has {} records, more than the file holds", var, records));
      var_names.push_back(std::move(var));
    }
    unique(var_names, "variable");
  }

  std::string_view bytes_;
  std::size_t at_ = 0;
  bool cdf5_ = false;
};

class ExodusReader {
 public:
  ExodusReader(std::string_view bytes, const std::string& source, const ReadOptions& options)
      : bytes_(bytes), source_(source), options_(options) {
    mesh_.point_numbers = {"node", 1, {}};
    mesh_.hex_numbers = {"element", 0, {}};
    mesh_.face_numbers = {"side set entry", 0, {}};
  }

  ~ExodusReader() {
    if (open_) nc_close(id_);
  }
  ExodusReader(const ExodusReader&) = delete;
  ExodusReader& operator=(const ExodusReader&) = delete;

  ReadResult read() {
    if (bytes_.empty()) fail("the file is empty: not an Exodus II file");
    if (!has_netcdf_signature(bytes_)) fail("not a netCDF file (no classic CDF or HDF5 signature): not an Exodus II file");
    if (bytes_[0] == 'C') {
      const std::string problem = ClassicHeader(bytes_).check();
      if (!problem.empty()) fail(problem);
    }
    // libnetcdf wants writable memory even to read; it gets a private copy. The name given to it is fixed:
    // netCDF treats some names (URLs) specially, and the source is only for messages.
    memory_.assign(bytes_.begin(), bytes_.end());
    check(nc_open_mem("hexdual-exodus-input", NC_NOWRITE, memory_.size(), memory_.data(), &id_),
          "libnetcdf cannot open it");
    open_ = true;
    int format = 0;
    check(nc_inq_format(id_, &format), "cannot tell its netCDF format");
    classic_ = format == NC_FORMAT_CLASSIC || format == NC_FORMAT_64BIT_OFFSET || format == NC_FORMAT_CDF5;
    budget_ = classic_ ? bytes_.size() : bytes_.size() * netcdf4_expansion_bound;

    const std::optional<std::size_t> dims = dimension("num_dim");
    if (!dims) fail("no dimension num_dim: not an Exodus II file");
    if (*dims != 3)
      fail(fmt::format("num_dim is {}: a hex mesh needs 3 coordinates per node", *dims));
    num_nodes_ = dimension("num_nodes").value_or(0);
    read_coordinates();
    progress(0.3);
    read_blocks();
    progress(0.6);
    read_number_maps();
    read_side_sets();
    read_node_sets();
    count_results();
    progress(1.0);
    return finish();
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw ParseError(source_, 0, message); }

  void check(int status, const std::string& what) const {
    if (status != NC_NOERR) fail(fmt::format("{} ({})", what, nc_strerror(status)));
  }

  void progress(double fraction) const {
    if (options_.progress) options_.progress(fraction);
  }

  std::optional<std::size_t> dimension(const std::string& name) const {
    int dim = -1;
    const int status = nc_inq_dimid(id_, name.c_str(), &dim);
    if (status == NC_EBADDIM) return std::nullopt;
    check(status, fmt::format("cannot look up dimension {}", name));
    std::size_t length = 0;
    check(nc_inq_dimlen(id_, dim, &length), fmt::format("cannot read dimension {}", name));
    return length;
  }

  bool has_variable(const std::string& name) const {
    int var = -1;
    return nc_inq_varid(id_, name.c_str(), &var) == NC_NOERR;
  }

  struct Variable {
    int id = -1;
    nc_type type = NC_NAT;
    std::vector<std::size_t> shape;
  };

  // The variable `name`, which must have `rank` dimensions; nullopt when absent and not `required`.
  std::optional<Variable> variable(const std::string& name, int rank, bool required) const {
    Variable v;
    const int status = nc_inq_varid(id_, name.c_str(), &v.id);
    if (status == NC_ENOTVAR) {
      if (required) fail(fmt::format("no variable {}", name));
      return std::nullopt;
    }
    check(status, fmt::format("cannot look up variable {}", name));
    int ndims = 0;
    check(nc_inq_varndims(id_, v.id, &ndims), fmt::format("cannot read variable {}", name));
    if (ndims != rank) fail(fmt::format("variable {} has {} dimensions, expected {}", name, ndims, rank));
    check(nc_inq_vartype(id_, v.id, &v.type), fmt::format("cannot read the type of variable {}", name));
    std::array<int, 2> dimids{};
    check(nc_inq_vardimid(id_, v.id, dimids.data()), fmt::format("cannot read the dimensions of variable {}", name));
    for (int i = 0; i < rank; ++i) {
      std::size_t length = 0;
      check(nc_inq_dimlen(id_, dimids[i], &length), fmt::format("cannot read the dimensions of variable {}", name));
      v.shape.push_back(length);
    }
    return v;
  }

  // Refuses a variable whose shape is not `expected`, or whose data cannot be in a file of this size.
  std::size_t checked_count(const std::string& name, const Variable& v, const std::vector<std::size_t>& expected) const {
    if (v.shape != expected) {
      std::string got, want;
      for (std::size_t i = 0; i < v.shape.size(); ++i) got += fmt::format("{}{}", i ? " x " : "", v.shape[i]);
      for (std::size_t i = 0; i < expected.size(); ++i) want += fmt::format("{}{}", i ? " x " : "", expected[i]);
      fail(fmt::format("variable {} is {}, expected {}", name, got, want));
    }
    std::size_t count = 1;
    for (std::size_t length : v.shape) {
      if (length != 0 && count > SIZE_MAX / length) fail(fmt::format("variable {} is impossibly large", name));
      count *= length;
    }
    if (count > budget_ / type_size(v.type))
      fail(fmt::format("variable {} claims {} values of type {}, more than a file of {} bytes can hold", name, count,
                       type_name(v.type), bytes_.size()));
    return count;
  }

  std::vector<double> read_reals(const std::string& name, const Variable& v, const std::vector<std::size_t>& expected) const {
    if (v.type != NC_FLOAT && v.type != NC_DOUBLE)
      fail(fmt::format("variable {} is of type {}, expected float or double", name, type_name(v.type)));
    std::vector<double> values(checked_count(name, v, expected));
    if (!values.empty()) check(nc_get_var_double(id_, v.id, values.data()), fmt::format("cannot read variable {}", name));
    return values;
  }

  std::vector<long long> read_integers(const std::string& name, const Variable& v,
                                       const std::vector<std::size_t>& expected) const {
    if (!is_integer_type(v.type))
      fail(fmt::format("variable {} is of type {}, expected an integer type", name, type_name(v.type)));
    std::vector<long long> values(checked_count(name, v, expected));
    if (!values.empty()) check(nc_get_var_longlong(id_, v.id, values.data()), fmt::format("cannot read variable {}", name));
    return values;
  }

  // ---- nodes ------------------------------------------------------------------------------------------
  void read_coordinates() {
    mesh_.points.resize(0);
    if (num_nodes_ == 0) return;
    std::array<std::vector<double>, 3> axes;
    if (has_variable("coordx") || has_variable("coordy") || has_variable("coordz")) {
      const std::array<const char*, 3> names{"coordx", "coordy", "coordz"};
      for (int a = 0; a < 3; ++a)
        axes[a] = read_reals(names[a], *variable(names[a], 1, true), {num_nodes_});
    } else if (has_variable("coord")) {
      const std::vector<double> all = read_reals("coord", *variable("coord", 2, true), {3, num_nodes_});
      for (int a = 0; a < 3; ++a)
        axes[a].assign(all.begin() + static_cast<std::ptrdiff_t>(a * num_nodes_),
                       all.begin() + static_cast<std::ptrdiff_t>((a + 1) * num_nodes_));
    } else {
      fail(fmt::format("{} nodes but no coordinates (neither coordx, coordy, coordz nor coord)", num_nodes_));
    }
    mesh_.points.reserve(num_nodes_);
    for (std::size_t i = 0; i < num_nodes_; ++i) mesh_.points.emplace_back(axes[0][i], axes[1][i], axes[2][i]);
  }

  // ---- element blocks ---------------------------------------------------------------------------------
  std::string text_attribute(int var, const char* attribute, const std::string& owner) const {
    nc_type type = NC_NAT;
    std::size_t length = 0;
    const int status = nc_inq_att(id_, var, attribute, &type, &length);
    if (status == NC_ENOTATT) return {};
    check(status, fmt::format("cannot read attribute {} of {}", attribute, owner));
    if (type != NC_CHAR) fail(fmt::format("attribute {} of {} is of type {}, expected text", attribute, owner, type_name(type)));
    if (length > max_text_attribute) fail(fmt::format("attribute {} of {} is {} characters long", attribute, owner, length));
    std::string text(length, '\0');
    if (length > 0) check(nc_get_att_text(id_, var, attribute, text.data()), fmt::format("cannot read attribute {} of {}", attribute, owner));
    text.resize(std::strlen(text.c_str()));  // Exodus pads with NULs
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    return text;
  }

  // The ids of `count` blocks or sets from `property` (e.g. eb_prop1); absent: the positions 1..count. An
  // id 0 (what some writers leave, meshio among them) gets the smallest positive id no other one has, with
  // a warning, so that two blocks never share a label.
  std::vector<int> ids(const char* property, std::size_t count, const char* what) {
    std::vector<int> result(count);
    for (std::size_t i = 0; i < count; ++i) result[i] = static_cast<int>(i + 1);
    const std::optional<Variable> v = variable(property, 1, false);
    if (!v) return result;
    const std::vector<long long> values = read_integers(property, *v, {count});
    std::set<int> taken;
    for (std::size_t i = 0; i < count; ++i) {
      if (values[i] < INT_MIN || values[i] > INT_MAX)
        fail(fmt::format("{} {} has id {}, which does not fit a label (a 32-bit integer)", what, i + 1, values[i]));
      result[i] = static_cast<int>(values[i]);
      taken.insert(result[i]);
    }
    int free_id = 1;
    for (std::size_t i = 0; i < count; ++i) {
      if (result[i] != 0) continue;
      while (taken.count(free_id) != 0) ++free_id;
      result[i] = free_id;
      taken.insert(free_id);
      Finding finding;
      finding.severity = Severity::warning;
      finding.code = "exodus-id-0";
      finding.message = fmt::format("{} {} has id 0; it is read as id {}, which no other {} has", what, i + 1, free_id, what);
      report_.findings.push_back(std::move(finding));
    }
    return result;
  }

  // The names of `count` blocks or sets from `variable` (e.g. eb_names: count x len_name characters, each
  // NUL-padded); empty strings when absent.
  std::vector<std::string> names(const char* variable_name, std::size_t count) const {
    std::vector<std::string> result(count);
    const std::optional<Variable> v = variable(variable_name, 2, false);
    if (!v || count == 0) return result;
    if (v->type != NC_CHAR) fail(fmt::format("variable {} is of type {}, expected char", variable_name, type_name(v->type)));
    const std::size_t width = v->shape[1];
    if (width == 0) return result;
    std::string text(checked_count(variable_name, *v, {count, width}), '\0');
    check(nc_get_var_text(id_, v->id, text.data()), fmt::format("cannot read variable {}", variable_name));
    for (std::size_t i = 0; i < count; ++i) {
      std::string name = text.substr(i * width, width);
      name.resize(std::strlen(name.c_str()));
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
      for (char& c : name)
        if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
      result[i] = std::move(name);
    }
    return result;
  }

  // Records in the report which name became which label, unless the name is the one hexdual's writer
  // gives (`default_prefix` and the id), which says nothing more than the label.
  void name_label(const char* kind, const std::string& name, const char* default_prefix, int label, const char* what) {
    if (name.empty() || name == fmt::format("{}{}", default_prefix, label)) return;
    report_.named_labels[fmt::format("{} {} ({})", kind, name, what)] = label;
    LabelNames& names = report_.label_names;
    (std::string_view(what) == "hexes" ? names.hexes : std::string_view(what) == "quads" ? names.quads : names.vertices)[label] = name;
  }

  struct Block {
    std::size_t first_element = 0;  // 0-based global element number of its first element
    std::size_t count = 0;
    bool hexes = false;
    std::size_t first_hex = 0;  // position of its first hex in mesh_.hexes
  };

  void read_blocks() {
    const std::size_t num_blocks = dimension("num_el_blk").value_or(0);
    // Each block has at least a dimension in the header: a count beyond the file's size is not backed.
    if (num_blocks > bytes_.size()) fail(fmt::format("num_el_blk is {}, more than the file can hold", num_blocks));
    const std::vector<int> block_ids = ids("eb_prop1", num_blocks, "element block");
    const std::vector<std::string> block_names = names("eb_names", num_blocks);
    std::size_t elements = 0;
    for (std::size_t b = 0; b < num_blocks; ++b) {
      const std::string k = std::to_string(b + 1);
      Block block;
      block.first_element = elements;
      block.count = dimension("num_el_in_blk" + k).value_or(0);
      if (block.count > SIZE_MAX / 2 - elements) fail(fmt::format("element block {} is impossibly large", b + 1));
      elements += block.count;
      if (block.count > 0) read_block(b, k, block_ids[b], block);
      if (block.hexes) name_label("element block", block_names[b], "block_", block_ids[b], "hexes");
      blocks_.push_back(block);
    }
    const std::optional<std::size_t> num_elem = dimension("num_elem");
    if (num_elem && *num_elem != elements)
      fail(fmt::format("num_elem is {} but the element blocks hold {} elements", *num_elem, elements));
    num_elements_ = elements;
  }

  void read_block(std::size_t b, const std::string& k, int id, Block& block) {
    const std::string name = "connect" + k;
    const std::optional<std::size_t> nodes = dimension("num_nod_per_el" + k);
    if (!nodes) fail(fmt::format("element block {} (id {}) has no dimension num_nod_per_el{}", b + 1, id, k));
    const std::optional<Variable> v = variable(name, 2, true);
    const std::string type = upper(text_attribute(v->id, "elem_type", "variable " + name));
    if (type.empty()) fail(fmt::format("variable {} has no elem_type attribute", name));
    const bool hex_type = type == "HEX" || type == "HEX8" || type == "HEXAHEDRON";
    if (!hex_type || *nodes != 8) {
      // The type as the file spells it, made printable and kept short: it becomes a key of the report.
      std::string key = type.substr(0, 32);
      for (char& c : key)
        if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
      if (!std::isdigit(static_cast<unsigned char>(key.back()))) key += std::to_string(*nodes);
      report_.skipped["exodus element type " + key] += block.count;
      return;
    }
    const std::vector<long long> corners = read_integers(name, *v, {block.count, 8});
    block.hexes = true;
    block.first_hex = mesh_.hexes.size();
    for (std::size_t e = 0; e < block.count; ++e) {
      std::array<std::uint32_t, 8> hex;
      for (int c = 0; c < 8; ++c) {
        const long long node = corners[8 * e + c];
        if (node < 1 || static_cast<unsigned long long>(node) > num_nodes_)
          fail(fmt::format("element block {} (id {}), element {} of the block (element {} of the file): node {} is "
                           "not in 1..{}",
                           b + 1, id, e + 1, block.first_element + e + 1, node, num_nodes_));
        hex[c] = static_cast<std::uint32_t>(node - 1);
      }
      mesh_.hexes.push_back(hex);
      mesh_.hex_labels.push_back(id);
      mesh_.hex_numbers.numbers.push_back(block.first_element + e + 1);
    }
  }

  // The hex that global element `element` (1-based) is, or nullopt when it is in a block of another type.
  std::optional<std::size_t> hex_of_element(long long element) const {
    const auto at = std::upper_bound(blocks_.begin(), blocks_.end(), static_cast<std::size_t>(element - 1),
                                     [](std::size_t e, const Block& block) { return e < block.first_element; });
    const Block& block = *(at - 1);
    if (!block.hexes) return std::nullopt;
    return block.first_hex + static_cast<std::size_t>(element - 1) - block.first_element;
  }

  // ---- numbers ----------------------------------------------------------------------------------------

  // Findings name nodes and elements by the numbers the file gives them: node_num_map and elem_num_map
  // when it has them (the ids a preprocessor such as Cubit shows), else their positions from 1.
  void read_number_maps() {
    std::vector<std::uint64_t> node_map = number_map("node_num_map", num_nodes_);
    if (!node_map.empty()) mesh_.point_numbers = {"node", 0, std::move(node_map)};
    const std::vector<std::uint64_t> element_map = number_map("elem_num_map", num_elements_);
    if (!element_map.empty())
      for (std::uint64_t& number : mesh_.hex_numbers.numbers) number = element_map[number - 1];
  }

  // A number map, or nothing when the file has none or one that cannot name entities (the wrong shape or
  // type, a number that is not positive, a number twice): the maps only name entities, so then a warning
  // says the positions name them, and the file is read all the same.
  std::vector<std::uint64_t> number_map(const std::string& name, std::size_t count) {
    if (!has_variable(name)) return {};
    std::string problem;
    std::vector<std::uint64_t> numbers;
    try {
      const std::vector<long long> values = read_integers(name, *variable(name, 1, true), {count});
      numbers.resize(values.size());
      for (std::size_t i = 0; i < values.size() && problem.empty(); ++i) {
        if (values[i] < 1) problem = fmt::format("it gives entry {} the number {}", i + 1, values[i]);
        numbers[i] = static_cast<std::uint64_t>(values[i]);
      }
      if (problem.empty()) {
        std::vector<std::uint64_t> sorted = numbers;
        std::sort(sorted.begin(), sorted.end());
        const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
        if (twice != sorted.end()) problem = fmt::format("it gives the number {} twice", *twice);
      }
    } catch (const ParseError& error) {
      problem = error.message();
    }
    if (problem.empty()) return numbers;
    Finding finding;
    finding.severity = Severity::warning;
    finding.code = "exodus-number-map-ignored";
    finding.message = fmt::format("{} cannot number the {}: {}; they are named by their positions from 1", name,
                                  name == "node_num_map" ? "nodes" : "elements", problem);
    report_.findings.push_back(std::move(finding));
    return {};
  }

  // ---- side sets and node sets ------------------------------------------------------------------------
  void read_side_sets() {
    const std::size_t num_sets = dimension("num_side_sets").value_or(0);
    if (num_sets > bytes_.size()) fail(fmt::format("num_side_sets is {}, more than the file can hold", num_sets));
    const std::vector<int> set_ids = ids("ss_prop1", num_sets, "side set");
    const std::vector<std::string> set_names = names("ss_names", num_sets);
    for (std::size_t s = 0; s < num_sets; ++s) {
      const std::string k = std::to_string(s + 1);
      const std::size_t count = dimension("num_side_ss" + k).value_or(0);
      if (count == 0) continue;
      const std::vector<long long> elements = read_integers("elem_ss" + k, *variable("elem_ss" + k, 1, true), {count});
      const std::vector<long long> sides = read_integers("side_ss" + k, *variable("side_ss" + k, 1, true), {count});
      if (has_variable("dist_fact_ss" + k)) ++report_.skipped["exodus side set distribution factors"];
      const std::size_t faces_before = mesh_.faces.size();
      for (std::size_t i = 0; i < count; ++i) {
        const long long element = elements[i];
        if (element < 1 || static_cast<unsigned long long>(element) > num_elements_)
          fail(fmt::format("side set {} (id {}), entry {}: element {} is not in 1..{}", s + 1, set_ids[s], i + 1,
                           element, num_elements_));
        const std::optional<std::size_t> hex = hex_of_element(element);
        if (!hex) {
          ++report_.skipped["exodus side set sides on elements that are not hexes"];
          continue;
        }
        const long long side = sides[i];
        if (side < 1 || side > 6)
          fail(fmt::format("side set {} (id {}), entry {}: side {} of hex element {} is not in 1..6", s + 1, set_ids[s],
                           i + 1, side, element));
        std::array<std::uint32_t, 4> face;
        for (int c = 0; c < 4; ++c) face[c] = mesh_.hexes[*hex][exodus_hex_sides[side - 1][c]];
        mesh_.faces.push_back(face);
        mesh_.face_labels.push_back(set_ids[s]);
        mesh_.face_numbers.numbers.push_back(side_entries_ + i + 1);
      }
      if (mesh_.faces.size() > faces_before) name_label("side set", set_names[s], "surface_", set_ids[s], "quads");
      side_entries_ += count;  // entries are numbered across all side sets, from 1, in findings
    }
  }

  void read_node_sets() {
    const std::size_t num_sets = dimension("num_node_sets").value_or(0);
    if (num_sets > bytes_.size()) fail(fmt::format("num_node_sets is {}, more than the file can hold", num_sets));
    const std::vector<int> set_ids = ids("ns_prop1", num_sets, "node set");
    const std::vector<std::string> set_names = names("ns_names", num_sets);
    std::vector<std::size_t> named;  // the sets with nodes, whose names may go into the report
    std::size_t relabelled = 0;
    for (std::size_t s = 0; s < num_sets; ++s) {
      const std::string k = std::to_string(s + 1);
      const std::size_t count = dimension("num_nod_ns" + k).value_or(0);
      if (count == 0) continue;
      const std::vector<long long> nodes = read_integers("node_ns" + k, *variable("node_ns" + k, 1, true), {count});
      if (has_variable("dist_fact_ns" + k)) ++report_.skipped["exodus node set distribution factors"];
      if (mesh_.point_labels.empty()) mesh_.point_labels.assign(num_nodes_, 0);
      for (std::size_t i = 0; i < count; ++i) {
        const long long node = nodes[i];
        if (node < 1 || static_cast<unsigned long long>(node) > num_nodes_)
          fail(fmt::format("node set {} (id {}), entry {}: node {} is not in 1..{}", s + 1, set_ids[s], i + 1, node,
                           num_nodes_));
        int& label = mesh_.point_labels[static_cast<std::size_t>(node - 1)];
        if (label != 0 && label != set_ids[s]) ++relabelled;
        label = set_ids[s];
      }
      named.push_back(s);
    }
    // A set's name is reported when its label is still on some node (a later set may have taken them all).
    if (!named.empty()) {
      const std::set<int> kept(mesh_.point_labels.begin(), mesh_.point_labels.end());
      for (std::size_t s : named)
        if (kept.count(set_ids[s]) != 0) name_label("node set", set_names[s], "nodelist_", set_ids[s], "vertices");
    }
    if (relabelled > 0) {
      Finding finding;
      finding.severity = Severity::warning;
      finding.code = "node-in-several-node-sets";
      finding.message = fmt::format(
          "{} node(s) are in more than one node set; each takes the id of the last such set in the file as its label",
          relabelled);
      report_.findings.push_back(std::move(finding));
    }
  }

  // Time steps and results are not read: say how many there were.
  void count_results() {
    const std::optional<std::size_t> steps = dimension("time_step");
    if (steps && *steps > 0) report_.skipped["exodus time steps"] += *steps;
    const std::array<std::pair<const char*, const char*>, 7> kinds{{{"num_nod_var", "exodus nodal variables"},
                                                                    {"num_elem_var", "exodus element variables"},
                                                                    {"num_glo_var", "exodus global variables"},
                                                                    {"num_nset_var", "exodus node set variables"},
                                                                    {"num_sset_var", "exodus side set variables"},
                                                                    {"num_edge_var", "exodus edge variables"},
                                                                    {"num_face_var", "exodus face variables"}}};
    for (const auto& kind : kinds) {
      const std::optional<std::size_t> count = dimension(kind.first);
      if (count && *count > 0) report_.skipped[kind.second] += *count;
    }
  }

  ReadResult finish() {
    nc_close(id_);
    open_ = false;
    report_.format = "exodus";
    report_.vertex_numbers_are_ids = report_.hex_numbers_are_ids = true;
    return detail::build_read_result(std::move(mesh_), std::move(report_), source_);
  }

  std::string_view bytes_;
  const std::string& source_;
  const ReadOptions& options_;
  std::vector<char> memory_;
  int id_ = -1;
  bool open_ = false;
  bool classic_ = true;
  std::size_t budget_ = 0;
  std::size_t num_nodes_ = 0;
  std::size_t num_elements_ = 0;
  ReadReport report_;
  // What is read goes here. Hexes are numbered as global elements from 1 until read_number_maps; side set
  // entries are numbered across all side sets, from 1.
  HexMeshSource mesh_;
  std::vector<Block> blocks_;
  std::uint64_t side_entries_ = 0;
};

// ---- writing -------------------------------------------------------------------------------------------

// Defines and fills one netCDF file; every call's status is checked and names the file.
class ExodusWriter {
 public:
  ExodusWriter(const std::filesystem::path& path, const std::string& target) : path_(path), target_(target) {}
  ~ExodusWriter() {
    if (open_) nc_close(id_);
  }
  ExodusWriter(const ExodusWriter&) = delete;
  ExodusWriter& operator=(const ExodusWriter&) = delete;

  void create() {
    check(nc_create(path_.c_str(), NC_CLOBBER | NC_64BIT_OFFSET, &id_), "cannot create it");
    open_ = true;
  }
  // A positive netCDF status is the system's errno (a full disk, a refused permission): a FileError with it.
  void check(int status, const std::string& what) const {
    if (status == NC_NOERR) return;
    const std::string message = fmt::format("cannot write '{}': {} ({})", target_, what, nc_strerror(status));
    if (status > 0) throw FileError(target_, message, status);
    throw std::runtime_error(message);
  }
  int dim(const std::string& name, std::size_t length) {
    int id = -1;
    check(nc_def_dim(id_, name.c_str(), length, &id), "defining dimension " + name);
    return id;
  }
  int var(const std::string& name, nc_type type, std::initializer_list<int> dims) {
    int id = -1;
    const std::vector<int> ids(dims);
    check(nc_def_var(id_, name.c_str(), type, static_cast<int>(ids.size()), ids.data(), &id), "defining variable " + name);
    return id;
  }
  void text(int var, const char* name, const std::string& value) {
    check(nc_put_att_text(id_, var, name, value.size(), value.c_str()), std::string("writing attribute ") + name);
  }
  void close() {
    open_ = false;
    check(nc_close(id_), "closing it");
  }
  [[nodiscard]] int id() const { return id_; }

 private:
  std::filesystem::path path_;
  std::string target_;
  int id_ = -1;
  bool open_ = false;
};

std::vector<char> names(const std::vector<std::string>& list, std::size_t width) {
  std::vector<char> out(list.size() * width, '\0');
  for (std::size_t i = 0; i < list.size(); ++i) std::copy_n(list[i].begin(), std::min(list[i].size(), width - 1), out.begin() + i * width);
  return out;
}

}  // namespace

ReadResult read_exodus(std::string_view bytes, const std::string& source, const ReadOptions& options) {
  const std::lock_guard<std::mutex> lock(netcdf_lock());
  return ExodusReader(bytes, source, options).read();
}

void write_exodus(const std::filesystem::path& path, const HexMesh& mesh, const WriteOptions& options) {
  // Refuse before any file is made; then write beside the target and rename.
  const HexMeshSource lists = detail::export_vertex_lists(mesh, "Exodus II .exo", options);
  write_file_atomically(path, [&](const std::filesystem::path& temporary) {
    detail::write_exodus_lists(temporary, path, lists, options);
  });
}

namespace detail {

void write_exodus_lists(const std::filesystem::path& path, const std::filesystem::path& target_name,
                        const HexMeshSource& lists, const WriteOptions& options) {
  // Everything Exodus stores as 32-bit integers must fit before any file is made.
  constexpr std::size_t most = INT_MAX;
  if (lists.points.size() > most || lists.hexes.size() > most || lists.faces.size() > most)
    throw UnrepresentableError(fmt::format("cannot write this mesh as Exodus II: {} nodes and {} hexes are more than "
                                           "its 32-bit numbers hold",
                                           lists.points.size(), lists.hexes.size()));
  const WriteProgress progress(options, 4);

  // Blocks by hex label; unlabelled hexes take the smallest positive id no label uses.
  std::map<int, std::vector<std::uint32_t>> blocks;
  for (std::size_t i = 0; i < lists.hexes.size(); ++i) blocks[lists.hex_labels[i]].push_back(static_cast<std::uint32_t>(i));
  // A mesh without any label becomes one block quietly; beside labelled hexes, the unlabelled ones get a
  // label of their own, which is worth a warning.
  WriteOptions quiet;
  (void)move_unlabelled_hexes(blocks, blocks.size() > 1 ? options : quiet,
                              "Exodus II puts every element into a block with a positive id");
  // Global element numbers (1-based), blocks in increasing id.
  std::vector<std::uint32_t> element(lists.hexes.size());
  std::uint32_t next = 1;
  for (const auto& block : blocks)
    for (std::uint32_t h : block.second) element[h] = next++;

  // Each labelled face as (element, side): the hex among those with these 4 corners whose side has the
  // face's orientation (the hex export_vertex_lists took it from), else any of them.
  std::map<int, std::vector<std::array<std::int32_t, 2>>> side_sets;
  if (!lists.faces.empty()) {
    const auto key = [](std::array<std::uint32_t, 4> corners) {
      std::sort(corners.begin(), corners.end());
      return corners;
    };
    struct KeyHash {
      std::size_t operator()(const std::array<std::uint32_t, 4>& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (std::uint32_t v : k) h = (h ^ v) * 1099511628211ull;
        return static_cast<std::size_t>(h);
      }
    };
    std::unordered_map<std::array<std::uint32_t, 4>, std::vector<std::size_t>, KeyHash> faces_at;
    for (std::size_t f = 0; f < lists.faces.size(); ++f) faces_at[key(lists.faces[f])].push_back(f);
    std::vector<std::array<std::int32_t, 3>> found(lists.faces.size(), {0, 0, 0});  // element, side, same orientation
    for (std::size_t h = 0; h < lists.hexes.size(); ++h)
      for (int s = 0; s < 6; ++s) {
        std::array<std::uint32_t, 4> corners;
        for (int c = 0; c < 4; ++c) corners[c] = lists.hexes[h][exodus_hex_sides[s][c]];
        const auto at = faces_at.find(key(corners));
        if (at == faces_at.end()) continue;
        for (std::size_t f : at->second) {
          const auto& face = lists.faces[f];
          const auto start = std::find(corners.begin(), corners.end(), face[0]) - corners.begin();
          const bool same = corners[(start + 1) % 4] == face[1];
          if (found[f][0] == 0 || (same && found[f][2] == 0))
            found[f] = {static_cast<std::int32_t>(element[h]), s + 1, same ? 1 : 0};
        }
      }
    for (std::size_t f = 0; f < lists.faces.size(); ++f) {
      if (found[f][0] == 0)
        throw UnrepresentableError(fmt::format("cannot write this mesh as Exodus II: labelled face {} is on no hex", f));
      side_sets[lists.face_labels[f]].push_back({found[f][0], found[f][1]});
    }
  }
  // The number maps (node_num_map, elem_num_map in file element order): written when numbers are given,
  // and left out when they are the positions from 1 or do not fit Exodus's 32-bit integers (then the
  // positions stand).
  const auto number_map = [&options](const FileNumbers& numbers, std::size_t count, const auto& position_of) {
    if (numbers.noun.empty()) return std::vector<int>{};
    std::vector<int> map(count);
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint64_t number = numbers.number(i);
      if (number > most) {
        if (options.warning)
          options.warning(fmt::format("{} {} is larger than Exodus's 32-bit numbers hold: the {}s are numbered "
                                      "1, 2, ... in the file order instead",
                                      numbers.noun, number, numbers.noun));
        return std::vector<int>{};
      }
      map[position_of(i)] = static_cast<int>(number);
    }
    for (std::size_t i = 0; i < count; ++i)
      if (map[i] != static_cast<int>(i + 1)) return map;
    return std::vector<int>{};
  };
  const std::vector<int> node_map = number_map(lists.point_numbers, lists.points.size(), [](std::size_t i) { return i; });
  const std::vector<int> element_map =
      number_map(lists.hex_numbers, lists.hexes.size(), [&](std::size_t h) { return std::size_t{element[h]} - 1; });

  std::map<int, std::vector<std::int32_t>> node_sets;
  for (std::size_t i = 0; i < lists.point_labels.size(); ++i)
    if (lists.point_labels[i] != 0) node_sets[lists.point_labels[i]].push_back(static_cast<std::int32_t>(i + 1));

  const std::lock_guard<std::mutex> lock(netcdf_lock());
  const std::string target = target_name.string();
  ExodusWriter out(path, target);
  out.create();
  const int nc = out.id();
  int old_fill = 0;
  out.check(nc_set_fill(nc, NC_NOFILL, &old_fill), "setting the fill mode");  // every value is written
  const int global = NC_GLOBAL;
  const float version = 8.0F;
  const int word_size = 8, large_model = 1, name_length = 32, int64_status = 0;
  out.check(nc_put_att_float(nc, global, "api_version", NC_FLOAT, 1, &version), "writing api_version");
  out.check(nc_put_att_float(nc, global, "version", NC_FLOAT, 1, &version), "writing version");
  out.check(nc_put_att_int(nc, global, "floating_point_word_size", NC_INT, 1, &word_size), "writing floating_point_word_size");
  out.check(nc_put_att_int(nc, global, "file_size", NC_INT, 1, &large_model), "writing file_size");
  out.check(nc_put_att_int(nc, global, "maximum_name_length", NC_INT, 1, &name_length), "writing maximum_name_length");
  out.check(nc_put_att_int(nc, global, "int64_status", NC_INT, 1, &int64_status), "writing int64_status");
  out.text(global, "title", "written by hexdual");

  // netCDF cannot have a fixed dimension of length 0: Exodus leaves out the dimensions (and variables) of
  // what a file has none of.
  constexpr std::size_t name_width = 33;
  const int len_string = out.dim("len_string", 33);
  out.dim("len_line", 81);
  out.dim("four", 4);
  const int len_name = out.dim("len_name", name_width);
  const int time_step = out.dim("time_step", NC_UNLIMITED);
  const int num_dim = out.dim("num_dim", 3);
  (void)len_string;
  const std::size_t n = lists.points.size();
  int num_nodes = -1;
  if (n > 0) num_nodes = out.dim("num_nodes", n);
  int num_elem = -1;
  if (!lists.hexes.empty()) num_elem = out.dim("num_elem", lists.hexes.size());
  const int time_whole = out.var("time_whole", NC_DOUBLE, {time_step});
  (void)time_whole;
  const int coor_names = out.var("coor_names", NC_CHAR, {num_dim, len_name});
  std::array<int, 3> coords{-1, -1, -1};
  if (n > 0) {
    const std::array<const char*, 3> axis{"coordx", "coordy", "coordz"};
    for (int a = 0; a < 3; ++a) coords[a] = out.var(axis[a], NC_DOUBLE, {num_nodes});
  }

  struct Defined {
    int ids = -1, status = -1, names = -1;
  };
  // The ids, status and names variables of blocks or sets, all of one count dimension.
  const auto define_entities = [&](const char* count_dim, const char* prefix, std::size_t count) {
    Defined d;
    if (count == 0) return d;
    const int dim = out.dim(count_dim, count);
    d.status = out.var(std::string(prefix) + "_status", NC_INT, {dim});
    d.ids = out.var(std::string(prefix) + "_prop1", NC_INT, {dim});
    out.text(d.ids, "name", "ID");
    d.names = out.var(std::string(prefix) + "_names", NC_CHAR, {dim, len_name});
    return d;
  };
  const int node_map_var = node_map.empty() ? -1 : out.var("node_num_map", NC_INT, {num_nodes});
  const int element_map_var = element_map.empty() ? -1 : out.var("elem_num_map", NC_INT, {num_elem});
  const Defined block_vars = define_entities("num_el_blk", "eb", blocks.size());
  std::vector<int> connect;
  {
    std::size_t k = 1;
    for (const auto& block : blocks) {
      const int count = out.dim(fmt::format("num_el_in_blk{}", k), block.second.size());
      const int nodes = out.dim(fmt::format("num_nod_per_el{}", k), 8);
      connect.push_back(out.var(fmt::format("connect{}", k), NC_INT, {count, nodes}));
      out.text(connect.back(), "elem_type", "HEX8");
      ++k;
    }
  }
  const Defined side_vars = define_entities("num_side_sets", "ss", side_sets.size());
  std::vector<std::array<int, 2>> side_lists;
  {
    std::size_t k = 1;
    for (const auto& set : side_sets) {
      const int count = out.dim(fmt::format("num_side_ss{}", k), set.second.size());
      side_lists.push_back({out.var(fmt::format("elem_ss{}", k), NC_INT, {count}),
                            out.var(fmt::format("side_ss{}", k), NC_INT, {count})});
      ++k;
    }
  }
  const Defined node_vars = define_entities("num_node_sets", "ns", node_sets.size());
  std::vector<int> node_lists;
  {
    std::size_t k = 1;
    for (const auto& set : node_sets) {
      const int count = out.dim(fmt::format("num_nod_ns{}", k), set.second.size());
      node_lists.push_back(out.var(fmt::format("node_ns{}", k), NC_INT, {count}));
      ++k;
    }
  }
  out.check(nc_enddef(nc), "ending the definitions");
  progress.item(1);

  const std::vector<char> axis_names = names({"X", "Y", "Z"}, name_width);
  out.check(nc_put_var_text(nc, coor_names, axis_names.data()), "writing coor_names");
  if (n > 0) {
    std::vector<double> values(n);
    for (int a = 0; a < 3; ++a) {
      for (std::size_t i = 0; i < n; ++i) values[i] = lists.points[i][a];
      out.check(nc_put_var_double(nc, coords[a], values.data()), "writing coordinates");
    }
  }
  if (!node_map.empty()) out.check(nc_put_var_int(nc, node_map_var, node_map.data()), "writing node_num_map");
  if (!element_map.empty()) out.check(nc_put_var_int(nc, element_map_var, element_map.data()), "writing elem_num_map");
  progress.item(2);

  // Ids, status 1 and names of blocks or sets, keyed by id: the label's name (WriteOptions::label_names)
  // when it fits and is no other's, else PREFIXid.
  const auto put_entities = [&](const Defined& d, const std::vector<int>& ids, const char* name_prefix,
                                const std::map<int, std::string>& given, std::string_view kind) {
    if (ids.empty()) return;
    const std::vector<int> status(ids.size(), 1);
    std::set<std::string> taken;
    for (int id : ids) taken.insert(fmt::format("{}{}", name_prefix, id));
    std::vector<std::string> labels;
    for (int id : ids) {
      const auto name = given.find(id);
      const std::string fallback = fmt::format("{}{}", name_prefix, id);
      if (name == given.end() || name->second.empty() || name->second == fallback) {
        labels.push_back(fallback);
        continue;
      }
      // Exodus pads names with blanks, so readers drop the blanks a name ends in: written without them.
      std::string written = name->second;
      while (!written.empty() && written.back() == ' ') written.pop_back();
      const char* why = written.size() >= name_width  ? "it is longer than Exodus's 32 characters"
                        : written.empty()              ? "it is all blanks"
                        : !taken.insert(written).second ? "another one has it too"
                                                        : nullptr;
      labels.push_back(why == nullptr ? written : fallback);
      if (why == nullptr && written != name->second && options.warning)
        options.warning(fmt::format("the {} with id {} is named '{}': written as '{}', since Exodus readers drop the "
                                    "blanks a name ends in", kind, id, name->second, written));
      if (why != nullptr && options.warning)
        options.warning(fmt::format("the {} with id {} is named '{}', but {}: written as {}", kind, id, name->second,
                                    why, fallback));
    }
    const std::vector<char> text = names(labels, name_width);
    out.check(nc_put_var_int(nc, d.status, status.data()), "writing entity status");
    out.check(nc_put_var_int(nc, d.ids, ids.data()), "writing entity ids");
    out.check(nc_put_var_text(nc, d.names, text.data()), "writing entity names");
  };
  std::vector<int> ids;
  for (const auto& block : blocks) ids.push_back(block.first);
  // Only labels that are on hexes name blocks: the unlabelled hexes' block takes a free id, which may be
  // the label of a set that no hex has any more.
  std::map<int, std::string> block_names;
  const std::set<int> hex_labels(lists.hex_labels.begin(), lists.hex_labels.end());
  for (const auto& [label, name] : options.label_names.hexes)
    if (label != 0 && hex_labels.count(label) != 0) block_names[label] = name;
  put_entities(block_vars, ids, "block_", block_names, "element block");
  {
    std::size_t k = 0;
    std::vector<int> corners;
    for (const auto& block : blocks) {
      corners.clear();
      for (std::uint32_t h : block.second)
        for (std::uint32_t c : lists.hexes[h]) corners.push_back(static_cast<int>(c + 1));
      out.check(nc_put_var_int(nc, connect[k++], corners.data()), "writing connectivity");
    }
  }
  progress.item(3);
  ids.clear();
  for (const auto& set : side_sets) ids.push_back(set.first);
  put_entities(side_vars, ids, "surface_", options.label_names.quads, "side set");
  {
    std::size_t k = 0;
    for (const auto& set : side_sets) {
      std::vector<int> elements, sides;
      for (const auto& entry : set.second) {
        elements.push_back(entry[0]);
        sides.push_back(entry[1]);
      }
      out.check(nc_put_var_int(nc, side_lists[k][0], elements.data()), "writing side set elements");
      out.check(nc_put_var_int(nc, side_lists[k][1], sides.data()), "writing side set sides");
      ++k;
    }
  }
  ids.clear();
  for (const auto& set : node_sets) ids.push_back(set.first);
  put_entities(node_vars, ids, "nodelist_", options.label_names.vertices, "node set");
  {
    std::size_t k = 0;
    for (const auto& set : node_sets) out.check(nc_put_var_int(nc, node_lists[k++], set.second.data()), "writing node sets");
  }
  out.close();
  progress.finish();
}

}  // namespace detail

}  // namespace hexdual
