# expect: base 2
base: ../../../assets/scenarios/no_such_file.yaml
seeds: 2
