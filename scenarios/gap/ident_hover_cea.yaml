# ident_hover.yaml flown with conventional elevon actuation: pitch and yaw both through the
# elevons, so the servo's rate limit and deadband and the elevons' authority are exercised on
# every step.
base: [../common/cea.yaml, ident_hover.yaml]
name: ident_hover_cea
