base: &ase.2 !yaml
dura 3
