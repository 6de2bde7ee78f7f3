# Allan-family sources of sn_analyzers (owned by the Allan work), relative to analyzers/.
list(APPEND SN_ALLAN_SOURCES placeholder.cc)
