effects:
  blade_hinge: {frictionloss_nm: 0.002}
