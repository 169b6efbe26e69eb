# Run by the `doc` target after doxygen: cmake -DHTML_DIR=... -DCONCEPT_DIR=... -P this file.
# Concepts are documented as fake classes in doc/Quad_cover/Concepts/<Concept>.h (CGAL's layout);
# no such header exists for users, so the "#include <Concept.h>" line is removed from their pages.
file(GLOB concept_headers "${CONCEPT_DIR}/*.h")
foreach(header IN LISTS concept_headers)
  get_filename_component(name "${header}" NAME_WE)
  set(page "${HTML_DIR}/class${name}.html")
  if(NOT EXISTS "${page}")
    message(FATAL_ERROR "concept ${name}: no page ${page} (is it documented with \\ingroup PkgQuadCoverConcepts?)")
  endif()
  file(READ "${page}" html)
  string(REGEX REPLACE "<p><code>#include &lt;<a class=\"el\" href=\"${name}_8h_source.html\">${name}.h</a>&gt;</code></p>\n?"
         "" stripped "${html}")
  if(NOT stripped STREQUAL html)
    file(WRITE "${page}" "${stripped}")
  endif()
endforeach()
