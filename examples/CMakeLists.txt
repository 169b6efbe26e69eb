# Examples of the manual and the quad_cover command-line tool (built into <build>/bin).
set(QUAD_COVER_EXAMPLES analyze_frame_field parameterize_mesh quad_stars frame_fields)
foreach(e ${QUAD_COVER_EXAMPLES})
  add_executable(${e} Quad_cover/${e}.cpp)
  target_link_libraries(${e} PRIVATE CGAL::Quad_cover)
endforeach()
add_executable(repair_mesh Quad_cover/repair_mesh.cpp)
target_link_libraries(repair_mesh PRIVATE CGAL::Quad_cover)
target_compile_definitions(repair_mesh PRIVATE QUAD_COVER_EXAMPLE_DATA="${PROJECT_SOURCE_DIR}/test/data")

# The programs that write PNG files: the tool and the paper's figures.
if(NOT TARGET CGAL::Quad_cover_png)
  message(STATUS "Quad_cover: without libpng, quad_cover and paper_figures are not built")
  return()
endif()
add_executable(quad_cover Quad_cover/quad_cover.cpp)
target_link_libraries(quad_cover PRIVATE CGAL::Quad_cover_png)

# The paper's figures (figs. 1, 7, 9, 10) as PNG and SVG; `figures` regenerates the manual's copies.
add_executable(paper_figures Quad_cover/paper_figures.cpp)
target_link_libraries(paper_figures PRIVATE CGAL::Quad_cover_png)
target_compile_definitions(paper_figures PRIVATE QUAD_COVER_EXAMPLE_DATA="${PROJECT_SOURCE_DIR}/test/data")
add_custom_target(figures
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_SOURCE_DIR}/doc/Quad_cover/fig
  COMMAND paper_figures ${PROJECT_SOURCE_DIR}/doc/Quad_cover/fig
  DEPENDS paper_figures
  COMMENT "Paper figures -> doc/Quad_cover/fig"
  VERBATIM)
