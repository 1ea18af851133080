# A C++ project outside the tree that uses the installed metric library, as a user's would.
cmake_minimum_required(VERSION 3.22)
project(futuretracks_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(futuretracks 0.3 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE futuretracks::metrics)
