# A game that embeds the fluid: built against the installed package (find_package(b2fluid)).
cmake_minimum_required(VERSION 3.25)
project(embed_box2d LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(b2fluid REQUIRED)
add_executable(embed_box2d main.cpp)
target_compile_options(embed_box2d PRIVATE -Wall -Wextra -Wpedantic -fno-exceptions)
target_link_libraries(embed_box2d PRIVATE b2fluid::coupling)
