#include "solver/wall_shear.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "core/atomic_output.hpp"
#include "fem/element_kernel.hpp"
#include "fem/petsc.hpp"
#include "fem/tetrahedron.hpp"
#include "io/vtk_io.hpp"

namespace tunica::solver {

using Eigen::Vector3d;

// ---- WssCycleStatistics ------------------------------------------------------

void WssCycleStatistics::clear() {
  samples_ = 0;
  t_first_ = t_last_ = 0;
  integral_.assign(3 * n_, 0.0);
  integral_magnitude_.assign(n_, 0.0);
  last_.assign(3 * n_, 0.0);
}

void WssCycleStatistics::add(double t, const std::vector<double>& wss) {
  if (wss.size() != 3 * n_) throw std::invalid_argument("WssCycleStatistics::add: wrong size");
  if (samples_ > 0) {
    const double h = 0.5 * (t - t_last_);  // trapezoid weight of each end
    for (std::size_t i = 0; i < n_; ++i) {
      const Vector3d a(&last_[3 * i]), b(&wss[3 * i]);
      for (int c = 0; c < 3; ++c) integral_[3 * i + size_t(c)] += h * (a[c] + b[c]);
      integral_magnitude_[i] += h * (a.norm() + b.norm());
    }
  } else {
    t_first_ = t;
  }
  last_ = wss;
  t_last_ = t;
  ++samples_;
}

std::vector<double> WssCycleStatistics::tawss() const {
  std::vector<double> out(n_, 0.0);
  const double T = t_last_ - t_first_;
  for (std::size_t i = 0; i < n_; ++i)
    out[i] = samples_ > 1 && T > 0 ? integral_magnitude_[i] / T : Vector3d(&last_[3 * i]).norm();
  return out;
}

std::vector<double> WssCycleStatistics::osi() const {
  std::vector<double> out(n_, 0.0);
  if (samples_ < 2) return out;  // one instant: |sum tau| = sum |tau|
  const std::vector<double> mean = tawss();
  for (std::size_t i = 0; i < n_; ++i)
    if (mean[i] > 1e-12)
      out[i] = std::max(0.0, 0.5 * (1 - Vector3d(&integral_[3 * i]).norm() / integral_magnitude_[i]));
  return out;
}

std::vector<double> WssCycleStatistics::state() const {
  std::vector<double> s = {double(n_), double(samples_), t_first_, t_last_};
  s.insert(s.end(), integral_.begin(), integral_.end());
  s.insert(s.end(), integral_magnitude_.begin(), integral_magnitude_.end());
  s.insert(s.end(), last_.begin(), last_.end());
  return s;
}

void WssCycleStatistics::restore(const std::vector<double>& s) {
  if (s.size() != 4 + 7 * n_ || std::size_t(s[0]) != n_)
    throw std::invalid_argument("WssCycleStatistics::restore: a state of another surface");
  samples_ = std::size_t(s[1]);
  t_first_ = s[2];
  t_last_ = s[3];
  auto it = s.begin() + 4;
  integral_.assign(it, it + long(3 * n_));
  it += long(3 * n_);
  integral_magnitude_.assign(it, it + long(n_));
  it += long(n_);
  last_.assign(it, it + long(3 * n_));
}

// ---- WallShearStress ---------------------------------------------------------

WallShearStress::WallShearStress(const fem::PartitionedMesh& mesh, const std::vector<std::string>& wall_faces,
                                 double viscosity)
    : mesh_(mesh), mu_(viscosity) {
  for (const auto& name : wall_faces) {
    const auto& f = mesh.faces(name);
    faces_.insert(faces_.end(), f.begin(), f.end());
  }
  std::map<int, int> index;  // mesh node -> surface node
  for (const auto& f : faces_)
    for (int v : f.nodes) index[v] = 0;
  int k = 0;
  for (auto& [node, i] : index) {
    i = k++;
    nodes_.push_back(node);
  }
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    const auto& n = faces_[i].nodes;
    triangles_.push_back({index[n[0]], index[n[1]], index[n[2]]});
    if (mesh.tet_owner(faces_[i].tet) == mesh.rank()) local_.push_back(i);
  }
  face_wss_.assign(3 * faces_.size(), 0.0);
  node_wss_.assign(3 * nodes_.size(), 0.0);
  node_u_.assign(3 * nodes_.size(), 0.0);
}

void WallShearStress::compute(Vec y, Vec u) {
  // Per triangle (computed by one rank): tau, its current area, and (with u)
  // each corner's displacement; a sum over the ranks gathers them.
  std::vector<double> face(7 * faces_.size() + (u ? 9 * faces_.size() : 0), 0.0);
  {
    const fem::GhostedRead Y(y);
    std::optional<fem::GhostedRead> U;
    if (u) U.emplace(u);
    const auto& X = mesh_.mesh().nodes;
    for (std::size_t i : local_) {
      const fem::BoundaryFace& f = faces_[i];
      const auto& tet = mesh_.mesh().tets[size_t(f.tet)];
      auto position = [&](int node) {
        Vector3d x = X[size_t(node)];
        if (U) {
          const int l = fem::kDofsPerNode * mesh_.local_index(node);
          x += Vector3d(U->data()[l], U->data()[l + 1], U->data()[l + 2]);
        }
        return x;
      };
      fem::TetNodes x, v;
      for (int a = 0; a < 4; ++a) {
        const int node = tet[size_t(a)];
        const int l = fem::kDofsPerNode * mesh_.local_index(node);
        x.col(a) = position(node);
        v.col(a) = Vector3d(Y.data()[l], Y.data()[l + 1], Y.data()[l + 2]);
      }
      const fem::Mat3 L = v * fem::tet_gradients(x).transpose();  // L_ij = dv_i/dx_j
      const fem::Mat3 D = L + L.transpose();
      const Vector3d xf[3] = {position(f.nodes[0]), position(f.nodes[1]), position(f.nodes[2])};
      const Vector3d an = (xf[1] - xf[0]).cross(xf[2] - xf[0]);
      const Vector3d n = an.normalized();
      const Vector3d t = mu_ * D * n;
      const Vector3d tau = -(t - n.dot(t) * n);
      for (int c = 0; c < 3; ++c) face[7 * i + size_t(c)] = tau[c];
      face[7 * i + 6] = 0.5 * an.norm();
      if (U)
        for (int a = 0; a < 3; ++a)
          for (int c = 0; c < 3; ++c) face[7 * faces_.size() + 9 * i + 3 * size_t(a) + size_t(c)] = (xf[a] - X[size_t(f.nodes[size_t(a)])])[c];
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, face.data(), int(face.size()), MPI_DOUBLE, MPI_SUM, mesh_.comm());
  for (std::size_t i = 0; i < faces_.size(); ++i)
    for (int c = 0; c < 3; ++c) face_wss_[3 * i + size_t(c)] = face[7 * i + size_t(c)];
  // Nodal values: area-weighted means of the adjacent triangles' (current areas).
  std::fill(node_wss_.begin(), node_wss_.end(), 0.0);
  std::vector<double> area(nodes_.size(), 0.0);
  for (std::size_t i = 0; i < faces_.size(); ++i)
    for (int a : triangles_[i]) {
      area[size_t(a)] += face[7 * i + 6];
      for (int c = 0; c < 3; ++c) node_wss_[3 * size_t(a) + size_t(c)] += face[7 * i + 6] * face_wss_[3 * i + size_t(c)];
    }
  for (std::size_t k = 0; k < nodes_.size(); ++k)
    for (int c = 0; c < 3; ++c) node_wss_[3 * k + size_t(c)] /= area[k];
  if (u)
    for (std::size_t i = 0; i < faces_.size(); ++i)
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c)
          node_u_[3 * size_t(triangles_[i][size_t(a)]) + size_t(c)] = face[7 * faces_.size() + 9 * i + 3 * size_t(a) + size_t(c)];
}

// ---- WallShearOutput ---------------------------------------------------------

WallShearOutput::WallShearOutput(const fem::PartitionedMesh& mesh, const std::vector<std::string>& wall_faces,
                                 double viscosity, double window_start)
    : wss_(mesh, wall_faces, viscosity),
      window_start_(window_start),
      faces_(wss_.n_faces()),
      nodes_(wss_.n_nodes()) {}

void WallShearOutput::open(const std::string& stem, io::XdmfResume resume) {
  const fem::PartitionedMesh& pm = wss_.mesh();
  writer_ = std::make_unique<io::XdmfWriter>(stem, pm.comm(), resume);
  if (resume.enabled) return;
  const auto [n0, n1] = io::row_block(wss_.n_nodes(), pm.rank(), pm.n_ranks());
  const auto [f0, f1] = io::row_block(wss_.n_faces(), pm.rank(), pm.n_ranks());
  std::vector<double> xyz;
  for (std::size_t k = n0; k < n1; ++k) {
    const Vector3d& x = pm.mesh().nodes[size_t(wss_.nodes()[k])];
    xyz.insert(xyz.end(), {x.x(), x.y(), x.z()});
  }
  std::vector<std::int64_t> tri;
  for (std::size_t f = f0; f < f1; ++f)
    for (int a : wss_.triangles()[f]) tri.push_back(a);
  writer_->write_mesh({xyz.data(), n1 - n0, n0}, {tri.data(), f1 - f0, f0}, io::CellShape::kTriangle);
  std::vector<double> ids;  // the mesh node of each surface node, to map back to results.xdmf
  for (std::size_t k = n0; k < n1; ++k) ids.push_back(wss_.nodes()[k]);
  writer_->write_static("mesh_node", io::Center::kNode, 1, {ids.data(), n1 - n0, n0});
}

void WallShearOutput::sample(double t, Vec y, Vec u) {
  wss_.compute(y, u);
  moving_ = moving_ || u != nullptr;
  if (t < window_start_ - 1e-9 * std::max(1.0, std::abs(window_start_))) return;  // round-off of t += dt
  faces_.add(t, wss_.face_wss());
  nodes_.add(t, wss_.node_wss());
}

void WallShearOutput::write(double t) {
  const fem::PartitionedMesh& pm = wss_.mesh();
  const auto [n0, n1] = io::row_block(wss_.n_nodes(), pm.rank(), pm.n_ranks());
  const auto [f0, f1] = io::row_block(wss_.n_faces(), pm.rank(), pm.n_ranks());
  writer_->begin_step(t);
  writer_->write_field("wss", io::Center::kNode, 3, {wss_.node_wss().data() + 3 * n0, n1 - n0, n0});
  writer_->write_field("wss_face", io::Center::kCell, 3, {wss_.face_wss().data() + 3 * f0, f1 - f0, f0});
  if (moving_)
    writer_->write_field("displacement", io::Center::kNode, 3, {wss_.node_displacement().data() + 3 * n0, n1 - n0, n0});
  writer_->end_step();
}

void WallShearOutput::finish(const std::string& vtp_file) const {
  const fem::PartitionedMesh& pm = wss_.mesh();
  if (pm.rank() == 0) {
    data::PolyData poly;
    for (int node : wss_.nodes()) poly.points.push_back(pm.mesh().nodes[size_t(node)]);
    poly.triangles = wss_.triangles();
    poly.point_data["TAWSS"] = {1, nodes_.tawss(), false};
    poly.point_data["OSI"] = {1, nodes_.osi(), false};
    poly.cell_data["TAWSS"] = {1, faces_.tawss(), false};
    poly.cell_data["OSI"] = {1, faces_.osi(), false};
    poly.field_data["window"] = {std::to_string(nodes_.first_time()), std::to_string(nodes_.last_time()),
                                 std::to_string(nodes_.n_samples()) + " samples"};
    OutputSet out;
    io::write_vtp(out.add(vtp_file), poly);
    out.commit();
  }
  MPI_Barrier(pm.comm());
}

std::vector<double> WallShearOutput::state() const {
  std::vector<double> s = faces_.state(), n = nodes_.state();
  s.insert(s.end(), n.begin(), n.end());
  return s;
}

void WallShearOutput::restore(const std::vector<double>& s) {
  const std::size_t nf = 4 + 7 * wss_.n_faces();
  if (s.size() != nf + 4 + 7 * wss_.n_nodes()) throw std::invalid_argument("WallShearOutput::restore: wrong size");
  faces_.restore(std::vector<double>(s.begin(), s.begin() + long(nf)));
  nodes_.restore(std::vector<double>(s.begin() + long(nf), s.end()));
}

double wss_window_start(double t_end, double period, bool quasi_static) {
  if (quasi_static) return t_end;
  return period > 0 ? std::max(0.0, t_end - period) : 0.0;
}

}  // namespace tunica::solver
