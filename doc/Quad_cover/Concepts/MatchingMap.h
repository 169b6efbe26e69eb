/*!
\ingroup PkgQuadCoverConcepts
\cgalConcept

A property map that gives a matching chosen by the caller for every interior halfedge of a
triangle mesh: an `int` in 0..3 such that the frame vector `K_{i,k}` of `face(h)` = `i`,
transported to `face(opposite(h))` = `j`, corresponds to `K_{j,(k + r) mod 4}`. The matchings of
the two halfedges of an edge must be opposite mod 4 (`r_ji = −r_ij mod 4`). The values on
border halfedges and their opposites are not read. See the
\ref QuadCoverGlossaryMatching "glossary" of the user manual.

It is passed to `CGAL::Quad_cover::compute_period_jumps()` through
`CGAL::Quad_cover::parameters::matching_map()`, in place of the matchings derived from the
field; a value outside 0..3 or a pair that is not opposite makes it throw
`CGAL::Quad_cover::Invalid_input`.

\cgalRefines{\boostPropertyMapConcept{ReadablePropertyMap}}

\cgalHasModels{
- `CGAL::Surface_mesh<P>::Property_map<Halfedge_index, int>`;
- `boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<int>>::%type`;
- `boost::function_property_map<F, halfedge_descriptor, int>`, e.g. `CGAL::Quad_cover::matching()`
  of the values of a `PeriodJumpMap`.
}
*/
class MatchingMap
{
public:
  /// \name Types
  /// @{

  /// `boost::graph_traits<TriangleMesh>::%halfedge_descriptor`.
  typedef unspecified_type key_type;

  /// `int`, in 0..3.
  typedef unspecified_type value_type;

  /// a type convertible to `value_type`.
  typedef unspecified_type reference;

  /// `boost::readable_property_map_tag`, or a tag derived from it.
  typedef unspecified_type category;

  /// @}

  /// \name Operations
  /// @{

  /// returns the matching across the edge of `h`, from `face(h)` to `face(opposite(h))`.
  friend reference get(const MatchingMap& map, key_type h);

  /// @}
};
