# Tests of the lib layer.
