# Programs that use an installed hexdual, as a project of their own would:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<hexdual's install prefix>
cmake_minimum_required(VERSION 3.16)  # what a user's project may have; nothing newer is used here
project(hexdual_examples LANGUAGES CXX)

find_package(hexdual 0.1 REQUIRED CONFIG)

add_executable(pillow_then_shrink pillow_then_shrink.cpp)
target_compile_features(pillow_then_shrink PRIVATE cxx_std_20)
target_link_libraries(pillow_then_shrink PRIVATE hexdual::hexdual)
