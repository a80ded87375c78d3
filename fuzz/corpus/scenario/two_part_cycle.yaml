base: base.yaml
name: cycle
---8<---
base: scenario.yaml
duration: 3
