# SPDX-License-Identifier: Apache-2.0
# A separate project that uses an installed omnilines the way its users do:
#   cmake -S test/consumer -B b -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build b
# (test/downstream_consumer.cmake). Only omnilines is asked for, with its simulator (the
# program renders its test image): the package config brings OpenCV, and NLopt when the
# library is static.
cmake_minimum_required(VERSION 3.16)
project(omnilines_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(omnilines REQUIRED COMPONENTS sim)
add_executable(omnilines_consumer consumer.cpp)
target_link_libraries(omnilines_consumer PRIVATE omnilines::omnilines omnilines::sim)
