# libFuzzer targets (clang only, ACCELCAL_BUILD_FUZZ=ON): built with
# -fsanitize=fuzzer,address,undefined; `make fuzz` runs each for a bounded time on its seed
# corpus (the project's examples and bad-input files; scripts/run-fuzz).
set(ACCELCAL_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
function(accelcal_fuzz name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE ${ACCELCAL_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${ACCELCAL_FUZZ_FLAGS})
endfunction()
accelcal_fuzz(fuzz_tumble_csv accelcal::io)
accelcal_fuzz(fuzz_model_file accelcal::uncertainty)
accelcal_fuzz(fuzz_station_files accelcal::station accelcal::simulator)
accelcal_fuzz(fuzz_scpi accelcal::instruments)
accelcal_fuzz(fuzz_allan accelcal::stats)
accelcal_fuzz(fuzz_dcc accelcal::certificate_dcc)
