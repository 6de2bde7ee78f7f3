# Tests of the fitters layer.
