base: base.yaml
name: "nel\u0085name"
