/*!
\ingroup PkgQuadCoverConcepts
\cgalConcept

A property map that holds one period jump per halfedge of a triangle mesh, an `int` in quarter
turns: on the halfedge `h` it is the jump `p_ij` from `face(h)` = `i` to `face(opposite(h))` =
`j`, and the value on `opposite(h)` is its negation exactly (`p_ji = −p_ij`). Border halfedges
and their opposites hold 0. The matching of `h` is `CGAL::Quad_cover::matching()` of its
period jump. See the \ref QuadCoverGlossaryPeriodJump "glossary" and the
\ref QuadCoverConventions "conventions" of the user manual.

`CGAL::Quad_cover::compute_period_jumps()` writes such a map (it needs only `put()`),
`CGAL::Quad_cover::compute_singularities()` reads it (it needs only `get()`), and
`CGAL::Quad_cover::compute_cut_graph()` reads it and rewrites it in place with the combed
period jumps.

\cgalRefines{\boostPropertyMapConcept{ReadWritePropertyMap}}

\cgalHasModels{
- `CGAL::Surface_mesh<P>::Property_map<Halfedge_index, int>`, as returned by
  `add_property_map()`;
- `boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<int>>::%type`, for any
  mesh type;
- `boost::associative_property_map<std::map<halfedge_descriptor, int>>`.
}
*/
class PeriodJumpMap
{
public:
  /// \name Types
  /// @{

  /// `boost::graph_traits<TriangleMesh>::%halfedge_descriptor`.
  typedef unspecified_type key_type;

  /// `int`.
  typedef unspecified_type value_type;

  /// a type convertible to `value_type`.
  typedef unspecified_type reference;

  /// `boost::read_write_property_map_tag`, or a tag derived from it.
  typedef unspecified_type category;

  /// @}

  /// \name Operations
  /// @{

  /// returns the period jump across the edge of `h`, from `face(h)` to `face(opposite(h))`.
  friend reference get(const PeriodJumpMap& map, key_type h);

  /// sets the period jump of `h` to `p`.
  friend void put(PeriodJumpMap& map, key_type h, value_type p);

  /// @}
};
