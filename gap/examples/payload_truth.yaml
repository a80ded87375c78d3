# The speed budget's hidden effect (scripts/gap_budget.sh): a 0.12 kg payload the model does not
# know, added at the centre of mass (about 8 % of the aircraft's mass).
effects:
  mass_error:
    delta_kg: 0.12
