#include "hexdual/generate/grid.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace hexdual {

namespace {

void check_options(const GridOptions& o) {
  const auto require_count = [](int n, const char* name) {
    if (n < 1) throw std::invalid_argument(std::string("make_grid: ") + name + " = " + std::to_string(n) + ", must be >= 1");
  };
  require_count(o.nx, "nx");
  require_count(o.ny, "ny");
  require_count(o.nz, "nz");
  const char* spacing_names[3] = {"spacing.x", "spacing.y", "spacing.z"};
  const char* origin_names[3] = {"origin.x", "origin.y", "origin.z"};
  for (int a = 0; a < 3; ++a)
    if (!(o.spacing[a] > 0.0))
      throw std::invalid_argument(std::string("make_grid: ") + spacing_names[a] + " = " + std::to_string(o.spacing[a]) +
                                  ", must be > 0");
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(o.spacing[a]) || !std::isfinite(o.origin[a]))
      throw std::invalid_argument(std::string("make_grid: ") + (std::isfinite(o.origin[a]) ? spacing_names[a] : origin_names[a]) +
                                  " is not finite");
  if (!(o.jitter >= 0.0 && o.jitter < max_grid_jitter))
    throw std::invalid_argument("make_grid: jitter = " + std::to_string(o.jitter) +
                                ", must be in [0, 1/6) so that every hex stays valid");
  const double hexes = double(o.nx) * o.ny * o.nz;
  if (3.0 * (o.nx + 1.0) * (o.ny + 1.0) * (o.nz + 1.0) >= double(Handle<VertexTag>::invalid_index) || hexes >= 1e9)
    throw std::invalid_argument("make_grid: " + std::to_string(o.nx) + " x " + std::to_string(o.ny) + " x " +
                                std::to_string(o.nz) + " is too many hexes for 32-bit handles");
}

// Index arithmetic of the structured grid. Each family (vertices, edges along x/y/z, quads normal to x/y/z,
// hexes) is numbered i fastest, then j, then k; edge and quad families follow one another in x, y, z order.
class GridNumbering {
 public:
  explicit GridNumbering(const GridOptions& o) : nx_(o.nx), ny_(o.ny), nz_(o.nz) {}

  [[nodiscard]] std::uint32_t num_vertices() const { return (nx_ + 1) * (ny_ + 1) * (nz_ + 1); }
  [[nodiscard]] std::uint32_t num_edges() const { return x_edges() + y_edges() + z_edges(); }
  [[nodiscard]] std::uint32_t num_quads() const { return x_quads() + y_quads() + z_quads(); }
  [[nodiscard]] std::uint32_t num_hexes() const { return nx_ * ny_ * nz_; }

  [[nodiscard]] VertexHandle vertex(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return VertexHandle(i + (nx_ + 1) * (j + (ny_ + 1) * k));
  }
  [[nodiscard]] EdgeHandle x_edge(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return EdgeHandle(i + nx_ * (j + (ny_ + 1) * k));
  }
  [[nodiscard]] EdgeHandle y_edge(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return EdgeHandle(x_edges() + i + (nx_ + 1) * (j + ny_ * k));
  }
  [[nodiscard]] EdgeHandle z_edge(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return EdgeHandle(x_edges() + y_edges() + i + (nx_ + 1) * (j + (ny_ + 1) * k));
  }
  [[nodiscard]] QuadHandle x_quad(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return QuadHandle(i + (nx_ + 1) * (j + ny_ * k));
  }
  [[nodiscard]] QuadHandle y_quad(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return QuadHandle(x_quads() + i + nx_ * (j + (ny_ + 1) * k));
  }
  [[nodiscard]] QuadHandle z_quad(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return QuadHandle(x_quads() + y_quads() + i + nx_ * (j + ny_ * k));
  }

  std::uint32_t nx_, ny_, nz_;

 private:
  [[nodiscard]] std::uint32_t x_edges() const { return nx_ * (ny_ + 1) * (nz_ + 1); }
  [[nodiscard]] std::uint32_t y_edges() const { return (nx_ + 1) * ny_ * (nz_ + 1); }
  [[nodiscard]] std::uint32_t z_edges() const { return (nx_ + 1) * (ny_ + 1) * nz_; }
  [[nodiscard]] std::uint32_t x_quads() const { return (nx_ + 1) * ny_ * nz_; }
  [[nodiscard]] std::uint32_t y_quads() const { return nx_ * (ny_ + 1) * nz_; }
  [[nodiscard]] std::uint32_t z_quads() const { return nx_ * ny_ * (nz_ + 1); }
};

// The kernel numbers fresh entities 0, 1, 2, ...; the builder relies on that and checks it.
template <class H>
void expect_handle(H made, H expected) {
  if (made != expected) throw std::logic_error("make_grid: the kernel did not number new entities densely");
}

void add_vertices(HexMesh& mesh, const GridOptions& o, const GridNumbering& n) {
  std::mt19937_64 random(o.seed);
  std::uniform_real_distribution<double> offset(-o.jitter, o.jitter);
  for (std::uint32_t k = 0; k <= n.nz_; ++k)
    for (std::uint32_t j = 0; j <= n.ny_; ++j)
      for (std::uint32_t i = 0; i <= n.nx_; ++i) {
        Vec3 p = o.origin + Vec3(i, j, k).cwiseProduct(o.spacing);
        const bool interior = i > 0 && i < n.nx_ && j > 0 && j < n.ny_ && k > 0 && k < n.nz_;
        if (interior && o.jitter > 0.0)
          for (int a = 0; a < 3; ++a) p[a] += offset(random) * o.spacing[a];
        mesh.add_vertex(p);
      }
}

void add_edges(HexMesh& mesh, const GridNumbering& n) {
  for (std::uint32_t k = 0; k <= n.nz_; ++k)
    for (std::uint32_t j = 0; j <= n.ny_; ++j)
      for (std::uint32_t i = 0; i < n.nx_; ++i)
        expect_handle(mesh.add_edge(n.vertex(i, j, k), n.vertex(i + 1, j, k)), n.x_edge(i, j, k));
  for (std::uint32_t k = 0; k <= n.nz_; ++k)
    for (std::uint32_t j = 0; j < n.ny_; ++j)
      for (std::uint32_t i = 0; i <= n.nx_; ++i)
        expect_handle(mesh.add_edge(n.vertex(i, j, k), n.vertex(i, j + 1, k)), n.y_edge(i, j, k));
  for (std::uint32_t k = 0; k < n.nz_; ++k)
    for (std::uint32_t j = 0; j <= n.ny_; ++j)
      for (std::uint32_t i = 0; i <= n.nx_; ++i)
        expect_handle(mesh.add_edge(n.vertex(i, j, k), n.vertex(i, j, k + 1)), n.z_edge(i, j, k));
}

// Each quad's cycle starts at its smallest vertex; side s joins cycle vertices s and s + 1.
void add_quads(HexMesh& mesh, const GridNumbering& n) {
  for (std::uint32_t k = 0; k < n.nz_; ++k)
    for (std::uint32_t j = 0; j < n.ny_; ++j)
      for (std::uint32_t i = 0; i <= n.nx_; ++i)
        expect_handle(mesh.add_quad({n.vertex(i, j, k), n.vertex(i, j + 1, k), n.vertex(i, j + 1, k + 1), n.vertex(i, j, k + 1)},
                                    {n.y_edge(i, j, k), n.z_edge(i, j + 1, k), n.y_edge(i, j, k + 1), n.z_edge(i, j, k)}),
                      n.x_quad(i, j, k));
  for (std::uint32_t k = 0; k < n.nz_; ++k)
    for (std::uint32_t j = 0; j <= n.ny_; ++j)
      for (std::uint32_t i = 0; i < n.nx_; ++i)
        expect_handle(mesh.add_quad({n.vertex(i, j, k), n.vertex(i + 1, j, k), n.vertex(i + 1, j, k + 1), n.vertex(i, j, k + 1)},
                                    {n.x_edge(i, j, k), n.z_edge(i + 1, j, k), n.x_edge(i, j, k + 1), n.z_edge(i, j, k)}),
                      n.y_quad(i, j, k));
  for (std::uint32_t k = 0; k <= n.nz_; ++k)
    for (std::uint32_t j = 0; j < n.ny_; ++j)
      for (std::uint32_t i = 0; i < n.nx_; ++i)
        expect_handle(mesh.add_quad({n.vertex(i, j, k), n.vertex(i + 1, j, k), n.vertex(i + 1, j + 1, k), n.vertex(i, j + 1, k)},
                                    {n.x_edge(i, j, k), n.y_edge(i + 1, j, k), n.x_edge(i, j + 1, k), n.y_edge(i, j, k)}),
                      n.z_quad(i, j, k));
}

// Local faces as in reference_hex: x-, x+, y-, y+, z-, z+.
void add_hexes(HexMesh& mesh, const GridNumbering& n) {
  for (std::uint32_t k = 0; k < n.nz_; ++k)
    for (std::uint32_t j = 0; j < n.ny_; ++j)
      for (std::uint32_t i = 0; i < n.nx_; ++i)
        mesh.add_hex({n.vertex(i, j, k), n.vertex(i + 1, j, k), n.vertex(i + 1, j + 1, k), n.vertex(i, j + 1, k),
                      n.vertex(i, j, k + 1), n.vertex(i + 1, j, k + 1), n.vertex(i + 1, j + 1, k + 1), n.vertex(i, j + 1, k + 1)},
                     {n.x_quad(i, j, k), n.x_quad(i + 1, j, k), n.y_quad(i, j, k), n.y_quad(i, j + 1, k), n.z_quad(i, j, k),
                      n.z_quad(i, j, k + 1)});
}

// Labels each boundary quad by its side: the quads of the planes i = 0 and i = nx get 1 and 2, and so on.
void label_sides(HexMesh& mesh, const GridNumbering& n, const GridOptions& o) {
  const auto nx = static_cast<std::uint32_t>(o.nx), ny = static_cast<std::uint32_t>(o.ny),
             nz = static_cast<std::uint32_t>(o.nz);
  for (std::uint32_t k = 0; k < nz; ++k)
    for (std::uint32_t j = 0; j < ny; ++j) {
      mesh.set_quad_label(n.x_quad(0, j, k), 1);
      mesh.set_quad_label(n.x_quad(nx, j, k), 2);
    }
  for (std::uint32_t k = 0; k < nz; ++k)
    for (std::uint32_t i = 0; i < nx; ++i) {
      mesh.set_quad_label(n.y_quad(i, 0, k), 3);
      mesh.set_quad_label(n.y_quad(i, ny, k), 4);
    }
  for (std::uint32_t j = 0; j < ny; ++j)
    for (std::uint32_t i = 0; i < nx; ++i) {
      mesh.set_quad_label(n.z_quad(i, j, 0), 5);
      mesh.set_quad_label(n.z_quad(i, j, nz), 6);
    }
}

}  // namespace

HexMesh make_grid(const GridOptions& options) {
  check_options(options);
  const GridNumbering numbering(options);
  HexMesh mesh;
  mesh.reserve(numbering.num_vertices(), numbering.num_edges(), numbering.num_quads(), numbering.num_hexes());
  add_vertices(mesh, options, numbering);
  add_edges(mesh, numbering);
  add_quads(mesh, numbering);
  add_hexes(mesh, numbering);
  if (options.label_sides) label_sides(mesh, numbering, options);
  return mesh;
}

}  // namespace hexdual
