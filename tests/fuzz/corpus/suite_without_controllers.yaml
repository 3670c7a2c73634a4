name: x
cases:
  - {name: a, scenario: calm.yaml}
