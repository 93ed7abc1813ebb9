# tests for io/hdf5
