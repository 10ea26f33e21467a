#include "hexdual/mesh/hex_mesh.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "hexdual/mesh/edit_log.h"
#include "hexdual/topology/huge_pages.h"
#include "hexdual/topology/make_room.h"

namespace hexdual {

std::array<Vec3, 8> HexMesh::hex_corners(HexHandle h) const {
  std::array<Vec3, 8> corners;
  const auto v = topology_.hex_vertices(h);
  for (int i = 0; i < 8; ++i) corners[i] = positions_[v[i].index()];
  return corners;
}

Vec3 HexMesh::centroid(EdgeHandle e) const {
  const auto v = topology_.edge_vertices(e);
  return 0.5 * (position(v[0]) + position(v[1]));
}

Vec3 HexMesh::centroid(QuadHandle q) const {
  Vec3 sum = Vec3::Zero();
  for (VertexHandle v : topology_.quad_vertices(q)) sum += position(v);
  return sum / 4.0;
}

Vec3 HexMesh::centroid(HexHandle h) const {
  Vec3 sum = Vec3::Zero();
  for (VertexHandle v : topology_.hex_vertices(h)) sum += position(v);
  return sum / 8.0;
}

namespace {

// Sets labels[index] = label, allocating the (all-zero) label array on the first label that is not 0.
/// Lets store_label(labels, _, capacity, label) go through without allocating.
void make_room_for_label(std::vector<int>& labels, std::size_t capacity, int label) {
  if (labels.empty() && label == 0) return;
  if (labels.size() < capacity) make_room(labels, capacity - labels.size());
}

void store_label(std::vector<int>& labels, std::size_t index, std::size_t capacity, int label) {
  if (labels.empty() && label == 0) return;
  if (labels.size() < capacity) labels.resize(capacity, 0);
  labels[index] = label;
}

template <class H, std::size_t N>
std::array<H, N> handles_of(const std::array<std::uint32_t, 8>& indices) {
  std::array<H, N> result;
  for (std::size_t i = 0; i < N; ++i) result[i] = H(indices[i]);
  return result;
}

template <class H, std::size_t N>
std::array<H, N> handles_of(const std::array<std::uint32_t, 6>& indices) {
  std::array<H, N> result;
  for (std::size_t i = 0; i < N; ++i) result[i] = H(indices[i]);
  return result;
}

Edit edit_of(Edit::Kind kind, std::uint32_t index) {
  Edit edit;
  edit.kind = kind;
  edit.index = index;
  return edit;
}

// Sets labels[index], an entity's label of the kind the edit names, recording the change in `log` if any.
void set_label(EditLog* log, std::vector<int>& labels, std::size_t capacity, Edit::Kind kind, std::uint32_t index,
               int label) {
  make_room_for_label(labels, capacity, label);
  if (log != nullptr) {
    log->make_room_for_one();
    Edit edit = edit_of(kind, index);
    edit.old_label = labels.empty() ? 0 : labels[index];
    edit.new_label = label;
    log->record(edit);
  }
  store_label(labels, index, capacity, label);
}

}  // namespace

// ---- the entity's full description, as an edit log keeps it -----------------------------------------------

namespace {

Edit describe_edge(const HexTopology& t, EdgeHandle e, Edit::Kind kind) {
  Edit edit = edit_of(kind, e.index());
  edit.vertices[0] = t.edge_vertices(e)[0].index();
  edit.vertices[1] = t.edge_vertices(e)[1].index();
  return edit;
}

Edit describe_quad(const HexMesh& mesh, QuadHandle q, Edit::Kind kind) {
  Edit edit = edit_of(kind, q.index());
  const auto v = mesh.topology().quad_vertices(q);
  const auto e = mesh.topology().quad_edges(q);
  for (int i = 0; i < 4; ++i) {
    edit.vertices[i] = v[i].index();
    edit.below[i] = e[i].index();
  }
  edit.new_label = mesh.quad_label(q);
  return edit;
}

Edit describe_hex(const HexMesh& mesh, HexHandle h, Edit::Kind kind) {
  Edit edit = edit_of(kind, h.index());
  const auto v = mesh.topology().hex_vertices(h);
  const auto q = mesh.topology().hex_quads(h);
  for (int i = 0; i < 8; ++i) edit.vertices[i] = v[i].index();
  for (int f = 0; f < 6; ++f) edit.below[f] = q[f].index();
  edit.new_label = mesh.hex_label(h);
  return edit;
}

}  // namespace

// Every edit allocates what it needs (room in the log, in the label arrays, in the kernel's arrays) before its
// first change, so that it is all-or-nothing even when memory runs out.

namespace {

// A setter's handle must be live: an index past the arrays would write into other memory.
template <class H>
void require_live(const HexTopology& t, H h, const char* what, const char* kind) {
  if (!t.is_alive(h)) throw TopologyError(std::string(what) + ": " + kind + " " + std::to_string(h.index()) + " does not exist");
}

}  // namespace

void HexMesh::set_position(VertexHandle v, const Vec3& p) {
  require_live(topology_, v, "set_position", "vertex");
  if (log_) {
    log_.log->make_room_for_one();
    Edit edit = edit_of(Edit::Kind::set_position, v.index());
    edit.old_position = positions_[v.index()];
    edit.new_position = p;
    log_.log->record(edit);
  }
  positions_[v.index()] = p;
}

void HexMesh::set_vertex_label(VertexHandle v, int label) {
  require_live(topology_, v, "set_vertex_label", "vertex");
  set_label(log_.log, vertex_labels_, topology_.vertex_capacity(), Edit::Kind::set_vertex_label, v.index(), label);
}

void HexMesh::set_hex_label(HexHandle h, int label) {
  require_live(topology_, h, "set_hex_label", "hex");
  set_label(log_.log, hex_labels_, topology_.hex_capacity(), Edit::Kind::set_hex_label, h.index(), label);
}

void HexMesh::set_quad_label(QuadHandle q, int label) {
  require_live(topology_, q, "set_quad_label", "quad");
  set_label(log_.log, quad_labels_, topology_.quad_capacity(), Edit::Kind::set_quad_label, q.index(), label);
}

void HexMesh::record_quad_successor(QuadHandle old, QuadHandle now) {
  if (!log_) return;
  Edit edit = edit_of(Edit::Kind::succeed_quad, now.index());
  edit.old_quad = old.index();
  edit.new_quad = now.index();
  log_.log->record(edit);
}

void HexMesh::record_labels_carried() {
  if (log_) log_.log->record(edit_of(Edit::Kind::labels_carried, 0));
}

VertexHandle HexMesh::add_vertex(const Vec3& position, int label) {
  if (log_) log_.log->make_room_for_one();
  make_room(positions_, 1);
  make_room_for_label(vertex_labels_, topology_.vertex_capacity() + std::size_t{1}, label);
  const VertexHandle v = topology_.add_vertex();
  positions_.push_back(position);
  if (!vertex_labels_.empty()) vertex_labels_.push_back(0);
  store_label(vertex_labels_, v.index(), topology_.vertex_capacity(), label);
  if (log_) {
    Edit edit = edit_of(Edit::Kind::add_vertex, v.index());
    edit.new_position = position;
    edit.new_label = label;
    log_.log->record(edit);
  }
  return v;
}

EdgeHandle HexMesh::add_edge(VertexHandle a, VertexHandle b) {
  if (log_) log_.log->make_room_for_one();
  const EdgeHandle e = topology_.add_edge(a, b);
  if (log_) log_.log->record(describe_edge(topology_, e, Edit::Kind::add_edge));
  return e;
}

QuadHandle HexMesh::add_quad(const std::array<VertexHandle, 4>& v, const std::array<EdgeHandle, 4>& e, int label) {
  if (log_) log_.log->make_room_for_one();
  make_room_for_label(quad_labels_, topology_.quad_capacity() + std::size_t{1}, label);
  const QuadHandle q = topology_.add_quad(v, e);
  if (!quad_labels_.empty()) quad_labels_.resize(topology_.quad_capacity(), 0);
  store_label(quad_labels_, q.index(), topology_.quad_capacity(), label);
  if (log_) log_.log->record(describe_quad(*this, q, Edit::Kind::add_quad));
  return q;
}

HexHandle HexMesh::add_hex(const std::array<VertexHandle, 8>& v, const std::array<QuadHandle, 6>& q, int label) {
  if (log_) log_.log->make_room_for_one();
  make_room_for_label(hex_labels_, topology_.hex_capacity() + std::size_t{1}, label);
  const HexHandle h = topology_.add_hex(v, q);
  if (!hex_labels_.empty()) hex_labels_.push_back(0);
  store_label(hex_labels_, h.index(), topology_.hex_capacity(), label);
  if (log_) log_.log->record(describe_hex(*this, h, Edit::Kind::add_hex));
  return h;
}

void HexMesh::replace_hex_quad(HexHandle h, int face, QuadHandle q) {
  if (log_) log_.log->make_room_for_one();
  const QuadHandle old = topology_.is_alive(h) && face >= 0 && face < 6 ? topology_.hex_quads(h)[face] : QuadHandle();
  topology_.replace_hex_quad(h, face, q);
  if (log_) {
    Edit edit = edit_of(Edit::Kind::replace_hex_quad, h.index());
    edit.face = face;
    edit.old_quad = old.index();
    edit.new_quad = q.index();
    log_.log->record(edit);
  }
}

void HexMesh::delete_vertex(VertexHandle v) {
  if (log_) log_.log->make_room_for_one();
  Edit edit = edit_of(Edit::Kind::delete_vertex, v.index());
  if (log_) {
    edit.old_position = position(v);
    edit.old_label = vertex_label(v);
  }
  topology_.delete_vertex(v);
  if (log_) log_.log->record(edit);
}

void HexMesh::delete_edge(EdgeHandle e) {
  if (log_) log_.log->make_room_for_one();
  const Edit edit = log_ && topology_.is_alive(e) ? describe_edge(topology_, e, Edit::Kind::delete_edge) : Edit{};
  topology_.delete_edge(e);
  if (log_) log_.log->record(edit);
}

void HexMesh::delete_quad(QuadHandle q) {
  if (log_) log_.log->make_room_for_one();
  const Edit edit = log_ && topology_.is_alive(q) ? describe_quad(*this, q, Edit::Kind::delete_quad) : Edit{};
  topology_.delete_quad(q);
  if (log_) log_.log->record(edit);
}

void HexMesh::delete_hex(HexHandle h) {
  if (log_) log_.log->make_room_for_one();
  const Edit edit = log_ && topology_.is_alive(h) ? describe_hex(*this, h, Edit::Kind::delete_hex) : Edit{};
  topology_.delete_hex(h);
  if (log_) log_.log->record(edit);
}

void HexMesh::revive_vertex(VertexHandle v, const Vec3& position, int label) {
  make_room_for_label(vertex_labels_, topology_.vertex_capacity(), label);
  topology_.revive_vertex(v);
  positions_[v.index()] = position;
  store_label(vertex_labels_, v.index(), topology_.vertex_capacity(), label);
}

void HexMesh::revive_edge(EdgeHandle e, VertexHandle a, VertexHandle b) { topology_.revive_edge(e, a, b); }

void HexMesh::revive_quad(QuadHandle q, const std::array<VertexHandle, 4>& v, const std::array<EdgeHandle, 4>& e,
                          int label) {
  make_room_for_label(quad_labels_, topology_.quad_capacity(), label);
  topology_.revive_quad(q, v, e);
  store_label(quad_labels_, q.index(), topology_.quad_capacity(), label);
}

void HexMesh::revive_hex(HexHandle h, const std::array<VertexHandle, 8>& v, const std::array<QuadHandle, 6>& q,
                         int label) {
  make_room_for_label(hex_labels_, topology_.hex_capacity(), label);
  topology_.revive_hex(h, v, q);
  store_label(hex_labels_, h.index(), topology_.hex_capacity(), label);
}

void HexMesh::swap_contents(HexMesh& other) noexcept {
  std::swap(topology_, other.topology_);
  positions_.swap(other.positions_);
  vertex_labels_.swap(other.vertex_labels_);
  hex_labels_.swap(other.hex_labels_);
  quad_labels_.swap(other.quad_labels_);
}

HexMesh& HexMesh::operator=(const HexMesh& other) {
  if (this != &other) replace_with(other);  // the copy is made before anything changes
  return *this;
}

HexMesh& HexMesh::operator=(HexMesh&& other) {
  if (this != &other) {
    if (log_) {
      replace_with(std::move(other));
    } else {
      HexMesh taken(std::move(other));  // frees the old contents now, as a move-assignment should
      swap_contents(taken);
      log_.log = taken.log_.log;
    }
  }
  return *this;
}

void HexMesh::replace_with(HexMesh replacement) {
  if (log_) log_.log->make_room_for_replacement();  // all that allocates, before the mesh changes
  swap_contents(replacement);
  if (log_) log_.log->record_replacement(replacement);
}

// ---- the edit log ----------------------------------------------------------------------------------------

EditLog::EditLog(const EditLog& other) : edits_(other.edits_) {  // a copy is no run's log
  states_.reserve(other.states_.size());
  for (const auto& state : other.states_) states_.push_back(std::make_shared<ReplacedState>(*state));
}

EditLog& EditLog::operator=(const EditLog& other) {
  if (this != &other) {
    EditLog copy(other);
    *this = std::move(copy);
  }
  return *this;
}

void EditLog::make_room_for_replacement() {
  make_room(edits_, 1);
  make_room(states_, 1);
  if (!pending_) pending_ = std::make_shared<ReplacedState>();
}

void EditLog::record_replacement(HexMesh& replaced) noexcept {
  pending_->other.swap_contents(replaced);
  pending_->applied = true;
  Edit edit;
  edit.kind = Edit::Kind::replace_mesh;
  edit.index = static_cast<std::uint32_t>(states_.size());
  states_.push_back(std::move(pending_));
  edits_.push_back(edit);
}

void EditLog::append(const EditLog& other) {
  make_room(edits_, other.edits_.size());
  make_room(states_, other.states_.size());
  const std::size_t first = edits_.size();
  const auto offset = static_cast<std::uint32_t>(states_.size());
  edits_.insert(edits_.end(), other.edits_.begin(), other.edits_.end());
  states_.insert(states_.end(), other.states_.begin(), other.states_.end());
  if (offset == 0 || other.states_.empty()) return;
  for (std::size_t i = first; i < edits_.size(); ++i)
    if (edits_[i].kind == Edit::Kind::replace_mesh) edits_[i].index += offset;
}

void EditLog::clear() {
  edits_.clear();
  states_.clear();
}

void EditLog::truncate(std::size_t n) {
  edits_.resize(std::min(n, edits_.size()));
  // The states are numbered in the order of their records, so those kept are the first ones.
  const auto kept = std::count_if(edits_.begin(), edits_.end(), [](const Edit& e) { return e.kind == Edit::Kind::replace_mesh; });
  states_.erase(states_.begin() + kept, states_.end());
}

std::span<const Edit> EditLog::edits_since_replacement() const {
  const auto last = std::find_if(edits_.rbegin(), edits_.rend(), [](const Edit& e) { return e.kind == Edit::Kind::replace_mesh; });
  return {last.base(), edits_.end()};
}

void EditLog::check_replacements(bool forward) const {
  for (const auto& state : states_)
    if (state->applied == forward)
      throw std::logic_error(forward ? "EditLog: redoing a replacement of the mesh that is not undone"
                                     : "EditLog: undoing a replacement of the mesh that is not applied");
}

void EditLog::swap_replaced_state(HexMesh& mesh, const Edit& replacement, bool forward) const {
  ReplacedState& state = *states_[replacement.index];
  mesh.swap_contents(state.other);
  state.applied = forward;
}

// ---- undo and redo ----------------------------------------------------------------------------------------

namespace {

// Performs the edit's inverse (forward = false) or the edit again (forward = true) on a mesh with no log.
void replay(HexMesh& mesh, const EditLog& log, const Edit& edit, bool forward) {
  using Kind = Edit::Kind;
  const bool creates = (edit.kind == Kind::add_vertex || edit.kind == Kind::add_edge || edit.kind == Kind::add_quad ||
                        edit.kind == Kind::add_hex) == forward;
  switch (edit.kind) {
    case Kind::add_vertex:
    case Kind::delete_vertex: {
      const VertexHandle v(edit.index);
      if (creates)
        mesh.revive_vertex(v, edit.kind == Kind::add_vertex ? edit.new_position : edit.old_position,
                           edit.kind == Kind::add_vertex ? edit.new_label : edit.old_label);
      else
        mesh.delete_vertex(v);
      return;
    }
    case Kind::add_edge:
    case Kind::delete_edge:
      if (creates)
        mesh.revive_edge(EdgeHandle(edit.index), VertexHandle(edit.vertices[0]), VertexHandle(edit.vertices[1]));
      else
        mesh.delete_edge(EdgeHandle(edit.index));
      return;
    case Kind::add_quad:
    case Kind::delete_quad:
      if (creates)
        mesh.revive_quad(QuadHandle(edit.index), handles_of<VertexHandle, 4>(edit.vertices),
                         handles_of<EdgeHandle, 4>(edit.below), edit.new_label);
      else
        mesh.delete_quad(QuadHandle(edit.index));
      return;
    case Kind::add_hex:
    case Kind::delete_hex:
      if (creates)
        mesh.revive_hex(HexHandle(edit.index), handles_of<VertexHandle, 8>(edit.vertices),
                        handles_of<QuadHandle, 6>(edit.below), edit.new_label);
      else
        mesh.delete_hex(HexHandle(edit.index));
      return;
    case Kind::replace_hex_quad:
      mesh.replace_hex_quad(HexHandle(edit.index), edit.face, QuadHandle(forward ? edit.new_quad : edit.old_quad));
      return;
    case Kind::set_position:
      mesh.set_position(VertexHandle(edit.index), forward ? edit.new_position : edit.old_position);
      return;
    case Kind::set_vertex_label:
      mesh.set_vertex_label(VertexHandle(edit.index), forward ? edit.new_label : edit.old_label);
      return;
    case Kind::set_hex_label:
      mesh.set_hex_label(HexHandle(edit.index), forward ? edit.new_label : edit.old_label);
      return;
    case Kind::set_quad_label:
      mesh.set_quad_label(QuadHandle(edit.index), forward ? edit.new_label : edit.old_label);
      return;
    case Kind::succeed_quad:
    case Kind::labels_carried:
      return;  // records for carry_quad_labels, no change
    case Kind::replace_mesh:
      log.swap_replaced_state(mesh, edit, forward);
      return;
  }
}

// Detaches the mesh's log for the scope, so that replaying does not record.
class DetachedLog {
 public:
  explicit DetachedLog(HexMesh& mesh) : mesh_(mesh), log_(mesh.edit_log()) { mesh.set_edit_log(nullptr); }
  ~DetachedLog() { mesh_.set_edit_log(log_); }
  DetachedLog(const DetachedLog&) = delete;
  DetachedLog& operator=(const DetachedLog&) = delete;

 private:
  HexMesh& mesh_;
  EditLog* log_;
};

}  // namespace

void HexMesh::release_deleted_tail(const HexTopology::Capacities& floor) {
  topology_.release_deleted_tail(floor);
  positions_.resize(topology_.vertex_capacity());
  if (!vertex_labels_.empty()) vertex_labels_.resize(topology_.vertex_capacity());
  if (!hex_labels_.empty()) hex_labels_.resize(topology_.hex_capacity());
  if (!quad_labels_.empty()) quad_labels_.resize(topology_.quad_capacity());
}

void undo_edits(HexMesh& mesh, const EditLog& log) {
  log.check_replacements(false);
  const DetachedLog detached(mesh);
  for (auto it = log.edits().rbegin(); it != log.edits().rend(); ++it) replay(mesh, log, *it, false);
}

void redo_edits(HexMesh& mesh, const EditLog& log) {
  log.check_replacements(true);
  const DetachedLog detached(mesh);
  for (const Edit& edit : log.edits()) replay(mesh, log, edit, true);
}

HexMesh HexMesh::from_parts(HexTopology topology, std::vector<Vec3> positions, std::vector<int> vertex_labels,
                            std::vector<int> hex_labels, std::vector<int> quad_labels) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("HexMesh::from_parts: ") + what);
  };
  require(positions.size() == topology.vertex_capacity(), "one position per vertex slot");
  require(vertex_labels.empty() || vertex_labels.size() == topology.vertex_capacity(), "one label per vertex slot");
  require(hex_labels.empty() || hex_labels.size() == topology.hex_capacity(), "one label per hex slot");
  require(quad_labels.empty() || quad_labels.size() == topology.quad_capacity(), "one label per quad slot");
  // Labels are stored only when some label is not 0.
  const auto all_zero = [](const std::vector<int>& labels) {
    return std::all_of(labels.begin(), labels.end(), [](int label) { return label == 0; });
  };
  if (all_zero(vertex_labels)) vertex_labels = {};
  if (all_zero(hex_labels)) hex_labels = {};
  if (all_zero(quad_labels)) quad_labels = {};
  HexMesh mesh;
  mesh.topology_ = std::move(topology);
  mesh.positions_ = std::move(positions);
  mesh.vertex_labels_ = std::move(vertex_labels);
  mesh.hex_labels_ = std::move(hex_labels);
  mesh.quad_labels_ = std::move(quad_labels);
  return mesh;
}

void HexMesh::reserve(std::size_t vertices, std::size_t edges, std::size_t quads, std::size_t hexes) {
  topology_.reserve(vertices, edges, quads, hexes);
  reserve_with_huge_pages(positions_, vertices);
}

// All-or-nothing: the new arrays are allocated before the kernel compacts (which is all-or-nothing itself);
// after it nothing allocates.
CompactionMap HexMesh::compact() {
  // A log's records name handles that compaction renumbers: undoing them afterwards would edit other entities.
  if (log_) throw std::logic_error("HexMesh::compact: an edit log is attached (a journal step is running): compact outside it");
  std::vector<Vec3> positions(topology_.num_vertices(), Vec3::Zero());
  std::vector<int> vertex_labels(vertex_labels_.empty() ? 0 : topology_.num_vertices(), 0);
  std::vector<int> hex_labels(hex_labels_.empty() ? 0 : topology_.num_hexes(), 0);
  std::vector<int> quad_labels(quad_labels_.empty() ? 0 : topology_.num_quads(), 0);
  CompactionMap map = topology_.compact();
  for (std::size_t i = 0; i < map.vertices.size(); ++i) {
    if (!map.vertices[i].is_valid()) continue;
    positions[map.vertices[i].index()] = positions_[i];
    if (!vertex_labels.empty()) vertex_labels[map.vertices[i].index()] = vertex_labels_[i];
  }
  for (std::size_t i = 0; i < map.hexes.size(); ++i)
    if (map.hexes[i].is_valid() && !hex_labels.empty()) hex_labels[map.hexes[i].index()] = hex_labels_[i];
  for (std::size_t i = 0; i < map.quads.size(); ++i)
    if (map.quads[i].is_valid() && !quad_labels.empty()) quad_labels[map.quads[i].index()] = quad_labels_[i];
  positions_ = std::move(positions);
  vertex_labels_ = std::move(vertex_labels);
  hex_labels_ = std::move(hex_labels);
  quad_labels_ = std::move(quad_labels);
  return map;
}

std::size_t HexMesh::memory_bytes() const {
  return topology_.memory_bytes() + positions_.capacity() * sizeof(Vec3) +
         (vertex_labels_.capacity() + hex_labels_.capacity() + quad_labels_.capacity()) * sizeof(int);
}

}  // namespace hexdual
