# tests for io/gmsh
