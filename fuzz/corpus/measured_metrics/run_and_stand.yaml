metrics:
  - {id: e, value: 0, sigma: 1, source: s, run: base.yaml, set: [duration=3], metric: pos_err_max_m}
  - {id: g, value: 1, sigma: 1, source: s, stand: gamma0_deg, at: {throttle: 0.5}, relative_to: {thrust_n: 6}, per: speed_rpm}

---8<---
name: x
duration: 2
