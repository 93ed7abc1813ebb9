# filled in by the gmsh work
