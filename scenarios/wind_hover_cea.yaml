base: [common/cea.yaml, wind_hover.yaml]
name: wind_hover_cea
