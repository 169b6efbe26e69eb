# A project that uses the installed package: find_package(CGAL_Quad_cover) and CGAL::Quad_cover,
# no image output. Run by the ctest quad_cover_consumer (check_consumer.cmake).
cmake_minimum_required(VERSION 3.16)
project(Quad_cover_consumer LANGUAGES CXX)

find_package(CGAL_Quad_cover REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Quad_cover)
