# expect: base 7
base: ../../../assets/scenarios/paper_n3.yaml
variants:
  team:
    six: {base: ../../../assets/scenarios/paper_n6.yaml}
  course:
    fig9: {base: ../../../assets/courses/fig9.yaml}
