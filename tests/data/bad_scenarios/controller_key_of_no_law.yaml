# expect: controller.leak_rate 3
# a key the chosen control law (composite) does not declare
controller: {kind: composite, k: 0.2, leak_rate: 0.1}
