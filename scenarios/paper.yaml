# The paper's experiments (DESIGN 6) and the numbers it reports: `hongsim paper` runs every
# scenario listed here and compares. `better` says which way the comparison of the paper
# goes: "sea_lower" = SEA's value is lower than CEA's (the paper's claim), etc.
comparisons:
  - {id: takeoff_att.pitch_err_max_deg, metric: pitch_err_max_deg, sea: takeoff_att_sea_ground.yaml,
     cea: takeoff_att_cea_ground.yaml, paper_sea: 1.4, paper_cea: 8.6, better: sea_lower}
  - {id: takeoff_att.pitch_err_max_deg_cea_pedestal, metric: pitch_err_max_deg, sea: takeoff_att_sea_ground.yaml,
     cea: takeoff_att_cea_pedestal.yaml, paper_sea: 1.4, paper_cea: 2.1, better: sea_lower}
  - {id: takeoff_pos.x_err_max_m, metric: x_err_max_m, sea: takeoff_pos_sea.yaml, cea: takeoff_pos_cea.yaml,
     paper_sea: 0.04, paper_cea: 0.79, better: sea_lower}
  - {id: takeoff_pos.pitch_err_max_deg, metric: pitch_err_max_deg, sea: takeoff_pos_sea.yaml, cea: takeoff_pos_cea.yaml,
     paper_sea: null, paper_cea: 14.7, better: sea_lower}
  - {id: figure8.pos_err_median_cm, metric: pos_err_median_cm, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 14.17, paper_cea: 15.35, better: sea_lower}
  - {id: figure8.pos_err_max_cm, metric: pos_err_max_cm, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 38.91, paper_cea: 40.64, better: sea_lower}
  - {id: figure8.yaw_err_median_deg, metric: yaw_err_median_deg, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 19.5, paper_cea: 27.1, better: sea_lower}
  - {id: figure8.yaw_err_max_deg, metric: yaw_err_max_deg, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 87.9, paper_cea: 119.3, better: sea_lower}
  - {id: wind_hover.x_err_median_cm, metric: x_err_median_cm, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 1.77, paper_cea: 3.83, better: sea_lower}
  - {id: wind_hover.x_err_max_cm, metric: x_err_max_cm, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 6.60, paper_cea: 7.92, better: sea_lower}
  - {id: wind_hover.pitch_err_median_deg, metric: pitch_err_median_deg, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 1.32, paper_cea: 1.09, better: sea_higher}
  - {id: wind_hover.pitch_err_max_deg, metric: pitch_err_max_deg, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 4.08, paper_cea: 5.78, better: sea_lower}
  - {id: wind_step_x.yaw_err_max_deg, metric: yaw_err_max_deg, sea: wind_step_x_sea.yaml, cea: wind_step_x_cea.yaml,
     paper_sea: null, paper_cea: 31.2, better: sea_lower}
  - {id: wind_step_x.roll_err_max_deg, metric: roll_err_max_deg, sea: wind_step_x_sea.yaml, cea: wind_step_x_cea.yaml,
     paper_sea: null, paper_cea: 8.2, better: sea_lower}
  - {id: wind_step_y.yaw_err_max_deg, metric: yaw_err_max_deg, sea: wind_step_y_sea.yaml, cea: wind_step_y_cea.yaml,
     paper_sea: 8.4, paper_cea: 22.1, better: sea_lower}
  - {id: transition.pitch_min_deg, metric: pitch_min_deg, sea: transition_sea.yaml, paper_sea: -65.0}
  - {id: transition.speed_max_m_s, metric: speed_max_m_s, sea: transition_sea.yaml, paper_sea: 9.6}
  - {id: transition.roll_err_max_deg, metric: roll_err_max_deg, sea: transition_sea.yaml, paper_sea: 5.3}
  - {id: transition.yaw_err_max_deg, metric: yaw_err_max_deg, sea: transition_sea.yaml, paper_sea: 3.8}
