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

# accelcal_backend(<name> FOR <module> ENTRY <symbol> SOURCES ... LIBS ...)
# An optional back end of a module (decision 0027): a static module accelcal::<name> of its
# own, linked by the programs that want it (the package has all of them; ACCELCAL_WITH_*
# leaves one out of a build). <module> declares <symbol>, the back end's one entry point,
# weak and finds it null where the back end is not linked; linking accelcal::<name> links the
# entry point (--undefined), so a program that names the target has the back end whether or
# not it calls it by name.
function(accelcal_backend name)
  cmake_parse_arguments(M "" "FOR;ENTRY" "SOURCES;LIBS" ${ARGN})
  accelcal_module(${name} SOURCES ${M_SOURCES} PUBLIC_DEPS accelcal::${M_FOR} PRIVATE_DEPS ${M_LIBS})
  target_link_options(accelcal_${name} INTERFACE "LINKER:--undefined=${M_ENTRY}")
  set_property(GLOBAL APPEND PROPERTY ACCELCAL_BACKENDS accelcal::${name})
endfunction()
