# Tests of the analyzers layer, in two lists (Allan family; spectral).
include(allan_tests.cmake)
include(spectral_tests.cmake)
