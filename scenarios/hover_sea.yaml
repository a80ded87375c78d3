base: [common/sea.yaml, hover.yaml]
name: hover_sea
