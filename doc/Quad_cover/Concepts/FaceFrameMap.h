/*!
\ingroup PkgQuadCoverConcepts
\cgalConcept

A property map that gives the frame of every face of a triangle mesh: the two tangent vectors
`K0`, `K1` of the face as a `CGAL::Quad_cover::Frame<Vector_3>`, `Vector_3` being the vector
type of the geometric traits (the kernel of the mesh's points by default). The vectors are in
world coordinates, tangent to the face; their lengths act as sizing. Each frame also carries
its field's symmetry order (`Frame::symmetry_order`: 1, 2 or 4, the same on every face), which
the builders write and `CGAL::Quad_cover::compute_period_jumps()` reads. See the
\ref QuadCoverConventions "conventions" of the user manual.

`CGAL::Quad_cover::compute_period_jumps()` reads such a map. The frame-field builders
(`CGAL::Quad_cover::frames_from_vectors()`, `CGAL::Quad_cover::frames_from_gradient()`,
`CGAL::Quad_cover::height_frame_field()`, `CGAL::Quad_cover::rotation_frame_field()`,
`CGAL::Quad_cover::curvature_frame_field()`, `CGAL::Quad_cover::smoothest_frame_field()`,
`CGAL::Quad_cover::geodesic_polar_frame_field()`) write
one, and need it writable in addition (`put(map, f, frame)`, \boostPropertyMapConcept{WritablePropertyMap}).

\cgalRefines{\boostPropertyMapConcept{ReadablePropertyMap}}

\cgalHasModels{
- `CGAL::Surface_mesh<P>::Property_map<Face_index, CGAL::Quad_cover::Frame<K::Vector_3>>`,
  as returned by `add_property_map()`;
- `boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<CGAL::Quad_cover::Frame<K::Vector_3>>>::%type`,
  for any mesh type;
- `boost::associative_property_map<std::map<face_descriptor, CGAL::Quad_cover::Frame<K::Vector_3>>>`.
}
*/
class FaceFrameMap
{
public:
  /// \name Types
  /// @{

  /// `boost::graph_traits<TriangleMesh>::%face_descriptor`.
  typedef unspecified_type key_type;

  /// `CGAL::Quad_cover::Frame<Vector_3>`.
  typedef unspecified_type value_type;

  /// a type convertible to `value_type`.
  typedef unspecified_type reference;

  /// `boost::readable_property_map_tag`, or a tag derived from it.
  typedef unspecified_type category;

  /// @}

  /// \name Operations
  /// @{

  /// returns the frame of the face `f`.
  friend reference get(const FaceFrameMap& map, key_type f);

  /// @}
};
