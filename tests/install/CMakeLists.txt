# A consumer of an installed dancecut: find_package + link, and run it (tests/CMakeLists.txt
# drives this as the ctest case install.find_package).
cmake_minimum_required(VERSION 3.20)
project(dancecut_install_check LANGUAGES CXX)
find_package(dancecut 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE dancecut::dancecut)
