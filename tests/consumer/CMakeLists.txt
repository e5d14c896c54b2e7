# A project outside spsph that uses it through find_package, as a user's would.
cmake_minimum_required(VERSION 3.16)
project(spsph_consumer LANGUAGES CXX)
find_package(spsph 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
# spsph::io too: its private dependencies (cairo) must reach this link line through the package.
target_link_libraries(consumer PRIVATE spsph::kernels spsph::io)
