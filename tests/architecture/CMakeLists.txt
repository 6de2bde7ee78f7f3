# The repository's own rules (docs/architecture.md): include directions between
# the layers, and every docs/ pointer resolving to a file and a heading.
find_program(SN_ARCH_PYTHON NAMES python3 REQUIRED)
add_test(NAME Architecture.IncludeDirections
         COMMAND ${SN_ARCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME Architecture.DocPointers
         COMMAND ${SN_ARCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_pointers.py ${PROJECT_SOURCE_DIR})
add_test(NAME Architecture.ChecksCanFail COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/self_test.sh)
