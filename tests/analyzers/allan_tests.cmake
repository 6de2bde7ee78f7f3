# Allan-family tests.
