// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_QUAD_COVER_SMOOTH_FRAME_FIELD_H
#define CGAL_QUAD_COVER_SMOOTH_FRAME_FIELD_H

/// \file smooth_frame_field.h
/// The smoothest frame field of symmetry order 1, 2 or 4 (Knöppel, Crane, Pinkall, Schröder
/// 2013, "Globally optimal direction fields"), optionally aligned with the principal
/// curvature directions, the boundary, or directions given on chosen faces; and the
/// smoothness energy of any frame field.

#include <CGAL/Quad_cover/curvature_frame_field.h>
#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/gradient_frame_field.h>
#include <CGAL/Quad_cover/internal/face_connection.h>
#include <CGAL/Quad_cover/internal/sparse_solver.h>
#include <CGAL/Quad_cover/internal/vertex_connection.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

inline std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i)
{
  while(parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

} // namespace internal

/// \ingroup PkgQuadCoverRef
/// The smoothest frame field (`--field smooth[:ALIGN_WEIGHT]` of the command-line tool), after
/// Knöppel et al. 2013. Each face carries `z_f = e^{iNθ_f}`, `θ_f` the angle of `K0` in the face
/// basis, and the field minimizes the discrete Dirichlet energy
/// `E_smooth(z) = Σ_e w_e |z_j − e^{iNκ_ij} z_i|²` (see `smoothness_energy()`):
/// - per connected component without constraints, the globally smoothest field (paper §4) in its
///   vertex-based form (Knöppel et al. §6): one complex unknown `u_v` per vertex in the vertex's
///   tangent space, `u` the eigenvector of the smallest eigenvalue of the connection Laplacian
///   `Σ_ij w_ij |u_j − r_ij u_i|²` (cotangent weights, at least 1e-4) relative to the vertex
///   areas, by shift-invert subspace iteration on 2 vectors with Rayleigh-Ritz (until the
///   smallest Ritz value changes by less than 1e-8 relative, at most 50 steps) on one complex
///   sparse Cholesky factorization; `z_f` is the mean of its corners' `u_v` transported to the
///   face, and 3 Gauss-Seidel sweeps of `E_smooth` over the unit field follow (each sets one face
///   to its best unit value, so `E_smooth` never increases);
/// - with `parameters::alignment_weight()` `w > 0`, `u` solves the linear system of the same
///   energy plus `(w / A) Σ_f c_f A_f |z_f − q_f|²`, `q_f` the unit `N`-th power principal
///   curvature direction and `c_f` its confidence (paper §5, soft alignment; `N` = 2 or 4), each
///   face's term shared by its corners;
/// - with `parameters::boundary_alignment()`, the border vertices are fixed along the border
///   and the faces with a border edge keep the direction of that edge exactly; the others solve
///   the same linear system around them;
/// - on a component with a face of `parameters::face_constraint_map()`, those faces (and the
///   border ones) keep their direction exactly and the other faces solve the face-based system of
///   `E_smooth` (plus the alignment) around them;
/// - `parameters::curvature_coupling()` `s` adds Knöppel et al.'s curvature term: `s = 1` (the
///   holomorphic energy) gives fields with singularities of positive index only where the
///   topology allows, none on a torus, where the smoothest field (`s = 0`) of a fat enough
///   torus pairs +1/4 and −1/4 cones; by default `s = 1` on closed components of genus 1 and
///   `s = 0` elsewhere. The curvature term is the angle defect of each vertex (of each face's
///   share of its corners' defects in the face form), times `N`; where it makes the system
///   indefinite, the system is shifted by `c M` with `c` the smallest of 0, `c_max / 100` and
///   `c_max` that factorizes (`c_max` the largest `s D / A`), at the price of a slower iteration.
///
/// `K0 = (cos θ_f, sin θ_f)` with `θ_f = arg(z_f) / N`, unit length, `K1 = n × K0`. Its
/// singularities come out of `compute_singularities()` like those of any field; on a round
/// sphere the smoothest cross field has eight cones of index +1/4.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param frames receives the frame of each face
/// \param np `vertex_point_map`, `geom_traits`, `vertex_index_map`, `face_index_map`,
///        `halfedge_index_map`, `parameters::symmetry_order()` (default 4),
///        `parameters::linear_solver()`, `parameters::alignment_weight()` (default 0), `parameters::boundary_alignment()`
///        (default `false`), `parameters::face_constraint_map()`, `parameters::curvature_coupling()`
///        (default: 1 on closed components of genus 1, else 0)
/// \returns the symmetry order (no face is filled)
/// \throws Invalid_input if the mesh is invalid, the weight is negative or not finite, `s` is not
///         in [−1, 1], alignment
///         is asked with symmetry order 1, or a constraint vector is not finite or normal to its face
/// \throws Numerical_failure if the sparse factorization fails
template <class TriangleMesh, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Frame_field_report smoothest_frame_field(const TriangleMesh& tm, FaceFrameMap frames,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using internal::Complex;
  using internal::Vec3;
  internal::Stage_clock clock;
  Frame_field_report report;
  internal::Builder_setup<TriangleMesh, NamedParameters> S(tm, np);
  using Vector_3 = typename decltype(S)::Vector_3;
  const int N = choose_parameter(get_parameter(np, internal_np::symmetry_order), 4);
  internal::check_symmetry_order(N);
  const double weight = choose_parameter(get_parameter(np, internal_np::alignment_weight), 0.0);
  if(!std::isfinite(weight) || weight < 0)
  {
    std::ostringstream s;
    s << "the alignment weight must be finite and non-negative, not " << weight;
    throw Invalid_input(s.str());
  }
  if(weight > 0 && N == 1)
    throw Invalid_input("alignment to the principal curvature directions needs symmetry order 2 or 4 "
                        "(principal directions have no orientation)");
  constexpr bool automatic_coupling =
    CGAL::parameters::is_default_parameter<NamedParameters, internal_np::curvature_coupling_t>::value;
  const double coupling = choose_parameter(get_parameter(np, internal_np::curvature_coupling), 0.0);
  if(!(coupling >= -1 && coupling <= 1))
  {
    std::ostringstream s;
    s << "the curvature coupling s must lie in [-1, 1], not " << coupling;
    throw Invalid_input(s.str());
  }
  const bool boundary = choose_parameter(get_parameter(np, internal_np::boundary_alignment), false);
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  const std::size_t nf = num_faces(tm);
  const std::vector<internal::Dual_edge> E = internal::dual_edges(tm, S.vpm, S.fim, him, S.basis);

  // Hard constraints: z fixed on boundary faces and on the caller's faces.
  std::vector<Complex> z(nf, 0.0);
  std::vector<char> fixed(nf, 0), constrained(nf, 0);
  if(boundary)
    for(face_descriptor f : faces(tm))
    {
      const std::size_t i = get(S.fim, f);
      double longest = 0;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      {
        if(!is_border(opposite(h, tm), tm)) continue;
        const Vec3 d = internal::to_vec3(get(S.vpm, target(h, tm))) - internal::to_vec3(get(S.vpm, source(h, tm)));
        if(d.norm() <= longest) continue;
        longest = d.norm();
        z[i] = internal::power_of(S.basis[i], d, N);
        fixed[i] = 1;
      }
    }
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::face_constraint_map_t>::value)
  {
    const auto constraint = get_parameter(np, internal_np::face_constraint_map);
    for(face_descriptor f : faces(tm))
    {
      const std::size_t i = get(S.fim, f);
      const Vec3 v = internal::to_vec3(get(constraint, f));
      if(!internal::is_finite(v))
        throw Invalid_input(internal::name("face", f, S.fim) + ": its constraint vector is not finite");
      if(v.norm() == 0) continue;
      const Vec3 p = S.basis[i].project(v);
      if(p.norm() <= 1e-12 * v.norm())
        throw Invalid_input(internal::name("face", f, S.fim) + ": its constraint vector is normal to the face");
      z[i] = internal::power_of(S.basis[i], p, N);
      fixed[i] = 1;
      constrained[i] = 1;
    }
  }

  // Soft alignment: per-face weight α_f = (w / A) c_f A_f towards the unit curvature power u_f.
  std::vector<double> alpha(nf, 0.0);
  std::vector<Complex> aim(nf, 0.0);
  double total_area = 0;
  for(const auto& B : S.basis) total_area += B.area;
  report.timings.emplace_back("setup", clock.lap());
  if(weight > 0)
  {
    const std::vector<Complex> q = internal::curvature_powers(tm, S.vpm, vim, S.fim, S.basis, N);
    report.timings.emplace_back("curvature", clock.lap());
    for(std::size_t i = 0; i < nf; ++i)
      if(std::abs(q[i]) > 1e-9)
      {
        alpha[i] = weight / total_area * std::abs(q[i]) * S.basis[i].area;
        aim[i] = q[i] / std::abs(q[i]);
      }
  }

  // Components of the dual graph. A component with a face of parameters::face_constraint_map()
  // is solved on the faces (one linear solve); the others on the vertices (vertex_connection.h).
  std::vector<std::size_t> parent(nf);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for(const auto& e : E) parent[internal::find_root(parent, e.i)] = internal::find_root(parent, e.j);
  std::vector<std::size_t> comp(nf);
  for(std::size_t i = 0; i < nf; ++i) comp[i] = internal::find_root(parent, i);
  std::vector<char> on_faces(nf, 0);
  for(std::size_t i = 0; i < nf; ++i)
    if(constrained[i]) on_faces[comp[i]] = 1;

  // The curvature term s D_f (see parameters::curvature_coupling()), and the shift c that keeps
  // K = S − s D + c M positive definite (S is positive semi-definite): c A_f > s D_f.
  const double sigma = 1e-6 / total_area; // far below the first non-zero eigenvalue (~ 1/A)
  std::vector<double> curvature(nf, 0.0), component_coupling(nf, coupling);
  if(automatic_coupling) // s = 1 on closed components of genus 1, 0 elsewhere
  {
    std::vector<long> chi(nf, 0);
    std::vector<char> closed(nf, 1);
    for(face_descriptor f : faces(tm)) ++chi[comp[get(S.fim, f)]];
    for(auto e : edges(tm))
    {
      const auto h = halfedge(e, tm);
      const auto f = is_border(h, tm) ? face(opposite(h, tm), tm) : face(h, tm);
      --chi[comp[get(S.fim, f)]];
      if(is_border_edge(h, tm)) closed[comp[get(S.fim, f)]] = 0;
    }
    for(auto v : vertices(tm))
    {
      if(internal::is_isolated(v, tm)) continue;
      auto h = halfedge(v, tm);
      if(is_border(h, tm)) h = opposite(next(h, tm), tm);
      ++chi[comp[get(S.fim, face(h, tm))]];
    }
    for(std::size_t i = 0; i < nf; ++i) component_coupling[i] = (comp[i] == i && closed[i] && chi[i] == 0) ? 1.0 : 0.0;
  }
  double shift = 0;
  const bool any_on_faces = std::any_of(on_faces.begin(), on_faces.end(), [](char c) { return c != 0; });
  if(any_on_faces && (automatic_coupling || coupling != 0)) // the face form's term; the vertices have their own
  {
    std::vector<double> defect(num_vertices(tm), 2 * CGAL_PI), star(num_vertices(tm), 0.0);
    for(face_descriptor f : faces(tm))
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      {
        defect[get(vim, target(h, tm))] -= internal::corner_angle(h, tm, S.vpm);
        star[get(vim, target(h, tm))] += S.basis[get(S.fim, f)].area;
      }
    for(auto h : halfedges(tm))
      if(is_border(h, tm)) defect[get(vim, target(h, tm))] = 0; // boundary vertices carry no Gaussian curvature
    for(face_descriptor f : faces(tm))
    {
      const std::size_t i = get(S.fim, f);
      if(!on_faces[comp[i]]) continue; // the others are solved on the vertices
      for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
        curvature[i] += component_coupling[comp[i]] * N * defect[get(vim, v)] * S.basis[i].area / star[get(vim, v)];
      shift = (std::max)(shift, curvature[i] / S.basis[i].area);
    }
  }

  // On the vertices: the smallest eigenvector, or with alignment or the border fixed a linear
  // solve; the faces along the border keep their exact direction. The eigenvector's faces are
  // then polished.
  internal::Vertex_field_problem P;
  P.selected.resize(nf);
  for(std::size_t i = 0; i < nf; ++i) P.selected[i] = !on_faces[comp[i]];
  P.component = comp;
  P.coupling = component_coupling;
  P.boundary = boundary;
  if(weight > 0) { P.alpha = alpha; P.aim = aim; }
  P.keep = fixed;
  report.timings.emplace_back("components", clock.lap());
  const std::vector<char> eigen_faces =
    internal::smoothest_vertex_field(tm, S.vpm, vim, S.fim, him, S.basis, N, P, internal::use_cholmod(np), z, report.timings);
  clock.lap(); // the vertex stages have their own timings
  internal::polish(E, z, N, eigen_faces, 3);
  report.timings.emplace_back("polish", clock.lap());

  // The components with constraints: one linear solve on the faces. Unknowns: (Re z, Im z) of every free
  // face, interleaved; K = S_ff + diag(α), − s D + (c + σ) M with the curvature term; S is real
  // symmetric in this form (the block of an edge is −w R(Nκ)).
  std::vector<int> unknown(nf, -1);
  int n = 0;
  for(std::size_t i = 0; i < nf; ++i)
    if(!fixed[i] && on_faces[comp[i]]) { unknown[i] = n; n += 2; }
  std::vector<Eigen::Triplet<double>> T;
  T.reserve(8 * E.size() + 2 * nf);
  Eigen::VectorXd drive = Eigen::VectorXd::Zero(n);
  auto diagonal = [&](std::size_t i, double d) {
    T.emplace_back(unknown[i], unknown[i], d);
    T.emplace_back(unknown[i] + 1, unknown[i] + 1, d);
  };
  for(const auto& e : E)
  {
    if(!on_faces[comp[e.i]]) continue;
    const double c = std::cos(N * e.kappa), s = std::sin(N * e.kappa);
    const int a = unknown[e.i], b = unknown[e.j];
    // w |z_j − R z_i|² = w (|z_i|² + |z_j|² − 2 z_jᵀ R z_i), R = [c −s; s c]
    if(a >= 0) diagonal(e.i, e.w);
    if(b >= 0) diagonal(e.j, e.w);
    if(a >= 0 && b >= 0)
    {
      const double R[2][2] = {{c, -s}, {s, c}};
      for(int r = 0; r < 2; ++r)
        for(int q = 0; q < 2; ++q)
        {
          T.emplace_back(b + r, a + q, -e.w * R[r][q]);
          T.emplace_back(a + q, b + r, -e.w * R[r][q]);
        }
    }
    else if(a >= 0) // z_j fixed: −2 w z_jᵀ R z_i moves to the right-hand side as w Rᵀ z_j
    {
      const Complex t = std::conj(std::polar(1.0, N * e.kappa)) * z[e.j];
      drive[a] += e.w * t.real();
      drive[a + 1] += e.w * t.imag();
    }
    else if(b >= 0)
    {
      const Complex t = std::polar(1.0, N * e.kappa) * z[e.i];
      drive[b] += e.w * t.real();
      drive[b + 1] += e.w * t.imag();
    }
  }
  for(std::size_t i = 0; i < nf; ++i)
  {
    if(unknown[i] < 0) continue;
    if(alpha[i] > 0)
    {
      diagonal(i, alpha[i]);
      drive[unknown[i]] += alpha[i] * aim[i].real();
      drive[unknown[i] + 1] += alpha[i] * aim[i].imag();
    }
    if(shift > 0 || curvature[i] != 0) diagonal(i, (shift + sigma) * S.basis[i].area - curvature[i]);
  }

  if(n > 0)
  {
    internal::Sparse_matrix K(n, n);
    K.setFromTriplets(T.begin(), T.end());
    report.timings.emplace_back("face_system", clock.lap());
    internal::Spd_solver solver(internal::use_cholmod(np));
    if(!solver.factorize(K, 0, false, {}, 2)) // (Re z, Im z) pairs
      throw Numerical_failure("the sparse factorization of the smoothest-field system failed");
    report.timings.emplace_back("face_factorization", clock.lap());
    const Eigen::VectorXd x = solver.solve(drive);
    for(std::size_t i = 0; i < nf; ++i)
      if(unknown[i] >= 0)
      {
        z[i] = Complex(x[unknown[i]], x[unknown[i] + 1]);
        if(!std::isfinite(z[i].real()) || !std::isfinite(z[i].imag()))
          throw Numerical_failure("the smoothest-field solve is not finite");
      }
    report.timings.emplace_back("face_solve", clock.lap());
  }

  for(face_descriptor f : faces(tm))
  {
    const std::size_t i = get(S.fim, f);
    const Vec3 d = internal::direction_of(S.basis[i], z[i], N);
    put(frames, f, Frame<Vector_3>{internal::to_vector<Vector_3>(d), internal::to_vector<Vector_3>(S.basis[i].rotate(d))});
  }
  report.symmetry_order = N;
  report.timings.emplace_back("output", clock.lap());
  return report;
}

/// \ingroup PkgQuadCoverRef
/// The smoothness energy `E_smooth = Σ_e w_e |z_j − e^{iNκ_ij} z_i|²` of a frame field, with
/// `z_f = e^{iNθ_f}` the unit `N`-th power of `K0` in the face basis, `κ_ij` the transport
/// angle across the edge (DESIGN §1) and `w_e = ℓ_e / (|c_i − m_e| + |m_e − c_j|)` (`ℓ_e` the
/// edge length, `m_e` its midpoint, `c` the face centroids). It is 0 for a parallel field and
/// does not change with the mesh's scale; fields of the same `N` on one mesh compare by it.
///
/// \param tm the mesh, a triangle mesh
/// \param frames the field (only `K0` is read)
/// \param np `vertex_point_map`, `geom_traits`, `face_index_map`, `halfedge_index_map`,
///        `parameters::symmetry_order()` (default 4)
/// \throws Invalid_input if the mesh is invalid or a vector `K0` is zero, not finite or
///         normal to its face
template <class TriangleMesh, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
double smoothness_energy(const TriangleMesh& tm, const FaceFrameMap& frames,
                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  internal::Builder_setup<TriangleMesh, NamedParameters> S(tm, np);
  const int N = choose_parameter(get_parameter(np, internal_np::symmetry_order), 4);
  internal::check_symmetry_order(N);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  std::vector<internal::Complex> z(num_faces(tm));
  for(auto f : faces(tm))
  {
    const std::size_t i = get(S.fim, f);
    const internal::Vec3 k = S.basis[i].project(internal::to_vec3(get(frames, f).k0));
    if(!internal::is_finite(k) || k.norm() == 0)
      throw Invalid_input(internal::name("face", f, S.fim) + ": its frame vector K0 is zero, not finite or normal to the face");
    z[i] = internal::power_of(S.basis[i], k, N);
  }
  return internal::smoothness(internal::dual_edges(tm, S.vpm, S.fim, him, S.basis), z, N);
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_SMOOTH_FRAME_FIELD_H
