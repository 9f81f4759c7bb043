# expect: axes 3
base: ../../../assets/scenarios/paper_n3.yaml
axes: {controller.k: [0.1]}
