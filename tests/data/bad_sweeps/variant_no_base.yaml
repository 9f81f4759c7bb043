# expect: base 2
variants:
  team:
    six: {base: ../../../assets/scenarios/paper_n6.yaml}
    three: {controller.k: 0.3}
