base: [common/sea.yaml, wind_hover.yaml]
name: wind_hover_sea
