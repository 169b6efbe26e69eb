# Doxygen manual of the package (CGAL layout: doc/Quad_cover/PackageDescription.txt, the user
# manual Quad_cover.txt, Concepts/ as fake classes). Enabled by -DQUAD_COVER_BUILD_DOC=ON, built by
#   cmake --build <build> --target doc
# into <build>/doc/html. Warnings are errors: doxygen reports all of them, then fails
# (WARN_AS_ERROR = FAIL_ON_WARNINGS; tested with doxygen 1.9.4).
find_package(Doxygen 1.9.4 REQUIRED)

set(QUAD_COVER_DOC_OUTPUT_DIR ${CMAKE_BINARY_DIR}/doc)
set(QUAD_COVER_DOC_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/Quad_cover)
set(QUAD_COVER_INCLUDE_DIR ${PROJECT_SOURCE_DIR}/include)
# doxygen creates OUTPUT_DIRECTORY only if its parent exists; make sure it does.
file(MAKE_DIRECTORY ${QUAD_COVER_DOC_OUTPUT_DIR})

configure_file(${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

add_custom_target(doc
  COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  COMMAND ${CMAKE_COMMAND} -DHTML_DIR=${QUAD_COVER_DOC_OUTPUT_DIR}/html
          -DCONCEPT_DIR=${QUAD_COVER_DOC_SOURCE_DIR}/Concepts
          -P ${CMAKE_CURRENT_SOURCE_DIR}/strip_concept_includes.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Doxygen manual -> ${QUAD_COVER_DOC_OUTPUT_DIR}/html/index.html (warnings are errors)"
  VERBATIM)
