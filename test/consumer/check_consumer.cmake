# The ctest quad_cover_consumer: installs the package built in PACKAGE_BUILD into WORK/prefix,
# configures, builds and runs the consumer project CONSUMER_SOURCE against it (compiler CXX,
# generator GENERATOR), and checks that the consumer gets the sparse solver of the build
# (EXPECT_CHOLMOD ON or OFF) and does not link libpng.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
run("install" ${CMAKE_COMMAND} --install ${PACKAGE_BUILD} --prefix ${WORK}/prefix)
run("consumer configure" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${WORK}/build -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${WORK}/prefix) # -O0: compiles fastest
run("consumer build" ${CMAKE_COMMAND} --build ${WORK}/build)
run("consumer run" ${WORK}/build/consumer)
message(STATUS "consumer: ${out}")

if(EXPECT_CHOLMOD)
  set(solver CHOLMOD)
else()
  set(solver Eigen)
endif()
if(NOT out MATCHES "solver: ${solver}\n")
  message(FATAL_ERROR "the consumer should use ${solver}, as the package was built with it")
endif()

run("ldd" ldd ${WORK}/build/consumer)
if(out MATCHES "libpng")
  message(FATAL_ERROR "the consumer links libpng, which CGAL::Quad_cover does not need:\n${out}")
endif()
if(EXPECT_CHOLMOD AND NOT out MATCHES "libcholmod")
  message(FATAL_ERROR "the consumer does not link CHOLMOD:\n${out}")
endif()
