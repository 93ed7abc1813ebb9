# filled in by the case work
