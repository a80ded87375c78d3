# The flagship gap case's nominal model (issue 12 §4): the bundled aircraft with the elevons'
# ground effect taken out (k = 0: the elevons keep their full slipstream dynamic pressure at any
# height), as a simulator would have it that never heard of the effect.
effects:
  elevon_ground_effect: {k: 0}
