# Examples of the manual and the quad_cover command-line tool (built into <build>/bin).
set(QUAD_COVER_EXAMPLES analyze_frame_field parameterize_mesh quad_stars frame_fields)
foreach(e ${QUAD_COVER_EXAMPLES})
  add_executable(${e} Quad_cover/${e}.cpp)
  target_link_libraries(${e} PRIVATE CGAL::Quad_cover)
endforeach()
add_executable(quad_cover Quad_cover/quad_cover.cpp)
target_link_libraries(quad_cover PRIVATE CGAL::Quad_cover)
