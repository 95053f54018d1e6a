# A project of its own that uses an installed mot3d:
#   cmake --install build --prefix /tmp/mot3d
#   cmake -S examples/downstream -B /tmp/downstream -DCMAKE_PREFIX_PATH=/tmp/mot3d
#   cmake --build /tmp/downstream && /tmp/downstream/track_two_cars
cmake_minimum_required(VERSION 3.20)
project(mot3d_downstream LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(mot3d 0.1 REQUIRED)
add_executable(track_two_cars track_two_cars.cpp)
target_link_libraries(track_two_cars PRIVATE mot3d::core mot3d::io)
