# The Debian packages built from this tree with CPack, their contents and dependencies checked,
# and the extracted programs run from their install prefix (packaging_test.py).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME packaging.debian_packages
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/packaging_test.py
          --build ${PROJECT_BINARY_DIR} --version ${PROJECT_VERSION})
# cpack (~1 min on 2 cores) and a sample scenario from the extracted tree.
set_tests_properties(packaging.debian_packages PROPERTIES LABELS packaging TIMEOUT 1200)
