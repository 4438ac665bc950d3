# A downstream project: uses the installed package through find_package().
cmake_minimum_required(VERSION 3.16)
project(ip_consumer LANGUAGES CXX)
find_package(Intrinsic_parameterization REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Intrinsic_parameterization)
