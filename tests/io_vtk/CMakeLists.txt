# tests for io/vtk
