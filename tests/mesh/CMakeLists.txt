# tests for engine/mesh
