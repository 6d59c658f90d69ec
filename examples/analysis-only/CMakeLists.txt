# A program that fits a CSV of tumbles and budgets it with the analysis module alone: no
# database, no station, no simulator, no DCC writer are linked.
#   cmake -S examples/analysis-only -B build-analysis -DCMAKE_PREFIX_PATH=/usr/local
#   cmake --build build-analysis
#   build-analysis/budget_csv examples/long-form/sn1042.csv examples/yu-xiong-2018/plan.toml \
#     /usr/local/share/accelcal/catalogue
cmake_minimum_required(VERSION 3.25)
project(accelcal_analysis_only_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(accelcal 0.1 REQUIRED)
add_executable(budget_csv budget_csv.cpp)
target_link_libraries(budget_csv PRIVATE accelcal::analysis)
