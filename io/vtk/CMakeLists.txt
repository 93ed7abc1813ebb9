# filled in by the vtk work
