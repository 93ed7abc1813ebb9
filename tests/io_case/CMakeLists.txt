# tests for io/case
