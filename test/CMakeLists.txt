# Boost.Test suites, grouped into few executables (template-heavy code compiles slowly).
set(QUAD_COVER_TESTS test_analysis test_input_and_genericity)
foreach(t ${QUAD_COVER_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE CGAL::Quad_cover Boost::unit_test_framework)
  target_compile_definitions(${t} PRIVATE QUAD_COVER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_test(NAME ${t} COMMAND ${t} --log_level=warning)
endforeach()
