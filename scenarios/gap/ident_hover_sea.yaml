# ident_hover.yaml flown with swashplateless-elevon actuation (pitch by the cyclic).
base: [../common/sea.yaml, ident_hover.yaml]
name: ident_hover_sea
