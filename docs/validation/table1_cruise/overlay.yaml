# hongsim gap --metrics table1_cruise.yaml: verdict unexplained
# propwash.jet_lift_factor = 0.7169 +- 0.19
effects:
  propwash:
    jet_lift_factor: 0.71694965564746005
