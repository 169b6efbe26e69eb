// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_IO_WRITE_OBJ_H
#define CGAL_QUAD_COVER_IO_WRITE_OBJ_H

/// \file IO/write_obj.h
/// Wavefront OBJ output of a mesh with per-corner texture coordinates.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/output_file.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <fstream>
#include <functional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverIO
/// Writes `v` lines (the points), one `vt` line per distinct corner value and `f v/vt ...` lines
/// (any polygon size) to `out`: a file MeshLab and Blender open with its texture.
///
/// \tparam PolygonMesh a model of `FaceListGraph` and `VertexListGraph`
/// \tparam UVMap a `ReadablePropertyMap` from halfedges to a 2D point (value of the corner of
///         `face(h)` at `target(h)`), as written by `Seamless_parameterizer::solve()`
/// \param out the stream written to
/// \param pm the mesh
/// \param uv the texture coordinates of the corners of every face
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `pm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `Kernel::Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `pm` a unique index
///                           between `0` and `num_vertices(pm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{the `v` lines are written in the order of this index}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class UVMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
void write_obj(std::ostream& out, const PolygonMesh& pm, const UVMap& uv,
               const NamedParameters& np = CGAL::parameters::default_values())
{
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, pm));
  const auto vim = CGAL::get_initialized_vertex_index_map(pm, np);
  out.precision(17);
  out << "# texture coordinates: QuadCover parameterization\n";
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> order(num_vertices(pm));
  for(auto v : vertices(pm)) order[get(vim, v)] = v;
  for(auto v : order)
  {
    const auto p = get(vpm, v);
    out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  // one vt per distinct value, numbered by first appearance (hashed: constant expected time per
  // corner)
  struct Hash
  {
    std::size_t operator()(const std::pair<double, double>& k) const
    { return std::hash<double>()(k.first) * 1000003u ^ std::hash<double>()(k.second); } // 0 and -0 alike
  };
  std::unordered_map<std::pair<double, double>, std::size_t, Hash> index;
  index.reserve(num_halfedges(pm) / 2);
  std::vector<std::size_t> corner_vt;
  for(auto f : faces(pm))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
    {
      const auto t = get(uv, h);
      const std::pair<double, double> key(CGAL::to_double(t.x()), CGAL::to_double(t.y()));
      auto it = index.find(key);
      if(it == index.end())
      {
        it = index.emplace(key, index.size() + 1).first;
        out << "vt " << key.first << ' ' << key.second << '\n';
      }
      corner_vt.push_back(it->second);
    }
  std::size_t k = 0;
  for(auto f : faces(pm))
  {
    out << 'f';
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
      out << ' ' << get(vim, target(h, pm)) + 1 << '/' << corner_vt[k++];
    out << '\n';
  }
}

/// \ingroup PkgQuadCoverIO
/// Writes the same into the file `path`, completely or not at all.
///
/// \tparam PolygonMesh a model of `FaceListGraph` and `VertexListGraph`
/// \tparam UVMap as for the overload that writes to a stream
/// \param path the OBJ file
/// \param pm the mesh
/// \param uv the texture coordinates of the corners of every face
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `pm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `Kernel::Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `pm` a unique index
///                           between `0` and `num_vertices(pm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{the `v` lines are written in the order of this index}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input if the file cannot be written
template <class PolygonMesh, class UVMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
void write_obj(const std::string& path, const PolygonMesh& pm, const UVMap& uv,
               const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::Output_file file(path, "write_obj()");
  write_obj(file.stream(), pm, uv, np);
  file.commit();
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_IO_WRITE_OBJ_H
