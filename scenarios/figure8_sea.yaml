base: [common/sea.yaml, figure8.yaml]
name: figure8_sea
