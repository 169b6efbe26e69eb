# Boost.Test suites, grouped into few executables (template-heavy code compiles slowly). Each
# test/NAME.cpp is the executable and ctest test quad_cover_NAME (prefixed: the package may be a
# subproject of another).
function(quad_cover_boost_test name package_target)
  add_executable(quad_cover_${name} ${name}.cpp)
  target_link_libraries(quad_cover_${name} PRIVATE ${package_target} Boost::unit_test_framework)
  target_compile_definitions(quad_cover_${name} PRIVATE QUAD_COVER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_test(NAME quad_cover_${name} COMMAND quad_cover_${name} --log_level=warning)
endfunction()
foreach(t test_analysis test_input_and_genericity test_solve test_quad_stars test_fields)
  quad_cover_boost_test(${t} CGAL::Quad_cover)
endforeach()
if(TARGET CGAL::Quad_cover_png)
  quad_cover_boost_test(test_output CGAL::Quad_cover_png) # the PNG render and the tessellated OBJ's texture
else()
  message(STATUS "Quad_cover: without libpng, test_output is not built")
endif()

# The fuzz target: seeded mutations of seed files through the readers and the solve, for a
# fixed number of mutants or QUAD_COVER_FUZZ_SECONDS, whichever ends first (fuzz_readers.cpp).
quad_cover_boost_test(fuzz_readers CGAL::Quad_cover)
set_tests_properties(quad_cover_fuzz_readers PROPERTIES ENVIRONMENT "QUAD_COVER_FUZZ_SECONDS=60" TIMEOUT 600)

# The installed package seen from a consumer project (test/consumer/): installed into a
# temporary prefix, found with find_package(), built and run; it must get the sparse solver of
# this build and must not link libpng.
add_test(NAME quad_cover_consumer COMMAND ${CMAKE_COMMAND}
  -DPACKAGE_BUILD=${PROJECT_BINARY_DIR} -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer -DCXX=${CMAKE_CXX_COMPILER} -DGENERATOR=${CMAKE_GENERATOR}
  -DEXPECT_CHOLMOD=${QUAD_COVER_HAS_CHOLMOD}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_consumer.cmake)
set_tests_properties(quad_cover_consumer PROPERTIES TIMEOUT 900)

# The command-line tool: exit codes, summary and report on built-in inputs and bad input.
if(TARGET quad_cover)
  set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set(rep ${CMAKE_CURRENT_BINARY_DIR})
  function(cli_test name rc regex)
    cmake_parse_arguments(C "" "REPORT;REPORT_REGEX;WORKDIR" "ARGS;FILES;COPIES;UNCHANGED" ${ARGN})
    string(REPLACE ";" "|" args "${C_ARGS}") # add_test would split a ;-list into arguments
    string(REPLACE ";" "|" files "${C_FILES}")
    string(REPLACE ";" "|" copies "${C_COPIES}")
    string(REPLACE ";" "|" unchanged "${C_UNCHANGED}")
    set(defs -DTOOL=$<TARGET_FILE:quad_cover> "-DARGS=${args}" -DEXPECT_RC=${rc} "-DEXPECT_OUT=${regex}" "-DFILES=${files}"
        "-DCOPIES=${copies}" "-DUNCHANGED=${unchanged}")
    if(C_WORKDIR)
      list(APPEND defs -DWORKDIR=${C_WORKDIR})
    endif()
    if(C_REPORT)
      list(APPEND defs -DREPORT=${C_REPORT} "-DEXPECT_REPORT=${C_REPORT_REGEX}")
    endif()
    add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  endfunction()
  cli_test(default_sphere 0 "2 singularities: 0 fractional, 0 negative integer, 2 positive integer; index sum 2"
           ARGS --report ${rep}/sphere.json REPORT ${rep}/sphere.json
           REPORT_REGEX "\"singularities\": \\[\n    {\"vertex\": 0, \"index\": 1},\n    {\"vertex\": 11, \"index\": 1}\n  \\],\n  \"index_sum\": 2,")
  cli_test(sphere_quad_stars 0 "2 quad star\\(s\\), 10 quads \\(0 refined first, 0 vertices added\\), exact checks passed.*0 flipped triangles"
           ARGS --report ${rep}/stars.json REPORT ${rep}/stars.json
           REPORT_REGEX "\"classic\": false,\n  \"quad_stars\": \\[\n    {\"vertex\": 0, \"index\": 1, \"valence\": 5, \"period\": \\[0, -?[1-9][0-9]*\\], \"refined\": false},.*\"failures\": \\[\\].*\"failed_checks\": \\[\\]")
  cli_test(sphere_classic 5 "classic QuadCover: positive-index vertices not resolved.*fold-over removal: not run.*2544 flipped triangles.*check failed: 2544 flipped triangle\\(s\\)" ARGS --classic)
  cli_test(fold_overs_removed 0 "fold-over removal: [1-9][0-9]* -> 0 inverted elements.* 0 flipped triangles"
           ARGS ${data}/skull_lowres.off --field curvature)
  # the curvature field of a scan: its close ±1/4 cone pairs are cancelled (one cell by default)
  cli_test(close_cones_cancelled 0 "; [1-9][0-9]* pair\\(s\\) of cones \\+-1/4 cancelled \\(closer than 1 cell\\(s\\)\\).* 0 flipped triangles"
           ARGS ${data}/demosthenes_lowres.off --field curvature --report ${rep}/cancelled.json REPORT ${rep}/cancelled.json
           REPORT_REGEX "\"cancelled_cone_pairs\": [1-9][0-9]*,")
  cli_test(close_cones_kept 0 "; 0 pair\\(s\\) of cones \\+-1/4 cancelled \\(closer than 0 cell\\(s\\)\\)"
           ARGS ${data}/skull_lowres.off --field curvature --cancel-cones none)
  cli_test(no_untangle 5 "fold-over removal: off.* [1-9][0-9]* flipped triangles.*check failed: [1-9][0-9]* flipped triangle"
           ARGS ${data}/skull_lowres.off --field curvature --no-untangle)
  cli_test(geodesic_field 0 "2 singularities: 0 fractional, 0 negative integer, 2 positive integer.*2 quad star\\(s\\).*exact checks passed"
           ARGS --field geodesic:0)
  cli_test(geodesic_bad_vertex 3 "vertex 99999 does not exist" ARGS --field geodesic:99999)
  cli_test(geodesic_bad_value 2 "--field geodesic: takes a vertex index" ARGS --field geodesic:pole)
  cli_test(smoothed_height 0 "field height:y:10 .*1 singularities: 0 fractional, 0 negative integer, 1 positive integer.* 0 flipped triangles"
           ARGS ${data}/demosthenes_lowres.off --field height:y:10)
  cli_test(bad_smoothing_time 2 "--field height:AXIS:T takes x, y or z and a smoothing time T >= 0" ARGS --field height:z:-1)
  cli_test(smoothed_geodesic 0 "field geodesic:0:10 .*3 singularities: 0 fractional, 1 negative integer, 2 positive integer.* 0 flipped triangles"
           ARGS ${data}/demosthenes_lowres.off --field geodesic:0:10)
  cli_test(bad_geodesic_smoothing 2 "--field geodesic:VERTEX:T takes a smoothing time T >= 0, not 'x'" ARGS --field geodesic:0:x)
  cli_test(smooth_sphere 0 "8 singularities: 8 fractional, 0 negative integer, 0 positive integer; index sum 2" ARGS --field smooth)
  cli_test(smooth_torus 0 "0 singularities.*index sum 0" ARGS ${data}/torus.off --field smooth)
  cli_test(smooth_aligned 0 "field smooth:100 \\(symmetry 4.*index sum 2" ARGS ${data}/fandisk.off --field smooth:100)
  cli_test(smooth_bad_weight 2 "alignment weight must be a number >= 0" ARGS --field smooth:-3)
  cli_test(curvature_field 0 "field curvature \\(symmetry 4.*index sum 2" ARGS ${data}/fandisk.off --field curvature)
  cli_test(curvature_symmetry_one 2 "needs symmetry order 2 or 4" ARGS --field curvature --symmetry 1)
  cli_test(demo_torus 0 "0 singularities.*index sum 0" ARGS --demo torus)
  cli_test(demo_graph 0 "4 singularities: 0 fractional, 2 negative integer, 2 positive integer" ARGS --demo graph)
  cli_test(genus_three 0 "index sum -4" ARGS ${data}/3holes.off --field height:y
           --report ${rep}/3holes.json REPORT ${rep}/3holes.json REPORT_REGEX "\"euler_characteristic\": -4,")
  cli_test(symmetry_four 0 "symmetry 4" ARGS ${data}/torus.off --field around:x --symmetry 4)
  cli_test(quads 3 "face 0 of .* is not a triangle" ARGS ${data}/bamboo_pen_quads.off)
  cli_test(degenerate 3 "face [0-9]+ is degenerate" ARGS ${data}/capsule.off)
  cli_test(missing_file 3 "cannot open the mesh file" ARGS ${data}/no_such_mesh.off)
  cli_test(size_too_large 2 "--size 16384x16384 has 268435456 pixels; at most 2\\^27" ARGS --png ${rep}/never.png --size 16384x16384)
  cli_test(every_vertex_singular 3 "every vertex of the connected component of vertex 1 \\(6 vertices\\) is a singularity of the field"
           ARGS ${data}/unreferenced_vertices.off --field smooth --features none)
  cli_test(degenerate_hint 3 "199 more degenerate faces \\(try --repair\\)" ARGS ${data}/capsule.off)
  cli_test(repair_capsule 0 "repair: 5252 points, 10200 polygons read; 250 duplicate points merged, 200 degenerate polygons removed.*5002 vertices, 10000 faces.*Euler characteristic 2.*0 flipped triangles"
           ARGS ${data}/capsule.off --repair --report ${rep}/capsule.json
           REPORT ${rep}/capsule.json REPORT_REGEX "\"repair\": {\"input_points\": 5252, \"input_polygons\": 10200, \"duplicate_points_merged\": 250,")
  cli_test(repair_quads 0 "1160 polygons triangulated.*Euler characteristic -14.*0 flipped triangles" ARGS ${data}/bamboo_pen_quads.off --repair)
  cli_test(unreferenced_vertices 0 "8 vertices \\(2 isolated, ignored\\).*exact checks passed.*0 flipped triangles"
           ARGS ${data}/unreferenced_vertices.off --field height:z --report ${rep}/unreferenced.json
           REPORT ${rep}/unreferenced.json REPORT_REGEX "\"isolated_vertices\": 2,.*\"euler_characteristic\": 2,")
  # Malformed mesh files (test/data/bad/README.md): one-line errors naming the line, exit code 3.
  cli_test(bad_huge_count 3 "huge_count_1e9f.off, line 2: the header declares 1000000000 faces, but the file \\(122 bytes\\) can hold at most 10"
           ARGS ${data}/bad/huge_count_1e9f.off)
  cli_test(bad_polygon_size 3 "huge_polygon_size.off, line 9: a polygon of 1000000000000 corners" ARGS ${data}/bad/huge_polygon_size.off)
  cli_test(bad_obj_index 3 "obj_index_huge.obj, line 14: vertex index 99999999999999999999999 out of range"
           ARGS ${data}/bad/obj_index_huge.obj)
  cli_test(bad_ply_header 3 "ply_property_before_element.ply, line 3: property before any element"
           ARGS ${data}/bad/ply_property_before_element.ply)
  set(bad ${data}/bad)
  cli_test(bad_flat_apex 0 "2 quad star\\(s\\).*exact checks passed.* 0 flipped triangles" ARGS ${bad}/apex_0.off)
  cli_test(bad_density 3 "grid cells across the mesh; at most 1e12" ARGS ${bad}/octa.off --density 1e300)
  cli_test(bad_field_long_vectors 0 "field file:.*wrote .*long.svg" ARGS ${bad}/octa.off --field file:${bad}/big1e150.txt --svg ${rep}/long.svg
           --report ${rep}/long.json REPORT ${rep}/long.json REPORT_REGEX "\"flipped_faces\": 0,")
  cli_test(bad_field_huge_vectors 0 "field file:.* 0 flipped triangles" ARGS ${bad}/octa.off --field file:${bad}/huge1e308.txt)
  cli_test(bad_field_tiny_vectors 0 "field file:.* 0 flipped triangles" ARGS ${bad}/octa.off --field file:${bad}/tiny1e-150.txt)
  cli_test(bad_field_subnormal 0 "field file:.* 0 flipped triangles" ARGS ${bad}/octa.off --field file:${bad}/denormal.txt)
  # a file field is built with the order --symmetry gives (the frames carry it to the solve)
  cli_test(file_field_symmetry_one 0 "field file:.*symmetry 1.* 0 flipped triangles"
           ARGS ${bad}/octa.off --field file:${bad}/big1e150.txt --symmetry 1)
  cli_test(bad_field_count 3 "the field file has 7 lines of K0 K1 for a mesh of 8 faces" ARGS ${bad}/octa.off --field file:${bad}/fewer6.txt)
  cli_test(bad_field_endless_line 3 "/dev/zero, line 1: the line is longer than 16 MiB" ARGS ${bad}/octa.off --field file:/dev/zero)
  cli_test(same_output 2 "--out and --tessellated name the same file" ARGS --out ${rep}/same.obj --tessellated ${rep}/same.obj)
  cli_test(output_is_directory 3 "cannot write '.*': it is a directory" ARGS --out ${rep})
  cli_test(density_beyond_double 3 "grid cells across the mesh; at most 1e12" ARGS --density 1e19 --svg ${rep}/never.svg)
  cli_test(tessellation_too_large 3 "tessellation level 1024 would write about [0-9]+ MiB" ARGS --tessellated ${rep}/never.obj --tessellation 1024)
  cli_test(bad_field_file 3 "bad_field.txt, line 3: expected 3 or 6 numbers, found 4" ARGS ${data}/torus.off --field file:${data}/bad_field.txt)
  cli_test(short_field_file 3 "the field has 1 vectors for a mesh of 4608 faces" ARGS ${data}/torus.off --field file:${data}/one_vector.txt)
  cli_test(bad_symmetry 2 "--symmetry takes 1, 2 or 4" ARGS --symmetry 3)
  cli_test(bad_cancel_cones 2 "--cancel-cones takes a number of grid cells in \\[0, 100\\] or none" ARGS --cancel-cones -1)
  cli_test(bad_option 2 "unknown option --frobnicate" ARGS --frobnicate)
  cli_test(bad_field 2 "unknown field" ARGS --field curl:z)
  # The viewer outputs.
  cli_test(no_arguments 0 "output folder: .*quad_cover_output" WORKDIR ${rep}/cli_no_arguments
           FILES quad_cover_output/sphere.obj quad_cover_output/sphere_tessellated.obj
                 quad_cover_output/sphere_tessellated.mtl quad_cover_output/sphere_tessellated_grid.png
                 quad_cover_output/sphere.png quad_cover_output/sphere_texture.svg quad_cover_output/report.json
                 quad_cover_output/sphere_quads.obj)
  # The quad mesh: two pole fans on the sphere, a regular grid on the torus, refusals.
  cli_test(quads_sphere 0 "quad mesh: [0-9]+ vertices, [0-9]+ faces \\([0-9]+ quads, 76 triangles, 76 of them about 2 pole\\(s\\), 0 other polygons\\), interior valences 4:[0-9]+ 38:2, Euler characteristic 2, 0 boundary loop"
           ARGS --quads ${rep}/cli_quads.off --quads-png ${rep}/cli_quads.png --report ${rep}/cli_quads.json
           FILES ${rep}/cli_quads.off ${rep}/cli_quads.png REPORT ${rep}/cli_quads.json
           REPORT_REGEX "\"quad_mesh\": {\"vertices\": [0-9]+.*\"irregular_vertices\": 2,.*\"unextracted_faces\": 0,.*\"complete\": true")
  cli_test(quads_torus 0 "quad mesh: [0-9]+ vertices, [0-9]+ faces \\([0-9]+ quads, 0 triangles.*interior valences 4:[0-9]+, Euler characteristic 0, 0 boundary"
           ARGS --demo torus --quads ${rep}/cli_quads_torus.obj FILES ${rep}/cli_quads_torus.obj)
  cli_test(quads_genus_three 0 "quad mesh: .* 0 other polygons\\).*Euler characteristic -4, 0 boundary loop"
           ARGS ${data}/3holes.off --field smooth --quads ${rep}/cli_quads_3holes.obj)
  # cones closer than a cell: no two rounded onto one point, the quad mesh complete (a check
  # failing would exit 5)
  foreach(d 0.6 0.7 0.9)
    cli_test(quads_coarse_sphere_${d} 0 "quad mesh: .*interior valences 3:8( 4:[0-9]+)?, Euler characteristic 2, 0 boundary loop"
             ARGS --field smooth --density ${d} --quads ${rep}/cli_quads_coarse_${d}.obj)
  endforeach()
  # real meshes whose cones crowd: complete quad meshes with the input's Euler characteristic
  cli_test(quads_spot_complete 0 "quad mesh: .*Euler characteristic 2, 0 boundary loop"
           ARGS ${data}/spot.off --field smooth --quads ${rep}/cli_quads_spot.obj)
  cli_test(quads_skull_complete 0 "quad mesh: .*Euler characteristic -2, 0 boundary loop"
           ARGS ${data}/skull_lowres.off --field smooth --quads ${rep}/cli_quads_skull.obj)
  cli_test(quad_count 0 "parameterization: density [0-9.]+.*quad mesh: [0-9]+ vertices, 1[3-6][0-9][0-9] faces"
           ARGS ${data}/fandisk.off --field smooth --quad-count 1500 --quads ${rep}/cli_quad_count.obj)
  cli_test(quads_too_many 2 "the density gives about [0-9.e+]+ quads; --quads builds at most 5000000"
           ARGS --density 1000 --quads ${rep}/cli_quads_too_many.obj)
  cli_test(quad_count_zero 2 "--quad-count takes a whole number from 1 to 5000000" ARGS --quad-count 0)
  cli_test(quad_count_and_density 2 "give one of --density, --edge-length and --quad-count" ARGS --quad-count 100 --density 2)
  cli_test(quads_bad_extension 2 "--quads writes OBJ or OFF" ARGS --quads ${rep}/cli_quads.ply)
  # sharp features on integer iso-lines (bamboo_pen: a CAD-like part with creases)
  cli_test(features_bamboo_pen 0 "features: [0-9]+ edges .*on iso-lines: [0-9]+ edges, [0-9]+ left off .*alignment error 0"
           ARGS ${data}/bamboo_pen.off --field smooth --features 35 --report ${rep}/cli_features.json
           FILES ${rep}/cli_features.json)
  cli_test(features_bad_angle 2 "--features takes an angle in .0, 180. degrees or none" ARGS --features 200)
  # fandisk's 705 feature edges, all but one on iso-lines
  cli_test(features_fandisk 0 "0 flipped triangles.*features: 705 edges .*on iso-lines: 704 edges, 1 left off .*0 released"
           ARGS ${data}/fandisk.off --field smooth --features 35)
  # --field smooth follows the features without being asked; the other fields do not
  cli_test(features_smooth_default 0 "0 flipped triangles.*features: 705 edges .*on iso-lines: 704 edges"
           ARGS ${data}/fandisk.off --field smooth --report ${rep}/cli_features_default.json REPORT ${rep}/cli_features_default.json
           REPORT_REGEX "\"features\": {\"angle\": 35, .*\"field_follows\": true, \"followed_field\": null}")
  cli_test(features_not_with_height 0 "0 flipped triangles"
           ARGS ${data}/fandisk.off --field height:z --report ${rep}/cli_features_height.json REPORT ${rep}/cli_features_height.json
           REPORT_REGEX "\"features\": null")
  # skull: the map of the field that follows its creases releases curves; the free field's map
  # puts more of them on iso-lines, without folding, and is kept
  cli_test(features_free_field_kept 0 " 0 flipped triangles.*features: the field solved without them kept; the map of the field that follows them had 0 flipped triangles, [0-9]+ edges on iso-lines, [1-9][0-9]* released"
           ARGS ${data}/skull_lowres.off --field smooth --report ${rep}/cli_features_free.json REPORT ${rep}/cli_features_free.json
           REPORT_REGEX "\"field_follows\": false, \"followed_field\": {\"flipped_faces\": 0, ")
  cli_test(quads_without_rounding 2 "--quads and --quads-png need an integer-grid map" ARGS --quads ${rep}/cli_q.obj --rounding none)
  cli_test(png 0 "wrote .*cli_graph.png" ARGS --demo graph --png ${rep}/cli_graph.png --size 320x240 --view 0,-1,1 --marks
           FILES ${rep}/cli_graph.png)
  cli_test(png_axis_view 0 "wrote .*cli_torus.png" ARGS --demo torus --png ${rep}/cli_torus.png --size 200x100 --view -z --texture grid --edges
           FILES ${rep}/cli_torus.png)
  cli_test(svg 0 "wrote .*cli_sphere.svg" ARGS --svg ${rep}/cli_sphere.svg FILES ${rep}/cli_sphere.svg)
  cli_test(tessellated 0 "wrote .*cli_sphere_tess.obj \\(with its .mtl and _grid.png\\)"
           ARGS --tessellated ${rep}/cli_sphere_tess.obj --tessellation 3
           FILES ${rep}/cli_sphere_tess.obj ${rep}/cli_sphere_tess.mtl ${rep}/cli_sphere_tess_grid.png)
  cli_test(bad_size 2 "--size takes WIDTHxHEIGHT" ARGS --png ${rep}/never.png --size 0x600)
  cli_test(nonsense_size 2 "--size takes WIDTHxHEIGHT" ARGS --png ${rep}/never.png --size big)
  cli_test(huge_size 2 "--size takes WIDTHxHEIGHT" ARGS --png ${rep}/never.png --size 100000x10)
  cli_test(unknown_view 2 "--view takes auto, x, -x" ARGS --png ${rep}/never.png --view sideways)
  cli_test(zero_view 2 "--view takes auto" ARGS --png ${rep}/never.png --view 0,0,0)
  cli_test(bad_texture 2 "--texture takes checker-grid, checker or grid" ARGS --texture plaid)
  cli_test(bad_tessellation 2 "--tessellation takes a number of cells from 1 to 1024" ARGS --tessellation 0)
  cli_test(unwritable_png 3 "cannot write '/nonexistent-folder/out.png'" ARGS --png /nonexistent-folder/out.png)
  cli_test(unwritable_svg 3 "cannot write '/nonexistent-folder/out.svg'" ARGS --svg /nonexistent-folder/out.svg)
  cli_test(unwritable_tessellated 3 "cannot write '/nonexistent-folder/out.obj'" ARGS --tessellated /nonexistent-folder/out.obj)
  # Outputs never replace an input or another output (by identity: links, relative and absolute
  # paths), never touch the caller's FILE.part, and are in the format their name says.
  cli_test(output_is_the_mesh 2 "--quads names the mesh '.*cli_io_octa.off': an output never replaces an input"
           ARGS ${rep}/cli_io_octa.off --quads ${rep}/cli_io_octa.off
           COPIES ${bad}/octa.off>${rep}/cli_io_octa.off UNCHANGED ${rep}/cli_io_octa.off)
  cli_test(output_is_the_field_file 2 "--report names the field file '.*cli_io_field.json'"
           ARGS ${bad}/octa.off --field file:${rep}/cli_io_field.json --report ${rep}/cli_io_field.json
           COPIES ${bad}/big1e150.txt>${rep}/cli_io_field.json UNCHANGED ${rep}/cli_io_field.json)
  cli_test(relative_and_absolute_output 2 "--out and --quads name the same file"
           ARGS ${bad}/octa.off --out ./cli_io_same.obj --quads cli_io_same.obj)
  cli_test(callers_part_file_kept 0 "wrote .*cli_io_field.obj.*wrote .*cli_io_part.svg"
           ARGS ${bad}/octa.off --field file:${rep}/cli_io_field.obj.part --out ${rep}/cli_io_field.obj --svg ${rep}/cli_io_part.svg
           COPIES ${bad}/big1e150.txt>${rep}/cli_io_field.obj.part ${bad}/octa.off>${rep}/cli_io_part.svg.part
           UNCHANGED ${rep}/cli_io_field.obj.part ${rep}/cli_io_part.svg.part FILES ${rep}/cli_io_field.obj ${rep}/cli_io_part.svg)
  cli_test(callers_part_file_kept_on_failure 3 "is not a triangle"
           ARGS ${data}/bamboo_pen_quads.off --out ${rep}/cli_io_fail.obj
           COPIES ${bad}/octa.off>${rep}/cli_io_fail.obj.part UNCHANGED ${rep}/cli_io_fail.obj.part)
  cli_test(output_extension_says_the_format 2 "--out writes OBJ: the file name must end in .obj .*not '.*cli_io.off'"
           ARGS --out ${rep}/cli_io.off)
  cli_test(report_extension 2 "--report writes JSON: the file name must end in .json" ARGS --report ${rep}/cli_io_report.obj)
  cli_test(report_to_a_pipe 0 "\"input\": \"demo:sphere\",.*\"failed_checks\": \\[\\].*wrote /dev/stdout" ARGS --report /dev/stdout)
  # Values parsed once, fully; inputs that are no files
  cli_test(subnormal_smoothing_time 0 "field height:z:1e-310 .* 0 flipped triangles" ARGS ${bad}/octa.off --field height:z:1e-310)
  cli_test(bad_view_component 2 "--view takes auto, x, -x, y, -y, z, -z or a non-zero direction DX,DY,DZ, not '1,0,x'"
           ARGS --png ${rep}/never.png --view 1,0,x)
  cli_test(mesh_is_a_directory 3 "invalid input: the mesh file '.*' is a directory, not a file" ARGS ${data})
  cli_test(field_is_a_directory 3 "invalid input: the field file '.*' is a directory, not a file" ARGS ${bad}/octa.off --field file:${data})
  cli_test(field_cannot_be_read 3 "invalid input: cannot read the field file '/proc/self/mem': a read failed"
           ARGS ${bad}/octa.off --field file:/proc/self/mem)
  # What needs a shell: empty arguments, escaped values, signals, concurrent writers, pipes
  add_test(NAME cli_shell_checks COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_shell_checks.sh $<TARGET_FILE:quad_cover>
           ${data}/bad/octa.off ${CMAKE_CURRENT_BINARY_DIR}/cli_shell_checks)
  set_tests_properties(cli_shell_checks PROPERTIES TIMEOUT 300)
endif()
if(TARGET analyze_frame_field)
  add_test(NAME example_analyze_frame_field COMMAND analyze_frame_field)
  set_tests_properties(example_analyze_frame_field PROPERTIES PASS_REGULAR_EXPRESSION "2 singularities, 4\\*sum = 8 \\(4\\*chi = 8\\).*cut mesh chi = 1")
endif()
if(TARGET repair_mesh)
  add_test(NAME example_repair_mesh COMMAND repair_mesh ${CMAKE_CURRENT_SOURCE_DIR}/data/capsule.off ${CMAKE_CURRENT_BINARY_DIR}/capsule.obj)
  set_tests_properties(example_repair_mesh PROPERTIES PASS_REGULAR_EXPRESSION
    "as it is: face 0 is degenerate.*199 more degenerate faces \\(repairable\\).*repaired: 250 duplicate points merged, 200 degenerate polygons removed.*5002 of 5002 vertices are at a vertex of the file.*0 flipped faces")
endif()
if(TARGET parameterize_mesh)
  add_test(NAME example_parameterize_mesh COMMAND parameterize_mesh ${CMAKE_CURRENT_BINARY_DIR}/sphere_cube.obj)
  set_tests_properties(example_parameterize_mesh PROPERTIES PASS_REGULAR_EXPRESSION "8 singularities.*flipped faces: 0,.*new factorizations 0.*seamless parameterization: OK")
  add_test(NAME example_frame_fields COMMAND frame_fields)
  set_tests_properties(example_frame_fields PROPERTIES
    PASS_REGULAR_EXPRESSION "smoothest field: 8 singularities.*geodesic polar map: 2 quad stars, checks passed")
  add_test(NAME example_quad_stars COMMAND quad_stars ${CMAKE_CURRENT_BINARY_DIR}/sphere_stars.obj)
  set_tests_properties(example_quad_stars PROPERTIES PASS_REGULAR_EXPRESSION "quad star at vertex 0: index 1, 5 quads.*2 stars, 10 quads: all checks passed")
endif()
if(TARGET paper_figures)
  set(fig ${CMAKE_CURRENT_BINARY_DIR}/figures)
  file(MAKE_DIRECTORY ${fig})
  add_test(NAME example_paper_figures COMMAND paper_figures ${fig})
  # its files exist (sha256sum fails on a missing one)
  set(fig_files)
  foreach(f fig1_left.png fig1_middle.png fig1_right.png fig7_surface.png fig9_texture.svg fig7_tessellated.obj
            fig7_tessellated.mtl fig7_tessellated_grid.png fig10_left.png fig10_right.png)
    list(APPEND fig_files ${fig}/${f})
  endforeach()
  add_test(NAME example_paper_figures_files COMMAND ${CMAKE_COMMAND} -E sha256sum ${fig_files})
  set_tests_properties(example_paper_figures PROPERTIES FIXTURES_SETUP paper_figures)
  set_tests_properties(example_paper_figures_files PROPERTIES FIXTURES_REQUIRED paper_figures)
  set_tests_properties(example_paper_figures PROPERTIES PASS_REGULAR_EXPRESSION
    "fig. 1 left.*8 singularities left.*fig. 1 middle \\(classic\\): 5120 faces, 0 quad stars.*fig. 1 right \\(quad stars\\): [0-9]+ faces, 2 quad stars.*coarse bump\\): [0-9]+ faces, 1 quad stars.*wrote fig9_texture.svg.*wrote fig7_tessellated.obj.*sin x cos y\\): [0-9]+ faces, 2 quad stars.*genus 3\\).*all figures written")
endif()

# quad_cover_checks: the test programs and the tool that the CLI checks run, not the examples.
# One target, so that they build in parallel: the top-level Makefile builds several targets
# named on the command line one after another (.NOTPARALLEL), each of one file on one core.
add_custom_target(quad_cover_checks)
foreach(t test_analysis test_input_and_genericity test_solve test_quad_stars test_fields test_output fuzz_readers)
  if(TARGET quad_cover_${t})
    add_dependencies(quad_cover_checks quad_cover_${t})
  endif()
endforeach()
if(TARGET quad_cover)
  add_dependencies(quad_cover_checks quad_cover)
endif()
