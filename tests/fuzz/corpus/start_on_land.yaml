base: base.yaml
name: land
initial: {x: -20, y: 100}
