base: [common/cea.yaml, hover.yaml]
name: hover_cea
