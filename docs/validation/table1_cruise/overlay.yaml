# hongsim gap --metrics table1_cruise.yaml: verdict unexplained
# com_offset.offset_B_m[2] = 0.025 +- 0.02
effects:
  com_offset:
    offset_B_m: [-0.002, 0, 0.025000000000000001]
