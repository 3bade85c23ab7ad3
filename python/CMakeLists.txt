# The Python module `mfswarm` (docs/python.md): the C++ bindings (src/, the extension module
# mfswarm._core) over the same layer libraries the CLI links, and the Python package around them
# (mfswarm/), assembled in <build>/python/mfswarm so that PYTHONPATH=<build>/python imports it.
# `cmake --install <build> --component python` installs both into MFSWARM_PYTHON_INSTALL_DIR.
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation of the bindings (the libraries they call are not LTO objects).
pybind11_add_module(mfswarm_python MODULE NO_EXTRAS ${binding_sources})
set(package_dir ${PROJECT_BINARY_DIR}/python/mfswarm)
set_target_properties(mfswarm_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY
                                                                   ${package_dir})
target_link_libraries(mfswarm_python PRIVATE mfswarm_study mfswarm_io mfswarm_sim mfswarm_mfg
                                             mfswarm_channel mfswarm_config mfswarm_core)

# The package's Python files, copied next to the extension module whenever they change.
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mfswarm/*.py)
set(package_copies)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
                     DEPENDS ${source})
  list(APPEND package_copies ${package_dir}/${name})
endforeach()
add_custom_target(mfswarm_python_package ALL DEPENDS ${package_copies})
add_dependencies(mfswarm_python mfswarm_python_package)

# Installed for the user who builds (Python's user site-packages, which Debian's python3 reads
# without a virtual environment), or wherever -DMFSWARM_PYTHON_INSTALL_DIR says.
execute_process(COMMAND /usr/bin/python3 -c "import site; print(site.getusersitepackages())"
                OUTPUT_VARIABLE user_site OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set(MFSWARM_PYTHON_INSTALL_DIR "${user_site}"
    CACHE PATH "Where `cmake --install <build> --component python` puts the mfswarm package")
install(TARGETS mfswarm_python LIBRARY DESTINATION ${MFSWARM_PYTHON_INSTALL_DIR}/mfswarm
        COMPONENT python EXCLUDE_FROM_ALL)
install(FILES ${package_sources} DESTINATION ${MFSWARM_PYTHON_INSTALL_DIR}/mfswarm
        COMPONENT python EXCLUDE_FROM_ALL)

# The module's tests (tests/python/test_*.py, pytest), one ctest test per file so that the test
# command counts and parallelises them. Label cli: they run the executable and the module, which
# the sanitizer pass of scripts/test.sh does not build.
file(GLOB python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
foreach(test_file ${python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME Python.${name}
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${test_file})
  set_tests_properties(Python.${name} PROPERTIES
                       LABELS "cli;python"
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MFSWARM_BINARY=$<TARGET_FILE:mfswarm>;MFSWARM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endforeach()
