base: [common/cea.yaml, figure8.yaml]
name: figure8_cea
