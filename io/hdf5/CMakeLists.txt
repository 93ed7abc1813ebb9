# filled in by the hdf5 work
