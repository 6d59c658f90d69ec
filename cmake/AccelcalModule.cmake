# accelcal_module(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One library target per module, aliased accelcal::NAME. A module may use only the
# modules it names, so the build enforces the direction of dependencies.
function(accelcal_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(ACCELCAL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # GCC 12 at -O3 reports -Wrestrict inside libstdc++ for ordinary std::string concatenation
  # (GCC bug 105329, a false positive); it says nothing about our code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

function(accelcal_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(accelcal_${name} STATIC ${M_SOURCES})
  add_library(accelcal::${name} ALIAS accelcal_${name})
  target_include_directories(accelcal_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:include>)
  target_link_libraries(accelcal_${name} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  set_target_properties(accelcal_${name} PROPERTIES OUTPUT_NAME accelcal_${name}
                                                    EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY ACCELCAL_MODULES accelcal_${name})
  accelcal_warnings(accelcal_${name})
  # No a * b + c fused into one rounding: the kernels built for several instruction sets
  # (src/common/clones.hpp) must give the same numbers on every machine, and GCC 12 fuses by
  # default in C++ even with -std=c++20 where FMA is available (the AVX-512 clone).
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(accelcal_${name} PRIVATE -ffp-contract=off)
  endif()
endfunction()

# accelcal_loaded_module(<name> FOR <module> BUILT_MACRO <macro> SOURCES ... LIBS ...)
# A module the program loads on use (src/common/module_loader.hpp; decisions 0017, 0020, 0021):
# a MODULE library accelcal_<name> whose one exported symbol is its entry point, built with the
# project's warnings and rounding, and made whenever accelcal_<module>, which loads it, is. That
# module is told the version, the install's library directory and where the build tree has the
# file (<macro>), and passes --export-dynamic on: the loaded module's undefined symbols are the
# program's.
function(accelcal_loaded_module name)
  cmake_parse_arguments(M "" "FOR;BUILT_MACRO" "SOURCES;LIBS" ${ARGN})
  add_library(accelcal_${name} MODULE ${M_SOURCES})
  target_include_directories(accelcal_${name} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(accelcal_${name} PRIVATE ${M_LIBS})
  target_compile_definitions(accelcal_${name} PRIVATE ACCELCAL_VERSION="${PROJECT_VERSION}")
  set_target_properties(accelcal_${name} PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                    VISIBILITY_INLINES_HIDDEN ON)
  accelcal_warnings(accelcal_${name})
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(accelcal_${name} PRIVATE -ffp-contract=off)
  endif()
  add_dependencies(accelcal_${M_FOR} accelcal_${name})
  target_compile_definitions(accelcal_${M_FOR} PRIVATE
    ACCELCAL_VERSION="${PROJECT_VERSION}" ACCELCAL_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
    ${M_BUILT_MACRO}="$<TARGET_FILE:accelcal_${name}>")
  target_include_directories(accelcal_${M_FOR} PRIVATE ${PROJECT_SOURCE_DIR}/src/common)
  target_link_libraries(accelcal_${M_FOR} PRIVATE ${CMAKE_DL_LIBS})
  target_link_options(accelcal_${M_FOR} INTERFACE -Wl,--export-dynamic)
endfunction()
