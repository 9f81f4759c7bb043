# expect: variants.law.fast 5
base: ../../../assets/scenarios/paper_n3.yaml
variants:
  law:
    fast: {controller.gain: 0.3}
