// Wall shear stress on the lumen wall (formulation.md 7.2) and its cycle
// statistics, for the rigid-wall fluid scene (and the FSI scene later, on
// the current geometry).
//
// Per wall triangle f with its fluid tetrahedron T and the unit normal n
// out of the fluid (the face orientation of PartitionedMesh):
//   tau_f = -mu [D n - (n . D n) n],   D = grad v + grad v^T  (2 eps(v)),
// grad v the constant P1 velocity gradient of T. The sign makes tau the
// traction the fluid exerts on the wall, along the near-wall flow
// (PERIGEE's vis_fsi_wss_tet4 keeps the opposite sign, the traction on the
// fluid; magnitudes, TAWSS and OSI do not depend on it). Nodal values are
// area-weighted averages over the wall triangles around the node.
//
// Cycle statistics over samples tau(t_k) in a window [t_0, t_K], trapezoidal
// rule in time (exact for a periodic signal sampled over a whole period):
//   TAWSS = (1/(t_K - t_0)) int |tau| dt,
//   OSI   = (1/2) (1 - |int tau dt| / int |tau| dt)   (0 where TAWSS <= 1e-12).
// A single sample (a steady solve) gives TAWSS = |tau|, OSI = 0.
// Tested: tests/solver/test_wall_shear.cpp (Poiseuille 4 mu Q/(pi r^3), an
// oscillating field with OSI known in closed form).
#pragma once
#include <petscvec.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "fem/partitioned_mesh.hpp"
#include "io/xdmf.hpp"

namespace tunica::solver {

/// TAWSS and OSI of n vectors sampled over time (see above).
class WssCycleStatistics {
 public:
  explicit WssCycleStatistics(std::size_t n = 0) : n_(n) { clear(); }
  /// Adds the sample wss (3 n values) at time t (after the previous one).
  void add(double t, const std::vector<double>& wss);
  std::size_t n_samples() const { return samples_; }
  double first_time() const { return t_first_; }
  double last_time() const { return t_last_; }
  /// Per vector: TAWSS and OSI over the samples so far.
  std::vector<double> tawss() const;
  std::vector<double> osi() const;
  /// Everything that add() depends on, for a checkpoint, and its inverse.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);

 private:
  void clear();
  std::size_t n_;
  std::size_t samples_ = 0;
  double t_first_ = 0, t_last_ = 0;
  std::vector<double> integral_, integral_magnitude_, last_;  // int tau dt, int |tau| dt, tau(t_last)
};

/// The wall triangles of a set of faces as one surface, and tau on it.
class WallShearStress {
 public:
  /// `mesh` is lent. Every rank holds the whole surface.
  WallShearStress(const fem::PartitionedMesh& mesh, const std::vector<std::string>& wall_faces, double viscosity);
  /// tau per wall triangle and per surface node at the state y (ghosted,
  /// (v, p) per node, ghosts up to date). With `u` (the unified state's
  /// displacement, same layout: the mesh displacement in the fluid, the
  /// FSI scene), on the moved wall: x = X + u for the velocity gradient,
  /// the normal and the areas. Collective; every rank gets all values.
  void compute(Vec y, Vec u = nullptr);
  const std::vector<double>& face_wss() const { return face_wss_; }  ///< 3 per triangle
  const std::vector<double>& node_wss() const { return node_wss_; }  ///< 3 per surface node
  /// u at the surface nodes (3 each) of the last compute() with `u`; zeros otherwise.
  const std::vector<double>& node_displacement() const { return node_u_; }

  std::size_t n_faces() const { return faces_.size(); }
  std::size_t n_nodes() const { return nodes_.size(); }
  /// Surface node k is mesh node nodes()[k] (ascending); triangle f has
  /// surface nodes triangles()[f], oriented out of the fluid.
  const std::vector<int>& nodes() const { return nodes_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  const fem::PartitionedMesh& mesh() const { return mesh_; }

 private:
  const fem::PartitionedMesh& mesh_;
  double mu_;
  std::vector<fem::BoundaryFace> faces_;     // every wall triangle, in face order
  std::vector<std::size_t> local_;           // those this rank computes
  std::vector<int> nodes_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<double> face_wss_, node_wss_, node_u_;
};

/// The WSS outputs of a run: <stem>.xdmf/.h5, a surface series (fields
/// `wss` per node, `wss_face` per triangle, at every output step), and at the
/// end <vtp> with TAWSS and OSI per node and per triangle over the cycle
/// window (the samples at times >= window_start: every accepted step).
class WallShearOutput {
 public:
  WallShearOutput(const fem::PartitionedMesh& mesh, const std::vector<std::string>& wall_faces, double viscosity,
                  double window_start);
  /// Creates the series (or continues it after a restart). Collective.
  void open(const std::string& stem, io::XdmfResume resume = {});
  /// tau at the state y (t_n, ghosted; on the moved wall with `u`, as
  /// WallShearStress::compute) and, inside the window, into the statistics.
  /// With `u` the series also carries the wall's `displacement` (ParaView's
  /// Warp By Vector shows the moved wall); TAWSS and OSI stay on the
  /// reference surface.
  void sample(double t, Vec y, Vec u = nullptr);
  /// Writes the last sample as a step of the series. Collective.
  void write(double t);
  /// TAWSS, OSI into `vtp_file` (rank 0, atomically). Collective.
  void finish(const std::string& vtp_file) const;
  /// The start of the statistics' window (the last cycle).
  double window_start() const { return window_start_; }
  /// The statistics' state, for the checkpoint.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);
  const WssCycleStatistics& node_statistics() const { return nodes_; }
  const WallShearStress& wss() const { return wss_; }
  std::string xdmf_file() const { return writer_ ? writer_->xdmf_file() : ""; }

 private:
  WallShearStress wss_;
  double window_start_;
  WssCycleStatistics faces_, nodes_;
  std::unique_ptr<io::XdmfWriter> writer_;
  bool moving_ = false;  // sampled with a displacement: the series carries it
};

/// The start of the averaging window of a run ending at t_end: the last
/// period if period > 0 (from 0 if the run is shorter), else the whole run
/// (0); a quasi-static run only has its last state (t_end).
double wss_window_start(double t_end, double period, bool quasi_static);

}  // namespace tunica::solver
