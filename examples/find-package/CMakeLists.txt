# A program of its own that links the installed accelcal library:
#   cmake -S examples/find-package -B build-example -DCMAKE_PREFIX_PATH=/usr/local
#   cmake --build build-example
#   build-example/fit_table1 examples/yu-xiong-2018/table1.csv examples/yu-xiong-2018/plan.toml \
#     /usr/local/share/accelcal/catalogue
cmake_minimum_required(VERSION 3.25)
project(accelcal_find_package_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(accelcal 0.1 REQUIRED)
add_executable(fit_table1 fit_table1.cpp)
target_link_libraries(fit_table1 PRIVATE accelcal::analysis)
