# The Python package `orient` (docs/python.md): the extension module orient._core (pybind11,
# Debian's pybind11-dev) over the C++ libraries, and the pure-Python part in python/orient/.
# The build tree mirrors the installed package: build/<preset>/python/orient/ holds both, so
# that PYTHONPATH=build/<preset>/python imports this build. The wheel (pyproject.toml, setup.py)
# packs the same files and is the one way to install them (pip, scripts/python.sh, the tests):
# its metadata lives in pyproject.toml alone.

# Debian's interpreter by default (a pyenv or other python3 earlier in PATH lacks Debian's NumPy).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
# NumPy: its C API for the one-rotation fast paths (src/single.cpp).
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.10 CONFIG REQUIRED)

# NO_EXTRAS: without pybind11's link-time optimisation, whose serial LTRANS step cost the test
# command about a minute and a half for nothing measurable (the kernels live in the static
# libraries, which are not LTO-built); the hidden visibility it would set is set here.
pybind11_add_module(orient_python MODULE NO_EXTRAS src/module.cpp src/rotation.cpp src/curves.cpp src/mocap.cpp
                    src/single.cpp src/conventions.cpp src/rigid.cpp src/buffers.cpp src/edit.cpp src/fbx.cpp)
set_target_properties(orient_python PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# orient::assimp links Debian's shared libassimp (there is no static one): the wheel needs
# libassimp5 installed beside it (docs/python.md).
target_link_libraries(orient_python PRIVATE orient::orient orient::batch orient::gltf orient::assimp orient_warnings
                                            Python::NumPy)
set_target_properties(orient_python PROPERTIES OUTPUT_NAME _core
                                               LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/orient)

# The pure-Python files, copied beside the extension on every build (only when changed).
file(GLOB orient_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/orient/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/orient/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/orient/py.typed)
add_custom_target(orient_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/python/orient
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${orient_python_sources} ${PROJECT_BINARY_DIR}/python/orient
  COMMENT "Copying the orient Python package into the build tree")
add_dependencies(orient_python orient_python_files)

if(ORIENT_BUILD_TESTS)
  # The wheel, built from this tree and installed into a throwaway virtual environment
  # (tests/python/install_wheel.sh); pytest over tests/python then runs on that install, from
  # outside the source tree, so that a file missing from the wheel fails the suite.
  add_test(NAME python_install
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/python/install_wheel.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${Python_EXECUTABLE})
  set_tests_properties(python_install PROPERTIES FIXTURES_SETUP orient_python_install TIMEOUT 300)
  add_test(NAME python_tests
           COMMAND ${PROJECT_BINARY_DIR}/python-venv/bin/python -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  # ORIENT_TOOL: the CLI, which test_mocap.py compares the package's blending with.
  set(orient_python_env "ORIENT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1"
                        "ORIENT_PYTHON_INSTALL=${PROJECT_BINARY_DIR}/python-venv")
  # The BVH variant generator (tests/variants): test_variants.py runs the package over its files.
  list(APPEND orient_python_env "ORIENT_BVH_VARIANTS=$<TARGET_FILE:orient_bvh_variants>")
  if(TARGET orient_cli)
    list(APPEND orient_python_env "ORIENT_TOOL=$<TARGET_FILE:orient_cli>")
  endif()
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${orient_python_env}" TIMEOUT 900
                                               FIXTURES_REQUIRED orient_python_install)
endif()
