/*!
\ingroup PkgQuadCoverConcepts
\cgalConcept

A property map that receives the cut graph: `true` on the edges of the cut, `false` on the
other edges, border edges included. It is the edge map type that `CGAL::Seam_mesh` takes
(an edge `bool` map), written by `CGAL::Quad_cover::compute_cut_graph()` for every edge of the
mesh.

`CGAL::Seam_mesh` keeps a count of its seams and marks the seam vertices in a vertex map of its
own, so to view the cut mesh as a `Seam_mesh`, give it fresh maps and add the cut edges with
`Seam_mesh::add_seam()`, as in the \ref QuadCoverCutGraph "user manual".

\cgalRefines{\boostPropertyMapConcept{WritablePropertyMap}}

\cgalHasModels{
- `CGAL::Surface_mesh<P>::Property_map<Edge_index, bool>`, as returned by `add_property_map()`;
- `boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<bool>>::%type`, for any mesh
  type;
- `boost::associative_property_map<std::map<edge_descriptor, bool>>`.
}
*/
class SeamMap
{
public:
  /// \name Types
  /// @{

  /// `boost::graph_traits<TriangleMesh>::%edge_descriptor`.
  typedef unspecified_type key_type;

  /// `bool`.
  typedef unspecified_type value_type;

  /// `boost::writable_property_map_tag`, or a tag derived from it.
  typedef unspecified_type category;

  /// @}

  /// \name Operations
  /// @{

  /// marks the edge `e` as a cut edge (`true`) or not (`false`).
  friend void put(SeamMap& map, key_type e, value_type on_cut);

  /// @}
};
