# libFuzzer targets (MFSWARM_FUZZ=ON, clang only; scripts/fuzz.sh builds and runs them). Each reads
# untrusted input the way mfswarm does and must end in InputError or success: any other exception,
# crash, leak, hang or sanitizer report is a finding. Every layer is compiled with ASan and UBSan,
# the input-reading layers also with -fsanitize=fuzzer-no-link (top-level CMakeLists.txt); the
# targets are compiled for and link the libFuzzer driver.
function(mfswarm_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${F_DEPS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# The YAML scenario loader, with the sweep: block of a config file.
# The sweep spec lives in the study layer: a variant's match: block is checked as a tune request
# (study/tune.hpp), so the target links the study layer.
mfswarm_fuzzer(fuzz_config_yaml DEPS mfswarm_study)
# --set key=value overrides, one per line of the input.
mfswarm_fuzzer(fuzz_set_override DEPS mfswarm_config)
# The value-list parser of --values, --height and --d2d.
mfswarm_fuzzer(fuzz_value_list SOURCES ${PROJECT_SOURCE_DIR}/src/study/value_list.cpp
               DEPS mfswarm_core)
# The policy and run file readers on mutated HDF5 files (structural edits of valid files).
mfswarm_fuzzer(fuzz_output_files DEPS mfswarm_io)
